/* transient step with limited friction (brushsym.solvers.transient.step_arrays) */
#define BST_ENTRY_ITER 60 /* transient.ENTRY_ITER */
#define BST_ENTRY_TOL 1e-14 /* transient.ENTRY_TOL */
/* The geometry of a step at each node, BST_GEO doubles (kept in the state and reused by the next step
   while ds, the spins phi_gamma and phi_psi, the semilengths and the step before are the same): two
   reads of a field, BST_READ doubles each (the foot over this step, and the foot over the step before
   for the BDF2): kind (0 none, 1 one node, 2 four nodes along a row, 3 cubic along and across the
   rows), the first node, the number of rows, four weights along the rows and up to four across them;
   then the time T in contact during the step, whether the foot is in the old patch, and the adhesion
   increment d = M sigma + phi v of transient._increment (M 2x2 row major, v 2). */
#define BST_READ 11
#define BST_G_T (2 * BST_READ)
#define BST_G_IN (2 * BST_READ + 1)
#define BST_G_M (2 * BST_READ + 2)
#define BST_G_V (2 * BST_READ + 6)
#define BST_GEO (2 * BST_READ + 8)
#define BST_KEY 9

int brushsym_transient_size(int theory, int patch, int n, int m, size_t *ndoubles, brushsym_error *err)
{
    size_t N;
    if (!ndoubles)
        return bsf_fail(err, BRUSHSYM_E_NULL, 0, "ndoubles is not NULL");
    *ndoubles = 0;
    if (theory != BRUSHSYM_CLASSIC && theory != BRUSHSYM_EXACT)
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 0,
                        "condition theory is BRUSHSYM_CLASSIC (Sect. 4) or BRUSHSYM_EXACT (Sect. 3) violated");
    if (patch != BRUSHSYM_RECTANGLE && patch != BRUSHSYM_ELLIPSE)
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 1,
                        "condition patch is BRUSHSYM_RECTANGLE (55) or BRUSHSYM_ELLIPSE (65) violated");
    if (n < 4 || n > 20000 || n % 2 != 0)
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 2,
                        "condition columns n an even integer in [4, 20000] (Simpson's rule along the rows; cap on "
                        "memory and time) violated");
    if (m < (theory == BRUSHSYM_CLASSIC ? 1 : 3) || m > 4000)
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 3,
                        "condition rows m an integer in [1, 4000] (classic) or [3, 4000] (exact) violated");
    N = (size_t)m * (size_t)(n + 1);
    if (N > 10000000)
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 3, "condition grid nodes m (n + 1) <= 1e7 violated");
    /* grid and fields 11 N, rows m, row quadrature 2 m (a single row: 200 Gauss nodes for its load), the
       inverse denominators of the Lagrange weights across the rows 4 m, the families and travels of the rows
       along the arcs on the rectangle 3 m, the geometry of the step BST_GEO N */
    *ndoubles = (11 + BST_GEO) * N + 10 * (size_t)m + (m == 1 ? 400 : 0);
    return bsf_ok(err);
}

/* Gauss-Lobatto-Legendre nodes (increasing, with the ends -1, 1) and weights on [-1, 1] */
static void bst_lobatto(int m, double *t, double *w)
{
    int N = m - 1, i, j, it;
    t[0] = -1.0;
    t[m - 1] = 1.0;
    for (i = 1; i < m - 1; i++) {
        double z = -cos(BSF_PI * i / N);
        for (it = 0; it < 100; it++) {
            double p0 = 1.0, p1 = z, dp, d2p, dz;
            for (j = 2; j <= N; j++) {
                double p2 = ((2.0 * j - 1.0) * z * p1 - (j - 1.0) * p0) / j;
                p0 = p1;
                p1 = p2;
            }
            dp = N * (z * p1 - p0) / (z * z - 1.0);
            d2p = (2.0 * z * dp - N * (N + 1.0) * p1) / (1.0 - z * z);
            dz = dp / d2p;
            z -= dz;
            if (fabs(dz) <= 1e-16 && it > 1)
                break;
        }
        t[i] = z;
    }
    for (i = 0; i < m; i++) {
        double z = t[i], p0 = 1.0, p1 = z;
        for (j = 2; j <= N; j++) {
            double p2 = ((2.0 * j - 1.0) * z * p1 - (j - 1.0) * p0) / j;
            p0 = p1;
            p1 = p2;
        }
        w[i] = 2.0 / (m * (m - 1.0) * p1 * p1);
    }
}

/* the constants of the state that the per-node functions read, copied out of the state into the loops'
   locals (so that the compiler keeps them in registers across the stores of the loops) */
typedef struct bst_mat {
    int iso;
    double kxx, kxy, kyy, mu, kinv[4];
    size_t nodes;
} bst_mat;

static bst_mat bst_mat_of(const brushsym_transient *st)
{
    bst_mat mt;
    int j;
    mt.iso = st->iso;
    mt.kxx = st->kxx;
    mt.kxy = st->kxy;
    mt.kyy = st->kyy;
    mt.mu = st->mu;
    for (j = 0; j < 4; j++)
        mt.kinv[j] = st->kinv[j];
    mt.nodes = st->nodes;
    return mt;
}

/* the self-checks at node k, deflection (ux, uy) there, bd the bound there and big the largest: the first
   node whose deflection is not finite (bad_f) and the first finite one beyond the friction bound (bad_b),
   st->nodes while there is none (called node by node in the step's loop and by bst_check_bound) */
BSF_NODE void bst_check_node(const bst_mat *mt, size_t k, double ux, double uy, double bd, double big, size_t *bad_f,
                              size_t *bad_b)
{
    double qx, qy;
    if (!(isfinite(ux) && isfinite(uy))) {
        if (*bad_f == mt->nodes)
            *bad_f = k;
        return;
    }
    if (!isfinite(mt->mu) || *bad_b != mt->nodes)
        return;
    bsf_shear_stress(ux, uy, mt->kxx, mt->kxy, mt->kyy, &qx, &qy);
    if (bsf_norm_gt(qx, qy, bd * (1 + BSF_BOUND_TOL) + BSF_BOUND_TOL * big))
        *bad_b = k;
}

/* the failure of the checks of bst_check_node, a node not finite first */
static int bst_check_report(const brushsym_transient *st, size_t bad_f, size_t bad_b, const char *what_finite,
                            const char *what_bound, brushsym_error *err)
{
    if (bad_f < st->nodes)
        return bsf_fail(err, BRUSHSYM_E_NONFINITE_OUTPUT, bad_f, what_finite);
    if (bad_b < st->nodes)
        return bsf_fail(err, BRUSHSYM_E_CONDITION, bad_b, what_bound);
    return bsf_ok(err);
}

/* the largest bound: that of the largest q0 (a product with positive factors is monotone in each, also in
   rounding) */
static double bst_big(const brushsym_transient *st, double f1, double f2)
{
    return st->mu * st->qmax * f1 * f2;
}

static int bst_check_bound(const brushsym_transient *st, const double *ux, const double *uy, double a, double Fz,
                           const char *what_finite, const char *what_bound, brushsym_error *err)
{
    size_t k, bad_f = st->nodes, bad_b = st->nodes;
    double f1 = Fz / st->Fz0, f2 = st->a0 / a, big = bst_big(st, f1, f2);
    bst_mat mt = bst_mat_of(st);
    for (k = 0; k < st->nodes; k++)
        bst_check_node(&mt, k, ux[k], uy[k], st->mu * st->q0[k] * f1 * f2, big, &bad_f, &bad_b);
    return bst_check_report(st, bad_f, bad_b, what_finite, what_bound, err);
}

/* the rows of each family of the rows along the arcs on the rectangle (transient.rectangle_arc_families) */
static void bst_arc_families(int m, int *counts)
{
    int p0 = (m + 15) / 16, p3 = (m + 7) / 8;
    p0 = p0 > 4 ? p0 : 4;
    p3 = p3 > 4 ? p3 : 4;
    counts[0] = counts[1] = p0;
    counts[2] = m - 2 * p0 - p3;
    counts[3] = p3;
}

/* the family of the point with foot eta and travel vs on its arc (transient.ArcRows.family) */
static inline int bst_family(const brushsym_transient *st, double eta, double vs)
{
    if (eta < -st->b)
        return vs >= 0.0 ? 0 : 1;
    return eta <= st->ge2 ? 2 : 3;
}

/* the feet at the ends of family f (transient.ArcRows.bounds) */
static void bst_bounds(const brushsym_transient *st, int f, double *lo_e, double *hi_e)
{
    double b = st->b;
    *lo_e = f <= 1 ? st->ge4 : (f == 2 ? -b : st->ge2);
    *hi_e = f <= 1 ? -b : (f == 2 ? st->ge2 : b);
}

/* the foot eta clipped to the range of family f and the travels s0, s1 at column 0 and column n of the
   piece of its arc in the rectangle (transient.ArcRows.piece); returns the clipped foot */
static double bst_piece(const brushsym_transient *st, int f, double eta, double *s0, double *s1)
{
    double b = st->b, lo_e, hi_e, lo, hi;
    bst_bounds(st, f, &lo_e, &hi_e);
    eta = eta > lo_e ? eta : lo_e;
    eta = eta < hi_e ? eta : hi_e;
    bsf_rect_reach(eta, st->a0, b, st->gkap, &lo, &hi);
    *s0 = f == 1 ? -lo : hi;
    *s1 = f == 0 ? lo : -hi;
    return eta;
}

/* the row coordinate of the foot eta in family f (transient.ArcRows.t_of): the variable t in [0, 1] of the
   family's map, inverted in closed form from the nearer end (accurate to rounding in absolute terms) */
static double bst_t_of(const brushsym_transient *st, int f, double eta)
{
    double lo_e, hi_e, span, r, q, lam = st->glam[f];
    bst_bounds(st, f, &lo_e, &hi_e);
    span = hi_e - lo_e;
    r = bsf_clip01((eta - lo_e) / span);
    q = bsf_clip01((hi_e - eta) / span);
    if (lam < 0.0) {
        /* the smooth step r = 3 t^2 - 2 t^3 */
        if (r <= 0.5)
            return 0.5 - sin(BSF_PI / 6 - (2.0 / 3.0) * asin(sqrt(r)));
        return 1.0 - (0.5 - sin(BSF_PI / 6 - (2.0 / 3.0) * asin(sqrt(q))));
    }
    /* leaning: lam u^2 + (1 - lam) u - q = 0, u = 1 - t */
    return 1.0 - 2.0 * q / ((1.0 - lam) + sqrt((1.0 - lam) * (1.0 - lam) + 4.0 * lam * q));
}

/* the rows along the arcs of the camber spin gspin on the rectangle (transient._rectangle_arc_rows): in
   each family Gauss-Lobatto feet after the panel's change of variable (the smooth step on the split arcs,
   leaning by zc^2 on the whole arcs, one-sided on the arcs through the side), n + 1 nodes equally spaced in
   the travel along the row's piece, the weights of dA = (1 - kappa eta) d eta d varsigma */
static void bst_rect_arc_rows(brushsym_transient *st)
{
    int n = st->n, m = st->m, f, c, i, j = 0, counts[4];
    double kap = st->gkap, zc, *t = st->gt, *wt = st->gt + m;
    bst_arc_families(m, counts);
    zc = kap * st->a0 / (1.0 - kap * st->ge2);
    zc = zc < 1.0 ? zc : 1.0;
    /* the leaning of each family's map: the smooth step (-1) on the split arcs, zc^2, one-sided */
    st->glam[0] = st->glam[1] = -1.0;
    st->glam[2] = zc * zc;
    st->glam[3] = 1.0;
    for (f = 0; f < 4; f++) {
        double r0, r1, lam = st->glam[f];
        bst_bounds(st, f, &r0, &r1);
        st->franges[f] = j;
        bst_lobatto(counts[f], t, wt);
        for (c = 0; c < counts[f]; c++, j++) {
            double tt = c == 0 ? 0.0 : (c == counts[f] - 1 ? 1.0 : 0.5 * (t[c] + 1.0)), ww = 0.5 * wt[c];
            double eta, weta, L;
            if (lam < 0.0) {
                eta = r0 + (r1 - r0) * (3 * tt * tt - 2 * tt * tt * tt);
                weta = ww * (r1 - r0) * 6 * tt * (1 - tt);
            } else {
                double u = 1.0 - tt;
                eta = r0 + (r1 - r0) * ((1.0 - lam) * tt + lam * (1.0 - u * u));
                weta = ww * (r1 - r0) * ((1.0 - lam) + lam * 2.0 * u);
            }
            if (c == 0)
                eta = r0;
            if (c == counts[f] - 1)
                eta = r1;
            st->rows[j] = tt;
            st->rfam[j] = f;
            bst_piece(st, f, eta, st->rst + j, st->ren + j);
            L = st->rst[j] - st->ren[j];
            for (i = 0; i <= n; i++) {
                size_t k = (size_t)j * (size_t)(n + 1) + (size_t)i;
                bsf_arc_point(kap, st->gsign, eta, st->rst[j] - L * ((double)i / n), st->x0 + k, st->y0 + k);
                st->w0[k] = weta * (1.0 - kap * eta) * (L / n) * bsf_simpson(i, n);
            }
        }
    }
    st->franges[4] = m;
}

int brushsym_transient_init(brushsym_transient *st, double *buf, size_t nbuf, int theory, int patch,
                            int pressure, double a, double b, double Fz, double mu, double kxx, double kxy,
                            double kyy, int n, int m, double grid_spin, brushsym_error *err)
{
    size_t need, N, k;
    int rc, i, j;
    double det, area = 0.0, load = 0.0, A, target, *t, *wt;
    if (!st)
        return bsf_fail(err, BRUSHSYM_E_NULL, 0, "the state st is not NULL");
    st->x0 = NULL;
    if (!buf)
        return bsf_fail(err, BRUSHSYM_E_NULL, 1, "the buffer buf is not NULL");
    rc = brushsym_transient_size(theory, patch, n, m, &need, err);
    if (rc)
        return rc;
    if (nbuf < need)
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 2,
                        "condition nbuf >= brushsym_transient_size (room for the grid and the fields) violated");
    rc = bsf_check_tyre(patch, pressure, a, b, Fz, mu, kxx, kxy, kyy, err);
    if (rc)
        return rc;
    if (!isfinite(grid_spin))
        return bsf_fail(err, BRUSHSYM_E_NONFINITE_INPUT, 15, "an argument is NaN or infinite (grid_spin finite)");
    st->rfam = st->rst = st->ren = NULL;
    st->ge2 = st->ge4 = 0.0;
    st->glam[0] = st->glam[1] = st->glam[2] = st->glam[3] = 0.0;
    st->franges[0] = 0;
    st->franges[1] = st->franges[2] = st->franges[3] = st->franges[4] = m;
    if (grid_spin != 0.0) {
        if (!(theory == BRUSHSYM_EXACT))
            return bsf_fail(err, BRUSHSYM_E_CONDITION, 15,
                            "condition grid_spin != 0 only in the exact theory (the rows along its arcs (26a)) "
                            "violated, Eq. (26a)");
        if (!(b * fabs(grid_spin) < 1.0))
            return bsf_fail(err, BRUSHSYM_E_CONDITION, 15,
                            "condition b |grid_spin| < 1: the cambering centre of the rows outside the patch "
                            "violated, Eq. (54b)");
        if (patch == BRUSHSYM_ELLIPSE && !(fabs(grid_spin) * (a * a - b * b) < b))
            return bsf_fail(err, BRUSHSYM_E_CONDITION, 15,
                            "condition |grid_spin| (a^2 - b^2) < b: the arcs of the rows through (0, +-b) outside "
                            "the ellipse (the arcs with feet in [-b, b] cover it) violated, Eq. (65)");
        if (patch == BRUSHSYM_RECTANGLE) {
            bsf_rect_corner_feet(a, b, fabs(grid_spin), &st->ge2, &st->ge4);
            if (!(st->ge2 > -b))
                return bsf_fail(err, BRUSHSYM_E_CONDITION, 15,
                                "condition the arc of the rows through the corner (a, b) crossing x = 0 inside the "
                                "patch (its foot eta_2 > -b: the four families of rows of ArcRows) violated, Eq. (55)");
            if (m < 16)
                return bsf_fail(err, BRUSHSYM_E_CONDITION, 14,
                                "condition rows m >= 16 on the rectangle with grid_spin (four rows in each family of "
                                "ArcRows) violated");
        }
    }
    st->gspin = grid_spin;
    st->gkap = fabs(grid_spin);
    st->gsign = grid_spin < 0.0 ? -1.0 : 1.0;
    det = kxx * kyy - kxy * kxy;
    st->theory = theory;
    st->patch = patch;
    st->pressure = pressure;
    st->n = n;
    st->m = m;
    st->a0 = a;
    st->b = b;
    st->Fz0 = Fz;
    st->mu = mu;
    st->kxx = kxx;
    st->kxy = kxy;
    st->kyy = kyy;
    st->iso = kxy == 0.0 && kxx == kyy;
    st->kinv[0] = kyy / det;
    st->kinv[1] = -kxy / det;
    st->kinv[2] = -kxy / det;
    st->kinv[3] = kxx / det;
    N = (size_t)m * (size_t)(n + 1);
    st->nodes = N;
    st->x0 = buf;
    st->y0 = buf + N;
    st->w0 = buf + 2 * N;
    st->q0 = buf + 3 * N;
    st->ux = buf + 4 * N;
    st->uy = buf + 5 * N;
    st->px = buf + 6 * N;
    st->py = buf + 7 * N;
    st->nx = buf + 8 * N;
    st->ny = buf + 9 * N;
    st->sliding = buf + 10 * N;
    st->rows = buf + 11 * N;
    st->gt = buf + 11 * N + m;
    st->rinv = st->gt + 2 * m + (m == 1 ? 400 : 0);
    st->geo = st->rinv + 4 * (size_t)m + 3 * (size_t)m;
    st->geo_ok = 0;
    st->geo_reused = 0;
    st->row_run_nodes = 0;
    st->has_last = 0;
    for (k = 0; k < BST_KEY; k++)
        st->geo_key[k] = st->last_key[k] = 0.0;
    t = st->gt;
    wt = st->gt + m;
    st->line = m == 1;
    if (st->line) {
        t[0] = 0.0;
        wt[0] = 1.0;
    } else if (theory == BRUSHSYM_CLASSIC)
        bsf_leggauss(m, t, wt);
    else
        bst_lobatto(m, t, wt);
    if (patch == BRUSHSYM_RECTANGLE && st->gkap != 0.0) {
        st->rfam = st->rinv + 4 * (size_t)m;
        st->rst = st->rfam + m;
        st->ren = st->rst + m;
        bst_rect_arc_rows(st);
    }
    for (j = 0; j < m && !st->rfam; j++) {
        double eta, weta, xl, h;
        if (st->line) {
            eta = 0.0; /* the row y = 0 of unit width (transient.TransientModel._one_row) */
            weta = 1.0;
        } else if (patch == BRUSHSYM_RECTANGLE) {
            eta = b * t[j];
            weta = b * wt[j];
        } else {
            double th = 0.5 * BSF_PI * t[j];
            eta = b * sin(th);
            weta = b * cos(th) * 0.5 * BSF_PI * wt[j];
            if (theory == BRUSHSYM_EXACT && (j == 0 || j == m - 1)) {
                eta = j == 0 ? -b : b;
                weta = 0.0;
            }
        }
        st->rows[j] = eta / b;
        if (st->gkap != 0.0) {
            /* the arc of foot eta (transient._lobatto_rows): n + 1 nodes equally spaced in the travel */
            /* the arcs through (0, +-b) touch the ellipse there (the condition above): a single point */
            double kap = st->gkap, cc = 1.0 - kap * eta, hi = j == 0 || j == m - 1 ? 0.0 : bsf_ellipse_reach(eta, a, b, kap);
            h = 2.0 * hi / n;
            for (i = 0; i <= n; i++) {
                k = (size_t)j * (size_t)(n + 1) + (size_t)i;
                bsf_arc_point(kap, st->gsign, eta, hi - h * i, st->x0 + k, st->y0 + k);
                st->w0[k] = weta * cc * h * bsf_simpson(i, n);
            }
            continue;
        }
        xl = bsf_xl(patch, a, b, eta);
        h = 2.0 * xl / n;
        for (i = 0; i <= n; i++) {
            k = (size_t)j * (size_t)(n + 1) + (size_t)i;
            st->x0[k] = xl - h * i;
            st->y0[k] = eta;
            st->w0[k] = st->line ? h * bsf_simpson(i, n) : weta * h * bsf_simpson(i, n);
        }
    }
    /* 1 / prod_{l != k} (r_k - r_l) on the four rows from j0 (cubic Lagrange across the rows) */
    for (j = 0; j + 4 <= m; j++)
        for (i = 0; i < 4; i++) {
            double d = 1.0;
            int l;
            for (l = 0; l < 4; l++)
                if (l != i)
                    d *= st->rows[j + i] - st->rows[j + l];
            st->rinv[4 * j + i] = 1.0 / d;
        }
    for (k = 0; k < N; k++) {
        double q = bsf_qz(patch, pressure, a, b, Fz, st->x0[k], st->y0[k]);
        if (!(isfinite(q) && q >= 0.0)) {
            st->x0 = NULL;
            return bsf_fail(err, BRUSHSYM_E_CONDITION, k, "condition pressure q_z >= 0 and finite at the nodes violated");
        }
        st->q0[k] = q;
        if (k == 0 || q > st->qmax)
            st->qmax = q;
        area += st->w0[k];
        load += st->w0[k] * q;
        st->ux[k] = st->uy[k] = st->px[k] = st->py[k] = st->sliding[k] = 0.0;
    }
    A = patch == BRUSHSYM_RECTANGLE ? 4.0 * a * b : BSF_PI * a * b;
    target = Fz;
    if (st->line) {
        /* the row's length 2a, and its load: the line integral of q_z by 200-point Gauss-Legendre */
        double *gt2 = st->gt + 2, *gw2 = st->gt + 202;
        A = 2.0 * a;
        bsf_leggauss(200, gt2, gw2);
        target = 0.0;
        for (i = 0; i < 200; i++)
            target += gw2[i] * a * bsf_qz(patch, pressure, a, b, Fz, a * gt2[i], 0.0);
    }
    if (!(fabs(area - A) / A <= BSF_AREA_TOL)) {
        st->x0 = NULL;
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 0,
                        "condition self-check 'grid area': the grid's quadrature area equals the patch's to 0.001 "
                        "(relative) violated; more rows m may help");
    }
    if (!(fabs(load - target) / target <= BSF_LOAD_TOL)) {
        st->x0 = NULL;
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 0,
                        "condition self-check 'load': the grid's quadrature load sum w q_z equals Fz to 0.001 "
                        "(relative) violated; more columns n or rows m may help");
    }
    if (st->line) { /* the step of the single row: a rectangle of infinite width (transient._step) */
        st->patch = BRUSHSYM_RECTANGLE;
        st->b = INFINITY;
    }
    st->s = 0.0;
    st->a = a;
    st->Fz = Fz;
    st->has_prev = 0;
    st->a_prev = a;
    st->ds_prev = 0.0;
    st->pg_prev = 0.0;
    return bsf_ok(err);
}

int brushsym_transient_set_state(brushsym_transient *st, const double *ux, const double *uy, double s, double a,
                                 double Fz, brushsym_error *err)
{
    size_t k;
    int rc;
    if (!st || !st->x0)
        return bsf_fail(err, BRUSHSYM_E_NULL, 0, "the state st is prepared by brushsym_transient_init");
    if (!ux || !uy)
        return bsf_fail(err, BRUSHSYM_E_NULL, 1, "the fields ux, uy are not NULL");
    if (!(isfinite(s) && isfinite(a) && isfinite(Fz)))
        return bsf_fail(err, BRUSHSYM_E_NONFINITE_INPUT, 3, "condition s, a, Fz finite violated, Eq. (11)");
    if (!(a >= 1e-100 && a <= 1e100 && Fz > 0.0))
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 4,
                        "condition a (semilength, m) in [1e-100, 1e+100] and Fz > 0 violated, Eq. (55)/(65)");
    rc = bst_check_bound(st, ux, uy, a, Fz, "condition initial deflections finite violated, Eq. (11)",
                         "condition initial state admissible: |K_t u_t| <= mu q_z at every node violated, Eq. (11)",
                         err);
    if (rc)
        return rc == BRUSHSYM_E_NONFINITE_OUTPUT ? bsf_fail(err, BRUSHSYM_E_NONFINITE_INPUT, err ? err->index : 0,
                                                            "condition initial deflections finite violated, Eq. (11)")
                                                 : rc;
    for (k = 0; k < st->nodes; k++) {
        st->ux[k] = ux[k];
        st->uy[k] = uy[k];
        st->sliding[k] = 0.0;
    }
    st->s = s;
    st->a = a;
    st->Fz = Fz;
    st->has_prev = 0;
    return bsf_ok(err);
}

/* the rotation of the back-trace over beta at the camber spin pg (transient._backtrace) */
typedef struct bst_path {
    double beta, pg, c, s, sp, cp;
} bst_path;

static void bst_path_set(bst_path *p, double beta, double pg)
{
    double ang = pg * beta;
    p->beta = beta;
    p->pg = pg;
    if (pg == 0.0) {
        p->c = 1.0;
        p->s = p->sp = p->cp = 0.0;
        return;
    }
    p->c = cos(ang);
    p->s = sin(ang);
    p->sp = beta * bsf_sinc(ang);
    p->cp = beta * sin(0.5 * ang) * bsf_sinc(0.5 * ang);
}

/* position at back-traced time beta of the trajectory (16b) through (x, y) */
static void bst_back_p(const bst_path *p, double x, double y, double *xo, double *yo)
{
    if (p->pg == 0.0) {
        *xo = x + p->beta;
        *yo = y;
        return;
    }
    *xo = p->c * x - p->s * y + p->sp;
    *yo = p->s * x + p->c * y + p->cp;
}

static void bst_back(double x, double y, double beta, double pg, double *xo, double *yo)
{
    bst_path p;
    bst_path_set(&p, beta, pg);
    bst_back_p(&p, x, y, xo, yo);
}

/* the paths and rotations of a step for the bristles in contact over the whole step (T = ds) */
typedef struct bst_stepc {
    bst_path full, half;
    double cr, sr, ch, sh; /* cos, sin of pp ds and of pp ds / 2 */
} bst_stepc;

/* the four weights of the cubic along a row at fraction f of a spacing past the stencil's second node
   (Lagrange, nodes -1, 0, 1, 2) */
static void bst_row_weights(double f, double *w)
{
    w[0] = -f * (f - 1.0) * (f - 2.0) / 6.0;
    w[1] = (f + 1.0) * (f - 1.0) * (f - 2.0) / 2.0;
    w[2] = -(f + 1.0) * f * (f - 2.0) / 2.0;
    w[3] = (f + 1.0) * f * (f - 1.0) / 6.0;
}

/* the read of the old field at fractional column col and normalised row erow (transient._interp):
   cubic Lagrange along the rows from column i0 - 1 and across the rows from js[0], among the rows f0..f1 - 1
   (all rows, or the family of the foot on the rectangle's arcs) */
static void bst_interp(const brushsym_transient *st, double col, double erow, int hint, int f0, int f1, double *rd)
{
    int n = st->n, m = f1 - f0, i0, j0, k, nj, lo;
    int js[4];
    double f, *wl = rd + 3, *wr = rd + 7;
    const double *rows = st->rows;
    i0 = (int)floor(col);
    i0 = i0 < 1 ? 1 : (i0 > n - 2 ? n - 2 : i0);
    f = col - i0;
    bst_row_weights(f, wl);
    /* numpy.searchsorted(rows, erow): the number of rows below erow, walked from the row hint of
       the node (the foot is a few rows away at most; rows increasing) */
    lo = hint < f0 ? f0 : (hint > f1 ? f1 : hint);
    while (lo > f0 && rows[lo - 1] >= erow)
        lo--;
    while (lo < f1 && rows[lo] < erow)
        lo++;
    if (m == 1 || (lo < f1 && rows[lo] == erow)) {
        /* on a row (straight paths): the Lagrange weights across the rows are exactly 1 and 0 */
        js[0] = m == 1 ? f0 : lo;
        wr[0] = 1.0;
        nj = 1;
    } else if (m < 4) {
        double r;
        j0 = lo - 1;
        j0 = j0 < f0 ? f0 : (j0 > f1 - 2 ? f1 - 2 : j0);
        r = (erow - rows[j0]) / (rows[j0 + 1] - rows[j0]);
        js[0] = j0;
        wr[0] = 1.0 - r;
        wr[1] = r;
        nj = 2;
    } else {
        j0 = lo - 2;
        j0 = j0 < f0 ? f0 : (j0 > f1 - 4 ? f1 - 4 : j0);
        double d0 = erow - rows[j0], d1 = erow - rows[j0 + 1], d2 = erow - rows[j0 + 2], d3 = erow - rows[j0 + 3];
        const double *ri = st->rinv + 4 * j0;
        for (k = 0; k < 4; k++)
            js[k] = j0 + k;
        /* the Lagrange weight of row k: its inverse denominator times the product over the other rows l,
           in increasing l */
        wr[0] = ((ri[0] * d1) * d2) * d3;
        wr[1] = ((ri[1] * d0) * d2) * d3;
        wr[2] = ((ri[2] * d0) * d1) * d3;
        wr[3] = ((ri[3] * d0) * d1) * d2;
        nj = 4;
    }
    rd[0] = 3.0;
    rd[1] = (double)((size_t)js[0] * (size_t)(n + 1) + (size_t)(i0 - 1));
    rd[2] = (double)nj;
}

/* the read of one row (the foot on that row) at fractional column col in [1, n - 1) of the row
   starting at node rowoff: the weights of bst_interp with i0 = floor(col) (no clamping needed there) */
static void bst_row_read(size_t rowoff, double col, double *rd)
{
    int i0 = (int)floor(col);
    double f = col - i0;
    rd[0] = 2.0;
    rd[1] = (double)(rowoff + (size_t)(i0 - 1));
    bst_row_weights(f, rd + 3);
}

/* the read of node idx */
static void bst_node_read(size_t idx, double *rd)
{
    rd[0] = 1.0;
    rd[1] = (double)idx;
}

/* the field (ux, uy) of n + 1 columns a row at a read: along each row (four independent products
   summed pairwise), then across the rows; the tensor-product weights of transient._interp in an
   order with short dependency chains */
BSF_NODE void bst_apply(const double *rd, const double *ux, const double *uy, int n, double *ox, double *oy)
{
    size_t base = (size_t)rd[1];
    const double *rx = ux + base, *ry = uy + base, *wl = rd + 3;
    if (rd[0] == 1.0) {
        *ox = rx[0];
        *oy = ry[0];
    } else if (rd[0] == 2.0) {
        *ox = (wl[0] * rx[0] + wl[1] * rx[1]) + (wl[2] * rx[2] + wl[3] * rx[3]);
        *oy = (wl[0] * ry[0] + wl[1] * ry[1]) + (wl[2] * ry[2] + wl[3] * ry[3]);
    } else if (rd[0] == 3.0 && rd[2] == 4.0) {
        /* four rows (the general case of the exact theory's feet between rows): the loop below unrolled */
        size_t r1 = (size_t)n + 1, r2 = 2 * r1, r3 = 3 * r1;
        double ax0 = (wl[0] * rx[0] + wl[1] * rx[1]) + (wl[2] * rx[2] + wl[3] * rx[3]);
        double ay0 = (wl[0] * ry[0] + wl[1] * ry[1]) + (wl[2] * ry[2] + wl[3] * ry[3]);
        double ax1 = (wl[0] * rx[r1] + wl[1] * rx[r1 + 1]) + (wl[2] * rx[r1 + 2] + wl[3] * rx[r1 + 3]);
        double ay1 = (wl[0] * ry[r1] + wl[1] * ry[r1 + 1]) + (wl[2] * ry[r1 + 2] + wl[3] * ry[r1 + 3]);
        double ax2 = (wl[0] * rx[r2] + wl[1] * rx[r2 + 1]) + (wl[2] * rx[r2 + 2] + wl[3] * rx[r2 + 3]);
        double ay2 = (wl[0] * ry[r2] + wl[1] * ry[r2 + 1]) + (wl[2] * ry[r2 + 2] + wl[3] * ry[r2 + 3]);
        double ax3 = (wl[0] * rx[r3] + wl[1] * rx[r3 + 1]) + (wl[2] * rx[r3 + 2] + wl[3] * rx[r3 + 3]);
        double ay3 = (wl[0] * ry[r3] + wl[1] * ry[r3 + 1]) + (wl[2] * ry[r3 + 2] + wl[3] * ry[r3 + 3]);
        /* summed in the loop's order (0 + w0 a0 + w1 a1 + w2 a2 + w3 a3) */
        *ox = (((0.0 + rd[7] * ax0) + rd[8] * ax1) + rd[9] * ax2) + rd[10] * ax3;
        *oy = (((0.0 + rd[7] * ay0) + rd[8] * ay1) + rd[9] * ay2) + rd[10] * ay3;
    } else if (rd[0] == 3.0) {
        int l, nj = (int)rd[2];
        double sx = 0.0, sy = 0.0;
        for (l = 0; l < nj; l++, rx += n + 1, ry += n + 1) {
            double ax = (wl[0] * rx[0] + wl[1] * rx[1]) + (wl[2] * rx[2] + wl[3] * rx[3]);
            double ay = (wl[0] * ry[0] + wl[1] * ry[1]) + (wl[2] * ry[2] + wl[3] * ry[3]);
            sx += rd[7 + l] * ax;
            sy += rd[7 + l] * ay;
        }
        *ox = sx;
        *oy = sy;
    } else
        *ox = *oy = 0.0;
}

/* the read of a grid of semilength a at the foot (xf, yf); returns 1 where the foot is in that patch;
   onrow: the foot is on row hint (the paths of the rows, transient.step_arrays's row): no
   interpolation across the rows */
static int bst_foot(const brushsym_transient *st, double xf, double yf, double a, int hint, int onrow, double *rd)
{
    double b = st->b, xlf, tf, col, erow;
    int inside;
    if (st->patch == BRUSHSYM_ELLIPSE) {
        /* hypot(x/a, y/b) <= 1 + 1e-13 through the squares where they cannot overflow or underflow */
        double u = xf / a, v = yf / b, q = u * u + v * v;
        if (q > 1e-290 && q < 1e290)
            inside = q <= (1.0 + 1e-13) * (1.0 + 1e-13);
        else
            inside = hypot(u, v) <= 1.0 + 1e-13;
    } else
        inside = bsf_gauge(st->patch, xf, yf, a, b) <= 1.0 + 1e-13;
    if (st->rfam) {
        /* the rows along the arcs on the rectangle (transient._foot_value): the foot of the foot's arc and the
           travel on it, the piece of its family (on a row: the row's family, the foot inside where it is
           behind the row's entry), the read among the family's rows */
        double eta, vs, s0, s1, L, craw;
        int f;
        bsf_arc_coordinates(xf * (st->a0 / a), yf, st->gkap, st->gsign, &eta, &vs);
        if (onrow) {
            /* the row's own piece (its ends computed from the foot would carry the rounding of the foot) */
            f = (int)st->rfam[hint];
            s0 = st->rst[hint];
            s1 = st->ren[hint];
        } else {
            f = bst_family(st, eta, vs);
            eta = bst_piece(st, f, eta, &s0, &s1);
        }
        L = s0 - s1;
        craw = L > 0 ? (s0 - vs) / L * st->n : -1.0;
        if (onrow)
            inside = craw >= 0.0;
        col = craw < 0.0 ? 0.0 : (craw > st->n ? (double)st->n : craw);
        bst_interp(st, col, onrow ? st->rows[hint] : bst_t_of(st, f, eta), hint, st->franges[f], st->franges[f + 1],
                   rd);
        return inside;
    }
    if (st->gkap != 0.0) {
        /* the rows along arcs (transient._foot_value): the foot of the foot's arc and the travel on it */
        double eta, vs;
        bsf_arc_coordinates(xf * (st->a0 / a), yf, st->gkap, st->gsign, &eta, &vs);
        eta = eta < -b ? -b : (eta > b ? b : eta);
        xlf = bsf_ellipse_reach(eta, st->a0, b, st->gkap);
        tf = xlf > 0 ? vs / xlf : 1.0;
        erow = eta / b;
    } else {
        xlf = bsf_xl(st->patch, a, b, yf);
        tf = xlf > 0 ? xf / xlf : 1.0;
        erow = yf / b;
    }
    col = (1.0 - tf) * 0.5 * st->n;
    col = col < 0.0 ? 0.0 : (col > st->n ? (double)st->n : col);
    erow = erow < -1.0 ? -1.0 : (erow > 1.0 ? 1.0 : erow);
    if (onrow)
        erow = st->rows[hint];
    bst_interp(st, col, erow, hint, 0, st->m, rd);
    return inside;
}

/* the signed distance g of the back-traced point at beta from the edge of the patch of semilength
   a(beta) (g <= 0 inside) and its derivative in beta (transient._entry_residual) */
static double bst_entry_residual(const brushsym_transient *st, double x, double y, double beta, double ds, double pg,
                                 double a_new, double a_old, double *dg)
{
    double ang = pg * beta, c = cos(ang), sn = sin(ang), sh = sin(0.5 * ang), b = st->b;
    double sp = ang != 0.0 ? sn / pg : beta, cp = ang != 0.0 ? 2.0 * sh * sh / pg : 0.0;
    double xb = c * x - sn * y + sp, yb = sn * x + c * y + cp;
    double dxb = c - pg * (sn * x + c * y), dyb = sn + pg * (c * x - sn * y);
    double da = (a_old - a_new) / ds, am = a_new + (a_old - a_new) * (beta / ds);
    if (st->patch == BRUSHSYM_RECTANGLE) {
        double gx = fabs(xb) / am, gy = fabs(yb) / b;
        if (gx >= gy) {
            *dg = (xb > 0.0 ? 1.0 : (xb < 0.0 ? -1.0 : 0.0)) * (dxb * am - xb * da) / (am * am);
            return gx - 1.0;
        }
        *dg = (yb > 0.0 ? 1.0 : (yb < 0.0 ? -1.0 : 0.0)) * dyb / b;
        return gy - 1.0;
    } else {
        double u = xb / am, v = yb / b;
        *dg = 2.0 * u * (dxb * am - xb * da) / (am * am) + 2.0 * v * dyb / b;
        return u * u + v * v - 1.0;
    }
}

/* back-traced time since the bristle at (x, y) entered the patch (transient._entry_time): closed
   form for straight paths; on the circles Newton steps from that closed form, each kept in the
   bracket [lo, hi] (lo inside, hi outside) or replaced by the midpoint (transient._entry_newton) */
static double bst_entry(const brushsym_transient *st, double x, double y, double ds, double pg, double a_new,
                        double a_old)
{
    double lo = 0.0, hi = ds, c0 = bsf_xl(st->patch, 1.0, st->b, y), rate = c0 * (a_old - a_new) / ds;
    double beta = (c0 * a_new - x) / (1.0 - rate), tol = BST_ENTRY_TOL * ds;
    int it;
    beta = beta < 0.0 ? 0.0 : (beta > ds ? ds : beta);
    if (pg == 0.0)
        return beta;
    if (!(beta > lo && beta < hi))
        beta = 0.5 * (lo + hi);
    for (it = 0; it < BST_ENTRY_ITER; it++) {
        double dg, g = bst_entry_residual(st, x, y, beta, ds, pg, a_new, a_old, &dg), nb;
        if (g <= 0.0)
            lo = beta;
        else
            hi = beta;
        if (g == 0.0)
            break;
        nb = beta - g / dg;
        if (!(isfinite(nb) && nb > lo && nb < hi))
            nb = 0.5 * (lo + hi);
        if (fabs(nb - beta) <= tol || hi - lo <= tol) {
            beta = nb;
            break;
        }
        beta = nb;
    }
    return beta < 0.0 ? 0.0 : (beta > ds ? ds : beta);
}

/* the integer P in [1, n] within 1e-13 P of p, else 0 */
static int bst_shift(double p, int n)
{
    double P = floor(p + 0.5);
    return P >= 1.0 && P <= n && fabs(p - P) <= 1e-13 * P ? (int)P : 0;
}

static void bst_rot(double c, double s, double *x, double *y)
{
    double xx = c * *x - s * *y, yy = s * *x + c * *y;
    *x = xx;
    *y = yy;
}

/* the integral over the last T of the adhesion rate at (x, y) by Simpson's rule (transient._increment),
   T/6 (g(0) + 4 R(pp T/2) g(T/2) + R(pp T) g(T)) with g(beta) = sigma + phi J x(beta), written as
   M sigma + phi v: M = T/6 (I + 4 R(pp T/2) + R(pp T)), v = T/6 (J x + 4 R(pp T/2) J x(T/2) + R(pp T) J x(T));
   sc: the precomputed paths and rotations when T = ds, else NULL */
static void bst_increment(double x, double y, double T, double pg, double pp, const bst_stepc *sc, double *M,
                          double *v)
{
    double xm, ym, xe, ye, ch = 1.0, sh = 0.0, cr = 1.0, sr = 0.0, t6 = T / 6.0;
    double g1x, g1y, g2x, g2y;
    if (sc) {
        bst_back_p(&sc->half, x, y, &xm, &ym);
        bst_back_p(&sc->full, x, y, &xe, &ye);
    } else {
        bst_back(x, y, 0.5 * T, pg, &xm, &ym);
        bst_back(x, y, T, pg, &xe, &ye);
    }
    g1x = -ym;
    g1y = xm;
    g2x = -ye;
    g2y = xe;
    if (pp != 0.0) {
        if (sc) {
            ch = sc->ch;
            sh = sc->sh;
            cr = sc->cr;
            sr = sc->sr;
        } else {
            ch = cos(0.5 * pp * T);
            sh = sin(0.5 * pp * T);
            cr = cos(pp * T);
            sr = sin(pp * T);
        }
        bst_rot(ch, sh, &g1x, &g1y);
        bst_rot(cr, sr, &g2x, &g2y);
    }
    M[0] = M[3] = t6 * (1.0 + 4.0 * ch + cr);
    M[1] = -t6 * (4.0 * sh + sr);
    M[2] = t6 * (4.0 * sh + sr);
    v[0] = t6 * (-y + 4.0 * g1x + g2x);
    v[1] = t6 * (x + 4.0 * g1y + g2y);
}

/* the end of a node's update: the return map onto the friction bound (transient._return_map) of the trial
   T whose adhesion value is v (e: the turning coupling of the update, c its coefficient), the result
   stored at node k of nx, ny with its sliding flag, and the node's self-checks (bst_check_node) */
BSF_NODE void bst_finish(const bst_mat *mt, double *nx, double *ny, double *sliding, size_t k, double Tx, double Ty,
                         double vx, double vy, double e, double c, double bound, double big, size_t *bad_f,
                         size_t *bad_b)
{
    int over;
    if (mt->iso) {
        /* k |v| > bound through the squares (bsf_norm_gt) */
        over = bsf_norm_gt(mt->kxx * vx, mt->kxx * vy, bound);
        if (over && e == 0.0) {
            /* no turning coupling in the update: the radial return rho T / |T| */
            double rho = bound / mt->kxx, tn = bsf_norm(Tx, Ty), fac = tn > 0 ? rho / tn : 0.0;
            vx = Tx * fac;
            vy = Ty * fac;
        } else if (over)
            bsf_coupled_return(Tx, Ty, bound / mt->kxx, e, &vx, &vy);
    } else {
        over = bsf_norm_gt(mt->kxx * vx + mt->kxy * vy, mt->kxy * vx + mt->kyy * vy, bound);
        if (over)
            bsf_aniso_return(Tx, Ty, bound, mt->kinv, mt->kxx, mt->kxy, mt->kyy, e, c, &vx, &vy);
    }
    nx[k] = vx;
    ny[k] = vy;
    sliding[k] = over ? 1.0 : 0.0;
    if (over)
        bst_check_node(mt, k, vx, vy, bound, big, bad_f, bad_b);
    else if (!(isfinite(vx) && isfinite(vy))) {
        if (*bad_f == mt->nodes)
            *bad_f = k;
    }
    /* else the node is within the bound by the test that kept it in adhesion: bst_check_node's test is
       the same norm of the same products K_t v (bsf_norm_gt, monotone in its radius) against the larger
       radius bound (1 + tol) + tol big, which it cannot exceed */
}

/* the constants of a step's variable-step BDF2 update, the same at every node */
typedef struct bst_bdf2 {
    double al1, al2, cb, B[4], e, sx, sy, ph, r, f1, f2, big;
    int turn;
} bst_bdf2;

/* the fractional column of the foot at travel xf on a straight row whose old half length is xl (bst_foot's
   column, (1 - xf / xl) n / 2, with the scale h = n / (2 xl)) */
static inline double bst_row_col(double xf, double half_n, double h)
{
    return half_n - xf * h;
}

/* the stretched row run's bounds at a node at x (hs: bst_row_run's): its two feet at columns >= 1 (lower: 0) or
   < n - 1 (upper: 1); the columns increase with the node's column, so each holds from some column on (lower)
   or up to some column (upper) */
static inline int bst_stretch_ok(double x, const double *hs, int upper)
{
    double xf = x + hs[2], c1 = bst_row_col(xf, hs[4], hs[0]), c2 = bst_row_col(xf + hs[3], hs[4], hs[1]);
    double top = 2.0 * hs[4] - 1.0;
    return upper ? c1 < top && c2 < top : c1 >= 1.0 && c2 >= 1.0;
}

/* the row run: the nodes k0..k1 of a row of a step whose feet stay on the rows and whose two feet are inside
   the row, away from its ends. nr = 1 or 4: the paths of the rows with the patch unchanged over this step and
   the step before; the foot over this step read from ux, uy at node k - d1 and the foot over the step before
   from px, py at k - d2, each the node itself (nr = 1: a whole number of column spacings) or the cubic along
   the row from there with the weights w1, w2 (nr = 4), the same for every node of the row (the reads of
   bst_row_read, the fraction of a spacing being the same at every column). nr = 5: straight rows and
   straight paths with the semilength changing (the row stretched from step to step): the feet at travel
   x + ds and x + ds + ds_prev, at the columns bst_row_col of the old rows (half length 1 / (2 hs[0] / n) and
   1 / (2 hs[1] / n)), the cubic along the row there (bst_interp's read on a row). Then the BDF2 update and
   bst_finish, as at any other node. No geometry is read or stored for these nodes. */
static inline void bst_row_run(brushsym_transient *st, size_t k0, size_t k1, int nr, size_t d1, size_t d2,
                               const double *w1, const double *w2, const bst_bdf2 *qp, size_t *bad_f, size_t *bad_b,
                               size_t rowoff, const double *hs)
{
    size_t k, bf = *bad_f, bb = *bad_b;
    const double *ux = st->ux, *uy = st->uy, *px = st->px, *py = st->py, *x0 = st->x0, *y0 = st->y0, *q0 = st->q0;
    double *nx = st->nx, *ny = st->ny, *sl = st->sliding;
    const bst_bdf2 q = *qp;
    const bst_mat mt = bst_mat_of(st);
    const double a0 = w1[0], a1 = w1[1], a2 = w1[2], a3 = w1[3], b0 = w2[0], b1 = w2[1], b2 = w2[2], b3 = w2[3];
    const int finite_mu = isfinite(mt.mu);
    for (k = k0; k <= k1; k++) {
        double x = x0[k] * q.r, y = y0[k], ufx, ufy, u2x, u2y, Tx, Ty, vx, vy, bound;
        size_t i1 = k - d1, i2 = k - d2;
        if (nr == 5) {
            double xf = x + hs[2], c1 = bst_row_col(xf, hs[4], hs[0]), c2 = bst_row_col(xf + hs[3], hs[4], hs[1]);
            double j1 = floor(c1), j2 = floor(c2), v1[4], v2[4];
            bst_row_weights(c1 - j1, v1);
            bst_row_weights(c2 - j2, v2);
            i1 = rowoff + (size_t)j1 - 1;
            i2 = rowoff + (size_t)j2 - 1;
            ufx = (v1[0] * ux[i1] + v1[1] * ux[i1 + 1]) + (v1[2] * ux[i1 + 2] + v1[3] * ux[i1 + 3]);
            ufy = (v1[0] * uy[i1] + v1[1] * uy[i1 + 1]) + (v1[2] * uy[i1 + 2] + v1[3] * uy[i1 + 3]);
            u2x = (v2[0] * px[i2] + v2[1] * px[i2 + 1]) + (v2[2] * px[i2 + 2] + v2[3] * px[i2 + 3]);
            u2y = (v2[0] * py[i2] + v2[1] * py[i2 + 1]) + (v2[2] * py[i2 + 2] + v2[3] * py[i2 + 3]);
        } else if (nr == 1) {
            ufx = ux[i1];
            ufy = uy[i1];
            u2x = px[i2];
            u2y = py[i2];
        } else {
            ufx = (a0 * ux[i1] + a1 * ux[i1 + 1]) + (a2 * ux[i1 + 2] + a3 * ux[i1 + 3]);
            ufy = (a0 * uy[i1] + a1 * uy[i1 + 1]) + (a2 * uy[i1 + 2] + a3 * uy[i1 + 3]);
            u2x = (b0 * px[i2] + b1 * px[i2 + 1]) + (b2 * px[i2 + 2] + b3 * px[i2 + 3]);
            u2y = (b0 * py[i2] + b1 * py[i2 + 1]) + (b2 * py[i2 + 2] + b3 * py[i2 + 3]);
        }
        Tx = q.al1 * ufx - q.al2 * u2x + q.cb * (q.sx - q.ph * y);
        Ty = q.al1 * ufy - q.al2 * u2y + q.cb * (q.sy + q.ph * x);
        if (q.turn) {
            vx = q.B[0] * Tx + q.B[1] * Ty;
            vy = q.B[2] * Tx + q.B[3] * Ty;
        } else {
            vx = Tx;
            vy = Ty;
        }
        bound = finite_mu ? mt.mu * q0[k] * q.f1 * q.f2 : INFINITY;
        bst_finish(&mt, nx, ny, sl, k, Tx, Ty, vx, vy, q.e, q.cb, bound, q.big, &bf, &bb);
    }
    *bad_f = bf;
    *bad_b = bb;
    st->row_run_nodes += k1 + 1 - k0;
}

int brushsym_transient_step(brushsym_transient *st, double ds, double sx, double sy, double ph, double cg,
                            double Fz_new, double a_new, brushsym_error *err)
{
    size_t k;
    int rc, n = st ? st->n : 0, row = 0, P = 0, P2 = 0, shifted, shifted2, cached, fill, nr = 0;
    size_t rowoff = 0, rowend = 0, klo = 0, khi = 0, d1 = 0, d2 = 0;
    double w1[4] = {0.0, 1.0, 0.0, 0.0}, w2[4] = {0.0, 1.0, 0.0, 0.0}, hs[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
    int stretch;
    bst_bdf2 q;
    bst_mat mt;
    double pr1 = -1.0, pr2 = -1.0, cf = 0.0, cf2 = 0.0;
    double pg = 0.0, pp = 0.0, a_old, r, f1, f2, *tmpx, *tmpy, al1 = 0.0, al2 = 0.0, cb = 0.0, key[BST_KEY], Bc[4] = {1.0, 0.0, 0.0, 1.0}, scratch[BST_GEO];
    bst_stepc sc;
    bst_path prevp;
    size_t bad_f, bad_b;
    double big;
    if (!st || !st->x0)
        return bsf_fail(err, BRUSHSYM_E_NULL, 0, "the state st is prepared by brushsym_transient_init");
    if (!(isfinite(ds) && isfinite(sx) && isfinite(sy) && isfinite(ph) && isfinite(cg) && isfinite(Fz_new)
          && isfinite(a_new)))
        return bsf_fail(err, BRUSHSYM_E_NONFINITE_INPUT, 1,
                        "condition ds, sigma_x, sigma_y, phi, chi_gamma, Fz, a finite (no NaN or infinity) violated, "
                        "Eq. (1)");
    if (!(ds > 0.0))
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 1, "condition ds (step of travelled distance, m) > 0 violated");
    if (!(Fz_new > 0.0))
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 6, "condition Fz (vertical load, N) > 0 violated");
    if (!(a_new >= 1e-100 && a_new <= 1e100))
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 7,
                        "condition a (semilength, m) in [1e-100, 1e+100] violated, Eq. (55)/(65)");
    if (!(st->a - a_new < ds))
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 7,
                        "condition a(s) decreasing slower than the travelled distance, (a_old - a_new) < ds (the "
                        "leading edge recedes slower than the bristles travel: it stays a leading edge) violated, "
                        "Eq. (9a)");
    if (st->theory == BRUSHSYM_EXACT) {
        pg = cg * ph;
        if (!(st->b * fabs(pg) < 1.0))
            return bsf_fail(err, BRUSHSYM_E_CONDITION, 5,
                            "condition b |chi_gamma phi| < 1: the cambering centre outside the patch violated, "
                            "Eq. (54a/54b)");
        pp = ph - pg;
    }
    a_old = st->a;
    r = a_new / st->a0;
    f1 = Fz_new / st->Fz0;
    f2 = st->a0 / a_new;
    bst_path_set(&sc.full, ds, pg);
    bst_path_set(&sc.half, 0.5 * ds, pg);
    bst_path_set(&prevp, st->ds_prev, st->pg_prev);
    sc.cr = cos(pp * ds);
    sc.sr = sin(pp * ds);
    sc.ch = cos(0.5 * pp * ds);
    sc.sh = sin(0.5 * pp * ds);
    if (st->has_prev) {
        /* the coefficients of the variable-step BDF2 (the same for every node of the step) */
        double w = ds / st->ds_prev;
        al1 = (1.0 + w) * (1.0 + w) / (1.0 + 2.0 * w);
        al2 = w * w / (1.0 + 2.0 * w);
        cb = (1.0 + w) / (1.0 + 2.0 * w) * ds;
        /* its adhesion update with the turning coupling, u = B T (the same for every node) */
        bsf_adhesion_matrix(cb, 1.0, pp, Bc, Bc + 1, Bc + 2, Bc + 3);
    }
    /* the paths of the rows (straight, or the arcs of the grid's camber spin on the grid of its semilength)
       with the patch unchanged: the feet stay on their rows */
    shifted = pg == st->gspin && a_new == a_old && (st->gkap == 0.0 || a_old == st->a0);
    shifted2 = shifted && st->has_prev && st->pg_prev == st->gspin && st->a_prev == a_old;
    /* straight rows and straight paths over this step and the step before with the semilength changing: the
       feet are on their rows, at columns linear in the column (the stretched row run) */
    stretch = !shifted2 && st->gkap == 0.0 && pg == 0.0 && st->has_prev && st->pg_prev == 0.0;
    hs[2] = ds;
    hs[3] = st->ds_prev;
    hs[4] = 0.5 * n;
    /* the key of the geometry of the step (feet, entry times, increments): ds, the spins, the
       semilengths and the step before; the geometry is read from the state when the stored one has
       this key */
    key[0] = ds;
    key[1] = pg;
    key[2] = pp;
    key[3] = a_old;
    key[4] = a_new;
    key[5] = st->has_prev;
    key[6] = st->has_prev ? st->ds_prev : 0.0;
    key[7] = st->has_prev ? st->pg_prev : 0.0;
    key[8] = st->has_prev ? st->a_prev : 0.0;
    cached = st->geo_ok;
    /* fill: the geometry is stored for the next steps when this step's is that of the step before (a run
       with constant ds, spins and patch); otherwise each node's is computed in scratch memory */
    fill = st->has_last;
    for (k = 0; k < BST_KEY; k++) {
        if (st->geo_key[k] != key[k])
            cached = 0;
        if (st->last_key[k] != key[k])
            fill = 0;
    }
    fill = fill && !cached;
    if (fill)
        st->geo_ok = 0;
    if (cached)
        st->geo_reused++;
    bad_f = bad_b = st->nodes;
    big = bst_big(st, f1, f2);
    mt = bst_mat_of(st);
    q.al1 = al1;
    q.al2 = al2;
    q.cb = cb;
    for (k = 0; k < 4; k++)
        q.B[k] = Bc[k];
    q.turn = pp != 0.0;
    q.e = pp != 0.0 ? cb * pp : 0.0;
    q.sx = sx;
    q.sy = sy;
    q.ph = ph;
    q.r = r;
    q.f1 = f1;
    q.f2 = f2;
    q.big = big;
    for (k = 0; k < st->nodes; k++) {
        double x = st->x0[k] * r, y = st->y0[k], ufx, ufy, T, ex, ey, dx, dy, vx, vy;
        double e = 0.0, c = 1.0, Tx, Ty, bound, *g = cached || fill ? st->geo + BST_GEO * k : scratch;
        int inside, i;
        if (k == rowend) {
            row = (int)(k / (size_t)(n + 1));
            /* a new row: on a straight path with the patch unchanged, the foot of column i is column
               i - P of the row where ds is P column spacings (to 1e-13: the Lagrange weights are then
               1 and 0 to rounding), and that of the step before column i - P - P2 */
            P = P2 = 0;
            pr1 = pr2 = -1.0;
            rowoff = k;
            rowend = k + (size_t)n + 1;
            klo = rowend;
            if (shifted) {
                /* the travel from the leading edge to the trailing edge of the row is 2 xlo */
                double xlo = st->rfam ? 0.5 * (st->rst[row] - st->ren[row])
                             : (st->gkap != 0.0 ? bsf_ellipse_reach(st->rows[row] * st->b, st->a0, st->b, st->gkap)
                                                : bsf_xl(st->patch, a_old, st->b, y));
                P = xlo > 0.0 ? bst_shift(0.5 * n * ds / xlo, n) : 0;
                if (P && shifted2)
                    P2 = bst_shift(0.5 * n * st->ds_prev / xlo, n);
                if (!P && xlo > 0.0) {
                    /* not a whole number: the feet are the same fraction of a spacing off the nodes,
                       column i - pr1 (and i - pr2 for the step before) of the same row */
                    pr1 = 0.5 * n * ds / xlo;
                    if (shifted2)
                        pr2 = pr1 + 0.5 * n * st->ds_prev / xlo;
                }
            }
            if (P && P2 && P + P2 <= n) {
                /* the row run: the columns P + P2 .. n read nodes */
                nr = 1;
                d1 = (size_t)P;
                d2 = (size_t)(P + P2);
                klo = rowoff + (size_t)(P + P2);
                khi = rowend - 1;
            } else if (pr1 > 0.0 && pr2 > 0.0) {
                /* the row run: the columns whose two feet are at fractional columns in [1, n - 1) (the
                   cubic's stencil inside the row), ilo..ihi */
                double lo = ceil(pr2 + 1.0), hi = floor(pr1 + n - 1.0);
                if (hi >= pr1 + n - 1.0)
                    hi -= 1.0;
                lo = lo < 0.0 ? 0.0 : lo;
                hi = hi > n ? (double)n : hi;
                if (lo <= hi) {
                    /* the stencil of column i is columns i - d .. i - d + 3 (the same d at every column: the
                       fraction of a spacing is the same), inside the row whatever the rounding near a whole
                       number */
                    double c1 = lo - pr1, c2 = lo - pr2, i1 = floor(c1), i2 = floor(c2);
                    double e1 = lo - i1 + 1.0, e2 = lo - i2 + 1.0;
                    lo = lo > e1 ? lo : e1;
                    lo = lo > e2 ? lo : e2;
                    hi = hi < n - 3.0 + e1 ? hi : n - 3.0 + e1;
                    hi = hi < n - 3.0 + e2 ? hi : n - 3.0 + e2;
                    if (lo <= hi) {
                        nr = 4;
                        d1 = (size_t)e1;
                        d2 = (size_t)e2;
                        klo = rowoff + (size_t)lo;
                        khi = rowoff + (size_t)hi;
                        bst_row_weights(c1 - i1, w1);
                        bst_row_weights(c2 - i2, w2);
                    }
                }
            }
            if (klo == rowend && stretch) {
                /* straight rows and paths, the semilength changing: the feet's columns are linear in the
                   column, with another slope than 1 (the rows stretched); the run takes the columns whose two
                   feet are at columns in [1, n - 1) (the cubic's stencil inside the row), found with the
                   run's own arithmetic (the feet's columns increase with the column) */
                double xlo = bsf_xl(st->patch, a_old, st->b, y), xlp = bsf_xl(st->patch, st->a_prev, st->b, y);
                if (xlo > 0.0 && xlp > 0.0 && st->x0[rowoff] != st->x0[rowend - 1]) {
                    size_t ilo = 0, ihi = (size_t)n;
                    hs[0] = 0.5 * n / xlo;
                    hs[1] = 0.5 * n / xlp;
                    while (ilo <= ihi && !bst_stretch_ok(st->x0[rowoff + ilo] * r, hs, 0))
                        ilo++;
                    while (ihi > ilo && !bst_stretch_ok(st->x0[rowoff + ihi] * r, hs, 1))
                        ihi--;
                    if (ilo <= ihi && bst_stretch_ok(st->x0[rowoff + ihi] * r, hs, 1)) {
                        nr = 5;
                        klo = rowoff + ilo;
                        khi = rowoff + ihi;
                    }
                }
            }
        }
        if (k == klo) {
            /* one call a variant, each with nr a constant: the compiler specialises the inlined run's read */
            if (nr == 1)
                bst_row_run(st, klo, khi, 1, d1, d2, w1, w2, &q, &bad_f, &bad_b, rowoff, hs);
            else if (nr == 4)
                bst_row_run(st, klo, khi, 4, d1, d2, w1, w2, &q, &bad_f, &bad_b, rowoff, hs);
            else
                bst_row_run(st, klo, khi, 5, d1, d2, w1, w2, &q, &bad_f, &bad_b, rowoff, hs);
            k = khi;
            continue;
        }
        i = (int)(k - rowoff);
        if (!cached && k > rowoff && x == st->x0[k - 1] * r && y == st->y0[k - 1]) {
            /* at the position of the node before (the rows y = +-b of the ellipse, x_L = 0), which took this
               path too (no row run on such a row): the same geometry (a function of the position, the row
               and the step's constants), already in scratch memory or copied in the state's */
            if (g != scratch) {
                int l;
                for (l = 0; l < BST_GEO; l++)
                    g[l] = g[l - BST_GEO];
            }
        } else if (!cached) {
            double xf, yf, *r2 = g + BST_READ;
            int in2 = -1;
            g[0] = r2[0] = 0.0;
            bst_back_p(&sc.full, x, y, &xf, &yf);
            if (P) {
                inside = i >= P;
                if (inside)
                    bst_node_read(k - P, g);
                in2 = P2 && i >= P + P2;
                if (in2)
                    bst_node_read(k - P - P2, r2);
            } else if (pr1 > 0.0 && (cf = i - pr1) >= 1.0 && cf < n - 1.0) {
                /* well inside the old patch, away from its edges (the interpolation's stencil in the row) */
                inside = 1;
                bst_row_read(rowoff, cf, g);
                if (pr2 > 0.0 && (cf2 = i - pr2) >= 1.0 && cf2 < n - 1.0) {
                    bst_row_read(rowoff, cf2, r2);
                    in2 = 1;
                }
            } else
                inside = bst_foot(st, xf, yf, a_old, row, shifted, g);
            T = ds;
            if (!inside) {
                if (st->rfam && shifted) {
                    /* on the rows along the arcs of the rectangle: the travel since the row's entry (the leading
                       edge, a side), in closed form */
                    double since = (st->rst[row] - st->ren[row]) * ((double)i / n);
                    T = since < ds ? since : ds;
                } else
                    T = bst_entry(st, x, y, ds, pg, a_new, a_old);
                g[0] = 0.0;
            }
            if (st->has_prev && inside && (in2 < 0 || (P && !P2))) {
                double x2, y2;
                bst_back_p(&prevp, xf, yf, &x2, &y2);
                in2 = bst_foot(st, x2, y2, st->a_prev, row, shifted2, r2);
            }
            if (!(st->has_prev && inside && in2 > 0))
                r2[0] = 0.0;
            g[BST_G_T] = T;
            g[BST_G_IN] = inside;
            bst_increment(x, y, T, pg, pp, inside ? &sc : NULL, g + BST_G_M, g + BST_G_V);
        }
        if (k > 0 && x == st->x0[k - 1] * r && y == st->y0[k - 1] && st->q0[k] == st->q0[k - 1]
            && st->ux[k] == st->ux[k - 1] && st->uy[k] == st->uy[k - 1]
            && (!st->has_prev || (st->px[k] == st->px[k - 1] && st->py[k] == st->py[k - 1]))) {
            /* the same node as the one before (the rows y = +-b of the ellipse, x_L = 0): the same result */
            st->nx[k] = st->nx[k - 1];
            st->ny[k] = st->ny[k - 1];
            st->sliding[k] = st->sliding[k - 1];
            bst_check_node(&mt, k, st->nx[k], st->ny[k], st->mu * st->q0[k] * f1 * f2, big, &bad_f, &bad_b);
            continue;
        }
        inside = g[BST_G_IN] != 0.0;
        T = g[BST_G_T];
        bst_apply(g, st->ux, st->uy, n, &ufx, &ufy);
        ex = ufx;
        ey = ufy;
        if (pp != 0.0 && inside)
            bst_rot(sc.cr, sc.sr, &ex, &ey);
        dx = g[BST_G_M] * sx + g[BST_G_M + 1] * sy + ph * g[BST_G_V];
        dy = g[BST_G_M + 2] * sx + g[BST_G_M + 3] * sy + ph * g[BST_G_V + 1];
        vx = ex + dx;
        vy = ey + dy;
        Tx = vx;
        Ty = vy;
        if (g[BST_READ] != 0.0) {
            /* the two earlier feet in the patch: the variable-step BDF2 */
            double u2x, u2y, gx = sx - ph * y, gy = sy + ph * x;
            bst_apply(g + BST_READ, st->px, st->py, n, &u2x, &u2y);
            Tx = al1 * ufx - al2 * u2x + cb * gx;
            Ty = al1 * ufy - al2 * u2y + cb * gy;
            c = cb;
            if (pp != 0.0) {
                e = cb * pp;
                vx = Bc[0] * Tx + Bc[1] * Ty;
                vy = Bc[2] * Tx + Bc[3] * Ty;
            } else {
                vx = Tx;
                vy = Ty;
            }
        }
        bound = isfinite(st->mu) ? st->mu * st->q0[k] * f1 * f2 : INFINITY;
        bst_finish(&mt, st->nx, st->ny, st->sliding, k, Tx, Ty, vx, vy, e, c, bound, big, &bad_f, &bad_b);
    }
    /* the geometry stored in the state is that of this step (whether or not the step passes its checks) */
    for (k = 0; k < BST_KEY; k++) {
        if (fill)
            st->geo_key[k] = key[k];
        st->last_key[k] = key[k];
    }
    if (fill)
        st->geo_ok = 1;
    st->has_last = 1;
    rc = bst_check_report(st, bad_f, bad_b,
                          "condition self-check 'finite': deflections of the step finite violated, Eq. (7)",
                          "condition self-check 'friction bound': |K_t u_t| <= mu q_z at every node of the step "
                          "violated, Eq. (4a)", err);
    if (rc)
        return rc;
    /* rotate the fields: the previous start is freed for the next step */
    tmpx = st->px;
    tmpy = st->py;
    st->px = st->ux;
    st->py = st->uy;
    st->ux = st->nx;
    st->uy = st->ny;
    st->nx = tmpx;
    st->ny = tmpy;
    st->a_prev = a_old;
    st->ds_prev = ds;
    st->pg_prev = pg;
    st->has_prev = 1;
    st->s += ds;
    st->a = a_new;
    st->Fz = Fz_new;
    return bsf_ok(err);
}

int brushsym_transient_forces(const brushsym_transient *st, double *out, brushsym_error *err)
{
    size_t k;
    double r, Fx = 0.0, Fy = 0.0, Mz = 0.0, sl = 0.0, W = 0.0;
    if (!st || !st->x0)
        return bsf_fail(err, BRUSHSYM_E_NULL, 0, "the state st is prepared by brushsym_transient_init");
    if (!out)
        return bsf_fail(err, BRUSHSYM_E_NULL, 1, "the output array out is not NULL");
    r = st->a / st->a0;
    for (k = 0; k < st->nodes; k++) {
        double w = st->w0[k] * r, x = st->x0[k] * r, qx, qy;
        bsf_shear_stress(st->ux[k], st->uy[k], st->kxx, st->kxy, st->kyy, &qx, &qy);
        Fx += w * qx;
        Fy += w * qy;
        Mz += w * bsf_moment_density(x, st->y0[k], qx, qy);
        sl += w * st->sliding[k];
        W += w;
    }
    out[0] = Fx;
    out[1] = Fy;
    out[2] = Mz;
    out[3] = sl / W;
    if (!(isfinite(Fx) && isfinite(Fy) && isfinite(Mz)))
        return bsf_fail(err, BRUSHSYM_E_NONFINITE_OUTPUT, 0, "condition forces and moment finite violated, Eq. (7)");
    return bsf_ok(err);
}
