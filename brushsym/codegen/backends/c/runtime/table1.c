void brushsym_table1_eval(double p0, double *out, void *ctx)
{
    const brushsym_table1 *t = (const brushsym_table1 *)ctx;
    double u, w;
    size_t i;
    if (!t || !t->values || t->n < 2 || !isfinite(t->x0) || !isfinite(t->dx) || !(t->dx > 0)
        || !isfinite(p0))
        return;
    u = (p0 - t->x0) / t->dx;
    if (!(u >= -1e-12 * (double)(t->n - 1) && u <= (1 + 1e-12) * (double)(t->n - 1)))
        return;
    if (u <= 0) {
        out[0] = t->values[0];
        return;
    }
    i = (size_t)u;
    if (i >= t->n - 1)
        i = t->n - 2;
    w = u - (double)i;
    if (w > 1)
        w = 1;
    out[0] = (1 - w) * t->values[i] + w * t->values[i + 1];
}
