/* a density kernel with its parameters and outputs passed as arrays of pointers */
typedef int (*brushsym_density_)(size_t n, const double *t, const double *u,
                                 const double *const *param, double *const *out,
                                 brushsym_error *err);

/* out[k][i] = sum_j nodes[j][2] density_k(nodes[j][0], nodes[j][1], param[.][i]) for the m
   nodes of a Gauss-Legendre rule, the np parameters and no outputs of density: the
   conditions first, by evaluating the density at the first node on chunks of
   BRUSHSYM_QUAD_CHUNK_ points (the index of a failure being that of the point), then the
   sums point by point, each output checked finite (out_message[k] its message) */
static int brushsym_gauss_legendre_sum_(brushsym_density_ density, size_t m,
                                        const double (*nodes)[3], size_t np,
                                        const double *const *param, size_t no,
                                        double *const *out, const char *const *out_message,
                                        size_t n, brushsym_error *err)
{
    size_t i, j, k, i0, len;
    int rc;
    double t_[BRUSHSYM_QUAD_LEN_], u_[BRUSHSYM_QUAD_LEN_];
    double p_[BRUSHSYM_QUAD_PARAMS_][BRUSHSYM_QUAD_NODES_];
    double o_[BRUSHSYM_QUAD_OUTPUTS_][BRUSHSYM_QUAD_LEN_];
    const double *pp[BRUSHSYM_QUAD_PARAMS_];
    double *op[BRUSHSYM_QUAD_OUTPUTS_];
    if (err) {
        err->code = BRUSHSYM_OK;
        err->index = 0;
        err->message = "";
    }
    if (n > 0) {
        for (k = 0; k < np; ++k)
            if (!param[k])
                return brushsym_fail_(err, BRUSHSYM_E_NULL, 0, "null pointer passed for an array");
        for (k = 0; k < no; ++k)
            if (!out[k])
                return brushsym_fail_(err, BRUSHSYM_E_NULL, 0, "null pointer passed for an array");
    }
    for (k = 0; k < no; ++k)
        op[k] = o_[k];
    /* the conditions: the density at the first node, chunk by chunk */
    for (j = 0; j < BRUSHSYM_QUAD_CHUNK_; ++j) {
        t_[j] = nodes[0][0];
        u_[j] = nodes[0][1];
    }
    for (i0 = 0; i0 < n; i0 += BRUSHSYM_QUAD_CHUNK_) {
        len = n - i0 < BRUSHSYM_QUAD_CHUNK_ ? n - i0 : BRUSHSYM_QUAD_CHUNK_;
        for (k = 0; k < np; ++k)
            pp[k] = param[k] + i0;
        rc = density(len, t_, u_, pp, op, err);
        if (rc) {
            if (err)
                err->index += i0;
            return rc;
        }
    }
    /* the sums over the nodes, point by point */
    for (j = 0; j < m; ++j) {
        t_[j] = nodes[j][0];
        u_[j] = nodes[j][1];
    }
    for (k = 0; k < np; ++k)
        pp[k] = p_[k];
    for (i = 0; i < n; ++i) {
        for (k = 0; k < np; ++k)
            for (j = 0; j < m; ++j)
                p_[k][j] = param[k][i];
        rc = density(m, t_, u_, pp, op, err);
        if (rc) {
            if (err)
                err->index = i;
            return rc;
        }
        for (k = 0; k < no; ++k) {
            out[k][i] = 0.0;
            for (j = 0; j < m; ++j)
                out[k][i] += nodes[j][2] * o_[k][j];
        }
        for (k = 0; k < no; ++k)
            if (!isfinite(out[k][i]))
                return brushsym_fail_(err, BRUSHSYM_E_NONFINITE_OUTPUT, i, out_message[k]);
    }
    return BRUSHSYM_OK;
}
