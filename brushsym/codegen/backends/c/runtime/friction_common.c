#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)
#error "brushsym_friction.c and brushsym_transient.c need IEEE 754 semantics (NaN and infinity checks): compile without -ffast-math"
#endif

#include <math.h>
#include <stddef.h>
#include "@BRUSHSYM_HEADER@"

#define BSF_PI 3.141592653589793238462643383279502884
#define BRUSHSYM_PI BSF_PI
#define BSF_AREA_TOL 1e-3
#define BSF_LOAD_TOL 1e-3
#define BSF_BOUND_TOL 1e-9

/* the per-node functions of the loops (the march's and the transient step's), inlined there by GNU C
   compilers (plain static inline functions elsewhere) */
#if defined(__GNUC__)
#define BSF_NODE static inline __attribute__((always_inline))
#else
#define BSF_NODE static inline
#endif

/* @BRUSHSYM_GENERATED_BLOCKS@ */

static int bsf_fail(brushsym_error *err, int code, size_t index, const char *message)
{
    if (err) {
        err->code = code;
        err->index = index;
        err->message = message;
    }
    return code;
}

static int bsf_ok(brushsym_error *err)
{
    return bsf_fail(err, BRUSHSYM_OK, 0, "success");
}

/* The tyre's parameters, in this order (the first failing one is reported): the pressure, finite values,
   a and b in range (55)/(65), Fz > 0, mu > 0 (4b), K_t positive definite (8). Shared by the steady state's
   and the transient model's init. */
static int bsf_check_tyre(int patch, int pressure, double a, double b, double Fz, double mu, double kxx,
                          double kxy, double kyy, brushsym_error *err)
{
    double det;
    if (pressure != BRUSHSYM_PARABOLIC && pressure != BRUSHSYM_BIPARABOLIC && pressure != BRUSHSYM_PARABOLOID)
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 5,
                        "condition pressure is BRUSHSYM_PARABOLIC, BRUSHSYM_BIPARABOLIC or BRUSHSYM_PARABOLOID violated");
    if (pressure == BRUSHSYM_PARABOLOID && patch == BRUSHSYM_RECTANGLE)
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 5,
                        "condition pressure zero on the boundary of the patch (Assumption 4.2): the elliptical "
                        "paraboloid 1 - x^2/a^2 - y^2/b^2 is negative at the corners of the rectangle violated, "
                        "Eq. (55)");
    if (!isfinite(a) || !isfinite(b) || !isfinite(Fz) || isnan(mu) || !isfinite(kxx) || !isfinite(kxy)
        || !isfinite(kyy))
        return bsf_fail(err, BRUSHSYM_E_NONFINITE_INPUT, 0,
                        "an argument is NaN or infinite (a, b, Fz, k finite; mu not NaN)");
    if (!(a >= 1e-100 && a <= 1e100))
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 6,
                        patch == BRUSHSYM_RECTANGLE ? "condition a (semilength, m) in [1e-100, 1e+100] violated, Eq. (55)"
                                                    : "condition a (semilength, m) in [1e-100, 1e+100] violated, Eq. (65)");
    if (!(b >= 1e-100 && b <= 1e100))
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 7,
                        patch == BRUSHSYM_RECTANGLE ? "condition b (semiwidth, m) in [1e-100, 1e+100] violated, Eq. (55)"
                                                    : "condition b (semiwidth, m) in [1e-100, 1e+100] violated, Eq. (65)");
    if (!(Fz > 0.0))
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 8, "condition Fz (vertical load, N) > 0 violated");
    if (!(mu > 0.0))
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 9, "condition mu > 0 (friction coefficient) violated, Eq. (4b)");
    det = kxx * kyy - kxy * kxy;
    if (!(kxx > 0.0 && kyy > 0.0 && det > 0.0))
        return bsf_fail(err, BRUSHSYM_E_CONDITION, 10,
                        "condition K_t positive definite (x^T K_t x > 0 for every x != 0) violated, Eq. (8)");
    return BRUSHSYM_OK;
}

/* Gauss-Legendre nodes (ascending) and weights on [-1, 1] (numpy.polynomial.legendre.leggauss) */
static void bsf_leggauss(int m, double *t, double *w)
{
    int i, j, it;
    for (i = 0; i < (m + 1) / 2; i++) {
        double z = cos(BSF_PI * (i + 0.75) / (m + 0.5)), dp = 1.0;
        for (it = 0; it < 100; it++) {
            double p0 = 1.0, p1 = z, dz;
            for (j = 2; j <= m; j++) {
                double p2 = ((2.0 * j - 1.0) * z * p1 - (j - 1.0) * p0) / j;
                p0 = p1;
                p1 = p2;
            }
            if (m == 1) {
                p1 = z;
                p0 = 1.0;
            }
            dp = m * (z * p1 - p0) / (z * z - 1.0);
            dz = p1 / dp;
            z -= dz;
            if (fabs(dz) <= 1e-16 * fabs(z) + 1e-300 && it > 1)
                break;
        }
        {
            /* the weight from the derivative at the converged node */
            double p0 = 1.0, p1 = z;
            for (j = 2; j <= m; j++) {
                double p2 = ((2.0 * j - 1.0) * z * p1 - (j - 1.0) * p0) / j;
                p0 = p1;
                p1 = p2;
            }
            dp = m * (z * p1 - p0) / (z * z - 1.0);
        }
        t[i] = -z;
        t[m - 1 - i] = z;
        w[i] = w[m - 1 - i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
    if (m % 2 == 1)
        t[m / 2] = 0.0;
}

static double bsf_simpson(int j, int n)
{
    if (j == 0 || j == n)
        return 1.0 / 3.0;
    return (j % 2 == 1 ? 4.0 : 2.0) / 3.0;
}

/* the leading edge x_L(y): a on the rectangle, a sqrt(1 - y^2/b^2) on the ellipse (0 for |y| > b) */
static double bsf_xl(int patch, double a, double b, double y)
{
    double r;
    if (patch == BRUSHSYM_RECTANGLE)
        return a;
    r = 1.0 - (y / b) * (y / b);
    return a * sqrt(r > 0.0 ? r : 0.0);
}

/* the built-in pressure q_z at (x, y) (brushsym.solvers.friction.make_pressure) */
static double bsf_qz(int patch, int pressure, double a, double b, double Fz, double x, double y)
{
    double xl, rx, ry = y / b;
    if (pressure == BRUSHSYM_PARABOLOID) {
        rx = x / a;
        return bsf_qz_ellipse_paraboloid(rx * rx, ry * ry, a, b, Fz);
    }
    xl = bsf_xl(patch, a, b, y);
    if (!(xl > 0.0))
        return 0.0;
    rx = x / xl;
    if (patch == BRUSHSYM_RECTANGLE)
        return pressure == BRUSHSYM_PARABOLIC ? bsf_qz_rectangle_parabolic(rx * rx, a, b, Fz)
                                              : bsf_qz_rectangle_biparabolic(rx * rx, ry * ry, a, b, Fz);
    return pressure == BRUSHSYM_PARABOLIC ? bsf_qz_ellipse_parabolic(rx * rx, a, b, Fz)
                                          : bsf_qz_ellipse_biparabolic(rx * rx, ry * ry, a, b, Fz);
}

/* the gauge of the patch: max(|x|/a, |y|/b) on the rectangle, hypot(x/a, y/b) on the ellipse */
static double bsf_gauge(int patch, double x, double y, double a, double b)
{
    if (patch == BRUSHSYM_RECTANGLE)
        return fabs(x) / a > fabs(y) / b ? fabs(x) / a : fabs(y) / b;
    return hypot(x / a, y / b);
}

/* hypot(x, y) > r and hypot(x, y), through the squares where they cannot overflow or underflow */
BSF_NODE int bsf_norm_gt(double x, double y, double r)
{
    double s = x * x + y * y;
    if (s > 1e-290 && s < 1e290 && r > 1e-145 && r < 1e145)
        return s > r * r;
    return hypot(x, y) > r;
}

BSF_NODE double bsf_norm(double x, double y)
{
    double s = x * x + y * y;
    if (s > 1e-290 && s < 1e290)
        return sqrt(s);
    return hypot(x, y);
}

static inline double bsf_asinc(double z) { return z < 1e-8 ? 1.0 : asin(z) / z; }
static inline double bsf_atanc(double z) { return z < 1e-8 ? 1.0 : atan(z) / z; }

/* numpy.sinc(z / pi) */
static double bsf_sinc(double z)
{
    double u = z / BSF_PI;
    if (u == 0.0)
        return 1.0;
    return sin(BSF_PI * u) / (BSF_PI * u);
}

static inline double bsf_clip01(double z) { return z < 0.0 ? 0.0 : (z > 1.0 ? 1.0 : z); }

/* friction.ellipse_reach: the travel from the foot (0, eta) to the leading edge of the ellipse along
   the arc of curvature kap >= 0 (mirrored coordinates, |eta| <= b) */
static inline double bsf_ellipse_reach(double eta, double a, double b, double kap)
{
    double A2 = kap * (b * b - a * a), C0 = kap * a * a + eta * (2.0 - kap * eta);
    double d2 = b * b - A2 * C0, disc = sqrt(d2 > 0.0 ? d2 : 0.0), s, xc, yc, r;
    s = C0 / (b + disc);
    s = s < -1.0 ? -1.0 : (s > 1.0 ? 1.0 : s);
    r = 1.0 - s * s;
    xc = a * sqrt(r > 0.0 ? r : 0.0);
    yc = b * s;
    return xc / (1.0 - kap * yc) * bsf_atanc(kap * xc / (1.0 - kap * yc));
}

/* friction._rise: the travel after which the arc of curvature kap >= 0 through its foot (0, eta) has risen
   by dy (infinity if it never does; 0 for dy <= 0) */
static double bsf_rise(double kap, double eta, double dy)
{
    double t, z;
    if (dy <= 0.0)
        return 0.0;
    t = sqrt(2.0 * dy / (kap * (1.0 - kap * eta)));
    if (!isfinite(t))
        return INFINITY;
    z = 0.5 * kap * t;
    if (!(z <= 1.0))
        return INFINITY;
    return t * bsf_asinc(bsf_clip01(z));
}

/* friction.rectangle_corner_feet: the feet e2, e4 of the arcs through the corners (a, b), (a, -b) */
static void bsf_rect_corner_feet(double a, double b, double kap, double *e2, double *e4)
{
    double q2 = kap * (a * a + b * b);
    *e2 = (2.0 * b - q2) / (1.0 + hypot(kap * a, 1.0 - kap * b));
    *e4 = -(2.0 * b + q2) / (1.0 + hypot(kap * a, 1.0 + kap * b));
}

/* friction.rectangle_reach: the travels lo <= hi on the arc of foot eta where it is in the rectangle,
   lo <= |varsigma| <= hi (mirrored coordinates) */
static void bsf_rect_reach(double eta, double a, double b, double kap, double *lo, double *hi)
{
    double c = 1.0 - kap * eta, zx = kap * a / c, sxe, rb, l;
    sxe = zx <= 1.0 ? (a / c) * bsf_asinc(bsf_clip01(zx)) : INFINITY;
    rb = bsf_rise(kap, eta, b - eta);
    *hi = sxe < rb ? sxe : rb;
    l = bsf_rise(kap, eta, -b - eta);
    *lo = l < *hi ? l : *hi;
}

/* friction.arc_points: the point (x, y) at travel vs on the arc of foot eta (curvature kap >= 0, sign S) */
static inline void bsf_arc_point(double kap, double S, double eta, double vs, double *x, double *y)
{
    double cc = 1.0 - kap * eta, sh = bsf_sinc(0.5 * kap * vs);
    *x = cc * vs * bsf_sinc(kap * vs);
    *y = S * (eta + cc * 0.5 * kap * vs * vs * (sh * sh));
}

/* friction.arc_coordinates: the foot eta (mirrored coordinates, sign S) and the travel vs of the point
   (x, y) on the arcs of curvature kap >= 0 */
static inline void bsf_arc_coordinates(double x, double y, double kap, double S, double *eta, double *vs)
{
    double yM = S * y, q = 1.0 - kap * yM, kx = kap * x;
    *eta = (2.0 * yM - kap * (x * x + yM * yM)) / (1.0 + sqrt(kx * kx + q * q));
    *vs = x / q * bsf_atanc(fabs(kx / q));
}

/* friction._slide_aniso: [(I - eJ) mq K^-1 + c lam I] s = T, |s| = 1, lam > 0 (bisection) */
static void bsf_slide_aniso(double Tx, double Ty, double mq, const double *Ki, double e, double c,
                            double *shx, double *shy)
{
    double tn = hypot(Tx, Ty), B11, B12, B21, B22, nB, lo = 0.0, hi, sx = 0.0, sy = 0.0, nn;
    int it;
    tn = tn > 0 ? tn : 1.0;
    Tx /= tn;
    Ty /= tn;
    mq /= tn;
    B11 = mq * (Ki[0] + e * Ki[2]);
    B12 = mq * (Ki[1] + e * Ki[3]);
    B21 = mq * (-e * Ki[0] + Ki[2]);
    B22 = mq * (-e * Ki[1] + Ki[3]);
    nB = sqrt(B11 * B11 + B12 * B12 + B21 * B21 + B22 * B22);
    hi = (hypot(Tx, Ty) + nB) / c + 1e-300;
    for (it = 0; it <= 60; it++) {
        double lam = 0.5 * (lo + hi), M11 = B11 + c * lam, M22 = B22 + c * lam;
        double det = M11 * M22 - B12 * B21;
        sx = (M22 * Tx - B12 * Ty) / det;
        sy = (-B21 * Tx + M11 * Ty) / det;
        if (it == 60)
            break;
        if (sx * sx + sy * sy > 1.0)
            lo = lam;
        else
            hi = lam;
    }
    nn = hypot(sx, sy);
    *shx = sx / nn;
    *shy = sy / nn;
}

/* the isotropic return map with the turning coupling (friction.coupled_return): the point rho s of the
   bound, s = alpha T/|T| + beta J T/|T|, beta = -rho e/|T|, alpha = sqrt(1 - beta^2); 0 for T = 0 */
BSF_NODE void bsf_coupled_return(double Tx, double Ty, double rho, double e, double *vx, double *vy)
{
    double s2 = Tx * Tx + Ty * Ty, re = rho * e, tn, iq, tx, ty, beta, r, alpha;
    if (s2 > 1e-290 && s2 < 1e290 && fabs(re) < 1e145) {
        /* the same point with one square root and one division, independent of each other:
           alpha T/|T| = sqrt(|T|^2 - (rho e)^2) T/|T|^2, beta T/|T| = -rho e T/|T|^2 */
        double q = s2 - re * re, sq = sqrt(q > 0.0 ? q : 0.0), f = rho / s2;
        *vx = f * (sq * Tx - re * Ty);
        *vy = f * (sq * Ty + re * Tx);
        return;
    }
    tn = bsf_norm(Tx, Ty);
    iq = 1.0 / (tn > 0 ? tn : 1.0); /* one division */
    tx = Tx * iq;
    ty = Ty * iq;
    beta = -(rho * iq) * e;
    r = 1.0 - beta * beta;
    alpha = sqrt(r > 0.0 ? r : 0.0);
    *vx = rho * (tn > 0 ? alpha * tx + beta * ty : 0.0);
    *vy = rho * (tn > 0 ? alpha * ty - beta * tx : 0.0);
}

/* the anisotropic return map (friction._march, transient._return_map): u = mq K_t^-1 s with s of
   bsf_slide_aniso (0 where mq = 0) */
static void bsf_aniso_return(double Tx, double Ty, double mq, const double *kinv, double kxx, double kxy, double kyy,
                             double e, double c, double *vx, double *vy)
{
    double shx = 0.0, shy = 0.0;
    if (mq > 0)
        bsf_slide_aniso(Tx, Ty, mq, kinv, e, c, &shx, &shy);
    bsf_sliding_deflection(mq, shx, shy, kxx, kxy, kyy, vx, vy);
}

