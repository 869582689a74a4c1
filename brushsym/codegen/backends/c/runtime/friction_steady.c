/* steady state with limited friction (brushsym.solvers.friction.steady_state) */
/* default numbers of characteristics (brushsym.solvers.friction.DEFAULT_LINES) */
static int bsf_default_lines(int theory, int patch)
{
    if (theory == BRUSHSYM_CLASSIC)
        return patch == BRUSHSYM_RECTANGLE ? 16 : 48;
    return patch == BRUSHSYM_RECTANGLE ? 64 : 48;
}

/* panels across the patch and their node counts (friction._lines, friction._arcs,
   friction.rectangle_arc_panels) */
static int bsf_panels(int theory, int patch, int m, int *counts)
{
    if (theory == BRUSHSYM_EXACT && patch == BRUSHSYM_RECTANGLE) {
        int p0 = (m + 7) / 8, p2 = (m + 3) / 4;
        if (p0 < 3)
            p0 = 3;
        if (p2 < 4)
            p2 = 4;
        counts[0] = p0;
        counts[1] = m - p0 - p2 > 2 ? m - p0 - p2 : 2;
        counts[2] = p2;
        return 3;
    }
    counts[0] = m;
    return 1;
}

int brushsym_friction_size(int theory, int patch, int n, int m, size_t *ndoubles, brushsym_error *err)
{
    int counts[3], np, i;
    size_t ne = 0, lines, gauss = 0;
    if (!ndoubles)
        return bsf_fail(err, BRUSHSYM_E_NULL, 0, "ndoubles is not NULL");
    *ndoubles = 0;
    if (theory != BRUSHSYM_CLASSIC && theory != BRUSHSYM_EXACT)
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 0,
                        "condition theory is BRUSHSYM_CLASSIC (Sect. 4) or BRUSHSYM_EXACT (Sect. 3) violated");
    if (patch != BRUSHSYM_RECTANGLE && patch != BRUSHSYM_ELLIPSE)
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 0,
                        "condition patch is BRUSHSYM_RECTANGLE (55) or BRUSHSYM_ELLIPSE (65) violated");
    if (n < 2 || n > BRUSHSYM_FRICTION_MAX_STEPS || n % 2 != 0)
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 0,
                        "condition steps n an even integer in [2, 20000] (Simpson's rule along the "
                        "characteristics; cap on memory and time) violated");
    if (m <= 0)
        m = bsf_default_lines(theory, patch);
    if (m < 2 || m > BRUSHSYM_FRICTION_MAX_LINES)
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 0,
                        "condition characteristics m an integer in [2, 4000] (cap on memory and time) violated");
    np = bsf_panels(theory, patch, m, counts);
    for (i = 0; i < np; i++) {
        ne += (size_t)counts[i];
        gauss += 2 * (size_t)counts[i];
    }
    /* split arcs of the exact rectangle count twice */
    lines = (theory == BRUSHSYM_EXACT && patch == BRUSHSYM_RECTANGLE) ? 2 * ne : ne;
    if (lines * (size_t)(n + 1) > BRUSHSYM_FRICTION_MAX_NODES)
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 0,
                        "condition characteristics x (steps + 1) <= 1e7 (cap on memory and time) violated");
    *ndoubles = gauss + 2 * ne + lines + 4 * lines * (size_t)(n + 1);
    return bsf_ok(err);
}

static double bsf_half_length(const brushsym_friction *ws, double y)
{
    return bsf_xl(ws->patch, ws->a, ws->b, y);
}

static double bsf_pressure(const brushsym_friction *ws, double x, double y)
{
    return bsf_qz(ws->patch, ws->pressure, ws->a, ws->b, ws->Fz, x, y);
}

/* friction._rise: travel after which the arc of curvature kap through (0, eta) has risen by dy */
/* one characteristic from varsigma = st to en on the circle with foot e0 (sign S), weight w0 */
static void bsf_arc(brushsym_friction *ws, size_t line, double kap, double S, double e0, double w0,
                    double st, double en)
{
    int j, n = ws->n;
    double h = (st - en) / n, wl = w0 * (1.0 - kap * e0);
    double *x = ws->x + line * (size_t)(n + 1), *y = ws->y + line * (size_t)(n + 1);
    double *w = ws->w + line * (size_t)(n + 1);
    for (j = 0; j <= n; j++) {
        bsf_arc_point(kap, S, e0, st + (en - st) * ((double)j / n), x + j, y + j);
        w[j] = wl * h * bsf_simpson(j, n);
    }
    ws->h[line] = h;
}

/* Simpson's weight of node j of n / 2 steps (nh = n / 2) from the weight w of node 2 j of n steps:
   the step doubles, the factor 1/3, 2/3 of node 2 j becomes 1/3 (ends), 4/3 (odd j), 2/3 (even j) */
static double bsf_half_weight(double w, int j, int nh)
{
    return (j % 2 == 1 && j != nh) ? 4.0 * w : 2.0 * w;
}

static int bsf_build_grid(brushsym_friction *ws, double pg, brushsym_error *err)
{
    int n = ws->n, p, i, j;
    size_t ne = 0, L = 0, k, N;
    double a = ws->a, b = ws->b, A;
    if (ws->theory == BRUSHSYM_CLASSIC) {
        const double *t = ws->gt[0], *wt = ws->gw[0];
        for (i = 0; i < ws->m; i++) {
            double eta, weta, xl, h;
            double *x = ws->x + (size_t)i * (n + 1), *y = ws->y + (size_t)i * (n + 1);
            double *w = ws->w + (size_t)i * (n + 1);
            if (ws->patch == BRUSHSYM_RECTANGLE) {
                eta = b * t[i];
                weta = b * wt[i];
            } else {
                double th = 0.5 * BSF_PI * t[i];
                eta = b * sin(th);
                weta = b * cos(th) * 0.5 * BSF_PI * wt[i];
            }
            xl = bsf_half_length(ws, eta);
            h = 2.0 * xl / n;
            for (j = 0; j <= n; j++) {
                x[j] = xl - h * j;
                y[j] = eta;
                w[j] = weta * h * bsf_simpson(j, n);
            }
            ws->h[i] = h;
        }
        L = (size_t)ws->m;
    } else {
        double kap = fabs(pg), S = pg < 0 ? -1.0 : 1.0, brk[4];
        if (ws->patch == BRUSHSYM_RECTANGLE) {
            double tmp, e2, e4, e2c;
            bsf_rect_corner_feet(a, b, kap, &e2, &e4);
            e2c = e2 > e4 ? e2 : e4;
            brk[0] = e4;
            brk[1] = -b;
            brk[2] = e2c < b ? e2c : b;
            brk[3] = b;
            /* sort the four breaks (as Python's sorted) */
            for (i = 1; i < 4; i++)
                for (j = i; j > 0 && brk[j - 1] > brk[j]; j--) {
                    tmp = brk[j];
                    brk[j] = brk[j - 1];
                    brk[j - 1] = tmp;
                }
        } else {
            brk[0] = -b;
            brk[1] = b;
        }
        /* the arc through the corner (a, b) meets x = a at the fraction zc of its radius (tangent at 1) */
        double zc = 0.0, lam;
        if (ws->patch == BRUSHSYM_RECTANGLE && kap > 0.0) {
            zc = kap * a / (1.0 - kap * brk[2]);
            zc = zc < 1.0 ? zc : 1.0;
        }
        lam = zc * zc;
        for (p = 0; p < ws->npanel; p++) {
            double r0 = brk[p], r1 = brk[p + 1];
            /* the change of variable of the panel (friction._arcs): a smooth step (square-root ends at
               both), leaning to r1 by lam (the rectangle's whole arcs through the leading edge, [-b, eta_2],
               friction._leaning_gauss) or one-sided (the arcs through the side, a square-root end at b only,
               friction._upper_gauss) */
            int rule = ws->patch != BRUSHSYM_RECTANGLE ? 0 : (p == 2 ? 2 : (p == 1 && brk[1] == -b ? 1 : 0));
            double lp = rule == 2 ? 1.0 : lam; /* the one-sided map: leaning by 1 */
            for (i = 0; i < ws->counts[p]; i++) {
                double t = 0.5 * (ws->gt[p][i] + 1.0), wq = 0.5 * ws->gw[p][i], u = 1.0 - t;
                if (rule != 0) {
                    ws->eta[ne] = r0 + (r1 - r0) * ((1.0 - lp) * t + lp * (1.0 - u * u));
                    ws->weta[ne] = wq * (r1 - r0) * ((1.0 - lp) + lp * 2.0 * u);
                } else {
                    ws->eta[ne] = r0 + (r1 - r0) * (3 * t * t - 2 * t * t * t);
                    ws->weta[ne] = wq * (r1 - r0) * 6 * t * (1 - t);
                }
                ne++;
            }
        }
        for (k = 0; k < ne; k++) {
            double eta = ws->eta[k], hi, lo;
            if (ws->patch == BRUSHSYM_RECTANGLE)
                bsf_rect_reach(eta, a, b, kap, &lo, &hi);
            else {
                hi = bsf_ellipse_reach(eta, a, b, kap);
                lo = 0.0;
            }
            if (lo > 0.0) {
                bsf_arc(ws, L++, kap, S, eta, ws->weta[k], hi, lo);
                bsf_arc(ws, L++, kap, S, eta, ws->weta[k], -lo, -hi);
            } else {
                bsf_arc(ws, L++, kap, S, eta, ws->weta[k], hi, -hi);
            }
        }
    }
    ws->lines = L;
    ws->phi_gamma = pg;
    ws->have_grid = 0;
    /* self-checks of check_grid and of the load (check_result) */
    N = L * (size_t)(n + 1);
    ws->area = ws->load = ws->qmax = ws->mload = 0.0;
    ws->area_h = ws->load_h = ws->mload_h = 0.0;
    for (k = 0; k < N; k++) {
        double x = ws->x[k], y = ws->y[k], g, q, wh;
        int jn = (int)(k % (size_t)(n + 1));
        if (!(isfinite(x) && isfinite(y) && isfinite(ws->w[k])))
            return bsf_fail(err, BRUSHSYM_E_CONDITION, k,
                            "condition self-check 'grid finite': nodes, weights and steps of the "
                            "characteristics finite violated");
        if (!(ws->w[k] >= 0.0))
            return bsf_fail(err, BRUSHSYM_E_CONDITION, k,
                            "condition self-check 'grid weights': quadrature weights >= 0 violated");
        g = bsf_gauge(ws->patch, x, y, a, b);
        if (!(g <= 1.0 + 1e-9))
            return bsf_fail(err, BRUSHSYM_E_CONDITION, k,
                            "condition self-check 'grid in the patch': every node of the characteristics "
                            "in the patch violated");
        q = bsf_pressure(ws, x, y);
        if (!(isfinite(q) && q >= 0.0))
            return bsf_fail(err, BRUSHSYM_E_CONDITION, k,
                            "condition pressure q_z >= 0 and finite at the nodes violated");
        ws->qz[k] = q;
        ws->area += ws->w[k];
        ws->load += ws->w[k] * q;
        ws->mload += ws->w[k] * q * hypot(x, y);
        /* the grid of n / 2 steps: the even nodes, Simpson's weights of n / 2 (bsf_half_weight) */
        if (n % 4 == 0 && jn % 2 == 0) {
            wh = bsf_half_weight(ws->w[k], jn / 2, n / 2);
            ws->area_h += wh;
            ws->load_h += wh * q;
            ws->mload_h += wh * q * hypot(x, y);
        }
        if (q > ws->qmax)
            ws->qmax = q;
    }
    A = ws->patch == BRUSHSYM_RECTANGLE ? 4.0 * a * b : BSF_PI * a * b;
    if (!(fabs(ws->area - A) / A <= BSF_AREA_TOL))
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 0,
                        "condition self-check 'grid area': the characteristics' quadrature area equals the "
                        "patch's to 0.001 (relative) violated; more characteristics m may help");
    if (!(fabs(ws->load - ws->Fz) / ws->Fz <= BSF_LOAD_TOL))
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 0,
                        "condition self-check 'load': the quadrature's total load sum w q_z equals Fz to "
                        "0.001 (relative) violated; more steps n or characteristics m may help");
    ws->have_grid = 1;
    return bsf_ok(err);
}

int brushsym_friction_init(brushsym_friction *ws, double *buf, size_t nbuf, int theory, int patch,
                           int pressure, double a, double b, double Fz, double mu, double kxx,
                           double kxy, double kyy, int n, int m, brushsym_error *err)
{
    size_t need, lines, N;
    int rc, p, ne = 0;
    double det;
    double *q;
    if (!ws)
        return bsf_fail(err, BRUSHSYM_E_NULL, 0, "the workspace ws is not NULL");
    ws->have_grid = 0;
    if (!buf)
        return bsf_fail(err, BRUSHSYM_E_NULL, 1, "the buffer buf is not NULL");
    rc = brushsym_friction_size(theory, patch, n, m, &need, err);
    if (rc)
        return rc;
    if (nbuf < need)
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 2,
                        "condition nbuf >= brushsym_friction_size (room for the grid) violated");
    rc = bsf_check_tyre(patch, pressure, a, b, Fz, mu, kxx, kxy, kyy, err);
    if (rc)
        return rc;
    det = kxx * kyy - kxy * kxy;
    ws->theory = theory;
    ws->patch = patch;
    ws->pressure = pressure;
    ws->n = n;
    ws->m = m > 0 ? m : bsf_default_lines(theory, patch);
    ws->a = a;
    ws->b = b;
    ws->Fz = Fz;
    ws->mu = mu;
    ws->kxx = kxx;
    ws->kxy = kxy;
    ws->kyy = kyy;
    ws->iso = kxy == 0.0 && kxx == kyy;
    ws->kinv[0] = kyy / det;
    ws->kinv[1] = -kxy / det;
    ws->kinv[2] = -kxy / det;
    ws->kinv[3] = kxx / det;
    ws->npanel = bsf_panels(theory, patch, ws->m, ws->counts);
    q = buf;
    for (p = 0; p < ws->npanel; p++) {
        ws->gt[p] = q;
        ws->gw[p] = q + ws->counts[p];
        bsf_leggauss(ws->counts[p], ws->gt[p], ws->gw[p]);
        q += 2 * ws->counts[p];
        ne += ws->counts[p];
    }
    lines = (theory == BRUSHSYM_EXACT && patch == BRUSHSYM_RECTANGLE) ? 2 * (size_t)ne : (size_t)ne;
    N = lines * (size_t)(n + 1);
    ws->cap_lines = lines;
    ws->eta = q;
    ws->weta = q + ne;
    ws->h = q + 2 * ne;
    q += 2 * ne + lines;
    ws->x = q;
    ws->y = q + N;
    ws->w = q + 2 * N;
    ws->qz = q + 3 * N;
    ws->lines = 0;
    ws->phi_gamma = 0.0;
    if (theory == BRUSHSYM_CLASSIC)
        return bsf_build_grid(ws, 0.0, err);
    return bsf_ok(err);
}

#define BSF_LANES 4

/* the march along one characteristic (friction._march): its nodes, state and sums */
typedef struct bsf_lane {
    const double *x, *y, *w, *qz;
    int stride, nh;     /**< 1 (the grid of n steps) or 2 (its even nodes: n / 2 steps) */
    double h, u0x, u0y, u1x, u1y, Fx, Fy, Mz, slid;
    double B1[4], B2[4]; /**< the adhesion update u = B T of the first step (c = h / 2) and of the others (c = 2 h / 3) */
} bsf_lane;

/* step j of the BDF2 return map on a lane; returns 1 if the friction-bound self-check fails */
static inline int bsf_node(const brushsym_friction *ws, bsf_lane *l, int jj, double sx, double sy, double ph,
                           double chi_psi, int coupled, double big)
{
    const double *x = l->x, *y = l->y, *qz = l->qz;
    int j = l->stride * jj;
    double gx = sx - ph * y[j], gy = sy + ph * x[j], c, Tx, Ty, vx, vy, e = 0.0, mq, qx, qy, wj;
    int over;
    if (jj == 1) {
        c = 0.5 * l->h;
        Tx = c * (gx + sx - ph * y[0]);
        Ty = c * (gy + sy + ph * x[0]);
    } else {
        c = (2.0 / 3.0) * l->h;
        Tx = (4.0 / 3.0) * l->u1x - (1.0 / 3.0) * l->u0x + c * gx;
        Ty = (4.0 / 3.0) * l->u1y - (1.0 / 3.0) * l->u0y + c * gy;
    }
    mq = isfinite(ws->mu) ? ws->mu * qz[j] : INFINITY;
    if (coupled) {
        const double *B = jj == 1 ? l->B1 : l->B2;
        e = c * chi_psi * ph;
        vx = B[0] * Tx + B[1] * Ty;
        vy = B[2] * Tx + B[3] * Ty;
    } else {
        vx = Tx;
        vy = Ty;
    }
    if (ws->iso) {
        double rho = mq / ws->kxx;
        over = bsf_norm_gt(vx, vy, rho);
        if (over) {
            if (coupled)
                bsf_coupled_return(Tx, Ty, rho, e, &vx, &vy);
            else {
                double fac = rho / bsf_norm(Tx, Ty);
                vx = vx * fac;
                vy = vy * fac;
            }
        }
    } else {
        over = bsf_norm_gt(ws->kxx * vx + ws->kxy * vy, ws->kxy * vx + ws->kyy * vy, mq);
        if (over)
            bsf_aniso_return(Tx, Ty, mq, ws->kinv, ws->kxx, ws->kxy, ws->kyy, e, c, &vx, &vy);
    }
    bsf_shear_stress(vx, vy, ws->kxx, ws->kxy, ws->kyy, &qx, &qy);
    if (isfinite(ws->mu) && bsf_norm_gt(qx, qy, ws->mu * qz[j] * (1 + BSF_BOUND_TOL) + BSF_BOUND_TOL * big))
        return 1;
    wj = l->stride == 1 ? l->w[j] : bsf_half_weight(l->w[j], jj, l->nh);
    l->Fx += wj * qx;
    l->Fy += wj * qy;
    l->Mz += wj * bsf_moment_density(x[j], y[j], qx, qy);
    if (over)
        l->slid += wj;
    l->u0x = l->u1x;
    l->u0y = l->u1y;
    l->u1x = vx;
    l->u1y = vy;
    return 0;
}

/* the march of every characteristic on the nodes of stride 1 (n steps) or 2 (n / 2 steps); the
   sums Fx, Fy, Mz and the sliding area in acc[0..3] */
static int bsf_march_all(const brushsym_friction *ws, int stride, double sx, double sy, double ph, double chi_psi,
                         int coupled, double big, double *acc, brushsym_error *err)
{
    int n = ws->n, nh = ws->n / stride, j, q;
    size_t i, L = ws->lines;
    acc[0] = acc[1] = acc[2] = acc[3] = 0.0;
    /* BSF_LANES characteristics at a time: their marches are independent, interleaved they overlap */
    for (i = 0; i < L; i += BSF_LANES) {
        bsf_lane ln[BSF_LANES];
        int nb = L - i < BSF_LANES ? (int)(L - i) : BSF_LANES;
        for (q = 0; q < nb; q++) {
            size_t off = (i + (size_t)q) * (size_t)(n + 1);
            ln[q].x = ws->x + off;
            ln[q].y = ws->y + off;
            ln[q].w = ws->w + off;
            ln[q].qz = ws->qz + off;
            ln[q].stride = stride;
            ln[q].nh = nh;
            ln[q].h = stride * ws->h[i + (size_t)q];
            ln[q].u0x = ln[q].u0y = ln[q].u1x = ln[q].u1y = 0.0;
            ln[q].Fx = ln[q].Fy = ln[q].Mz = ln[q].slid = 0.0;
            if (coupled) {
                bsf_adhesion_matrix(0.5 * ln[q].h, chi_psi, ph, ln[q].B1, ln[q].B1 + 1, ln[q].B1 + 2, ln[q].B1 + 3);
                bsf_adhesion_matrix((2.0 / 3.0) * ln[q].h, chi_psi, ph, ln[q].B2, ln[q].B2 + 1, ln[q].B2 + 2,
                                    ln[q].B2 + 3);
            }
        }
        for (j = 1; j <= nh; j++)
            for (q = 0; q < nb; q++)
                if (bsf_node(ws, &ln[q], j, sx, sy, ph, chi_psi, coupled, big)) {
                    return bsf_fail(err, BRUSHSYM_E_CONDITION,
                                    (i + (size_t)q) * (size_t)(n + 1) + (size_t)(stride * j),
                                    "condition self-check 'friction bound': |K_t u_t| <= mu q_z at every node "
                                    "violated, Eq. (4a)");
                }
        for (q = 0; q < nb; q++) {
            acc[0] += ln[q].Fx;
            acc[1] += ln[q].Fy;
            acc[2] += ln[q].Mz;
            acc[3] += ln[q].slid;
        }
    }
    return BRUSHSYM_OK;
}

/* forces and moment finite, and within the bounds mu load (force) and mu mload (moment) */
static int bsf_check_sums(const brushsym_friction *ws, const double *acc, double load, double mload,
                          brushsym_error *err)
{
    double F;
    if (!(isfinite(acc[0]) && isfinite(acc[1]) && isfinite(acc[2])))
        return bsf_fail(err, BRUSHSYM_E_NONFINITE_OUTPUT, 0,
                        "condition forces and moment finite (the slips, spin and stiffness give deflections and "
                        "shear stresses (7) representable in double precision) violated, Eq. (7)");
    if (isfinite(ws->mu)) {
        F = hypot(acc[0], acc[1]);
        if (!(F <= ws->mu * load * (1 + 1e-9) + 1e-300 && fabs(acc[2]) <= ws->mu * mload * (1 + 1e-9) + 1e-300))
            return bsf_fail(err, BRUSHSYM_E_CONDITION, 0,
                            "condition self-check 'force bound': |F| <= mu sum w q_z and |Mz| <= mu sum w q_z |x| "
                            "violated, Eq. (4a)");
    }
    return BRUSHSYM_OK;
}

/* the checks of the operating point and the grid of its phi_gamma; chi_psi of the point */
static int bsf_prepare(brushsym_friction *ws, double sx, double sy, double ph, double cg, double *out,
                       double *chi_psi, brushsym_error *err)
{
    int rc;
    *chi_psi = 0.0;
    if (!ws)
        return bsf_fail(err, BRUSHSYM_E_NULL, 0, "the workspace ws is not NULL");
    if (!out)
        return bsf_fail(err, BRUSHSYM_E_NULL, 5, "the output array out is not NULL");
    out[0] = out[1] = out[2] = out[3] = NAN;
    if (!ws->x)
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 0,
                        "condition the workspace is prepared by brushsym_friction_init violated");
    if (!(isfinite(sx) && isfinite(sy) && isfinite(ph) && isfinite(cg)))
        return bsf_fail(err, BRUSHSYM_E_NONFINITE_INPUT, !isfinite(sx) ? 1 : !isfinite(sy) ? 2 : !isfinite(ph) ? 3 : 4,
                        "condition sigma_x, sigma_y, phi, chi_gamma finite (no NaN or infinity) violated, Eq. (1)");
    if (ws->theory == BRUSHSYM_EXACT) {
        double pg = cg * ph;
        *chi_psi = 1.0 - cg;
        if (!isfinite(pg))
            return bsf_fail(err, BRUSHSYM_E_CONDITION, 4, "condition phi_gamma = chi_gamma phi finite violated, Eq. (2c)");
        if (!(ws->b * fabs(pg) < 1.0))
            return bsf_fail(err, BRUSHSYM_E_CONDITION, 4,
                            "condition b |chi_gamma phi| < 1: every point of the patch on the near side of the "
                            "cambering centre, y sgn(phi_gamma) < 1/|phi_gamma| violated, Eq. (54a/54b)");
        if (ws->patch == BRUSHSYM_ELLIPSE && !((ws->a * ws->a - ws->b * ws->b) * fabs(pg) <= ws->b))
            return bsf_fail(err, BRUSHSYM_E_CONDITION, 4,
                            "condition a^2 <= b (b + 1/|phi_gamma|): the whole front half is the leading edge "
                            "(stated in the text of Sect. 3.3) violated");
        if (!ws->have_grid || pg != ws->phi_gamma) {
            rc = bsf_build_grid(ws, pg, err);
            if (rc)
                return rc;
        }
    } else if (!ws->have_grid) {
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 0,
                        "condition the workspace is prepared by brushsym_friction_init violated");
    }
    return BRUSHSYM_OK;
}

int brushsym_steady_forces(brushsym_friction *ws, double sx, double sy, double ph, double cg, double *out,
                           brushsym_error *err)
{
    int rc;
    double chi_psi, acc[4], big;
    rc = bsf_prepare(ws, sx, sy, ph, cg, out, &chi_psi, err);
    if (rc)
        return rc;
    big = isfinite(ws->mu) ? ws->mu * ws->qmax : 0.0;
    rc = bsf_march_all(ws, 1, sx, sy, ph, chi_psi, chi_psi * ph != 0.0, big, acc, err);
    if (rc)
        return rc;
    rc = bsf_check_sums(ws, acc, ws->load, ws->mload, err);
    if (rc)
        return rc;
    out[0] = acc[0];
    out[1] = acc[1];
    out[2] = acc[2];
    out[3] = acc[3] / ws->area;
    return bsf_ok(err);
}

int brushsym_steady_forces_extrapolated(brushsym_friction *ws, double sx, double sy, double ph, double cg,
                                        double *out, brushsym_error *err)
{
    int rc, i;
    double chi_psi, acc[4], hal[4], big;
    rc = bsf_prepare(ws, sx, sy, ph, cg, out, &chi_psi, err);
    if (rc)
        return rc;
    if (ws->n % 4 != 0)
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 0,
                        "condition steps n a multiple of 4 (the run at n / 2 steps of the extrapolation uses "
                        "Simpson's rule too) violated");
    {
        double A = ws->patch == BRUSHSYM_RECTANGLE ? 4.0 * ws->a * ws->b : BSF_PI * ws->a * ws->b;
        if (!(fabs(ws->area_h - A) / A <= BSF_AREA_TOL))
            return bsf_fail(err, BRUSHSYM_E_CONDITION, 0,
                            "condition self-check 'grid area' of the run at n / 2 steps: the quadrature area "
                            "equals the patch's to 0.001 (relative) violated; more characteristics m may help");
        if (!(fabs(ws->load_h - ws->Fz) / ws->Fz <= BSF_LOAD_TOL))
            return bsf_fail(err, BRUSHSYM_E_CONDITION, 0,
                            "condition self-check 'load' of the run at n / 2 steps: sum w q_z equals Fz to 0.001 "
                            "(relative) violated; more steps n may help");
    }
    big = isfinite(ws->mu) ? ws->mu * ws->qmax : 0.0;
    rc = bsf_march_all(ws, 1, sx, sy, ph, chi_psi, chi_psi * ph != 0.0, big, acc, err);
    if (rc)
        return rc;
    rc = bsf_check_sums(ws, acc, ws->load, ws->mload, err);
    if (rc)
        return rc;
    rc = bsf_march_all(ws, 2, sx, sy, ph, chi_psi, chi_psi * ph != 0.0, big, hal, err);
    if (rc)
        return rc;
    rc = bsf_check_sums(ws, hal, ws->load_h, ws->mload_h, err);
    if (rc)
        return rc;
    /* Richardson: the march is second order in the step, F(n) + (F(n) - F(n / 2)) / 3; its bound
       |F| <= mu (4 load(n) + load(n / 2)) / 3 follows from those of the two runs */
    for (i = 0; i < 3; i++)
        out[i] = acc[i] + (acc[i] - hal[i]) / 3.0;
    out[3] = acc[3] / ws->area;
    rc = bsf_check_sums(ws, out, (4.0 * ws->load + ws->load_h) / 3.0, (4.0 * ws->mload + ws->mload_h) / 3.0, err);
    if (rc) {
        out[0] = out[1] = out[2] = out[3] = NAN;
        return rc;
    }
    return bsf_ok(err);
}
