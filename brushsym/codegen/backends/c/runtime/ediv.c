/* Ediv(p, q) = (E(p) - E(q))/(p - q), E(z) = (exp(i z) - 1)/(i z), E'(p) at p = q
   (brushsym.special.Ediv).  With |P| >= |Q|: the series for |P| < 2 (16 terms for
   |P| < 1/2, 24 else); else
   (exp(i r) E(delta) - E(r))/P with r = Q, delta = P - r (its rounding error added to
   first order), or for Q near -P the reflection (delta Ediv(P, r) + 2 i Im E(r))/(P - Q)
   with r = -Q, delta = P + Q (exact) */
static inline double _Complex brushsym_ediv_(double p, double q)
{
    const int swap = fabs(q) > fabs(p) || (fabs(q) == fabs(p) && q > p);
    const double P = swap ? q : p, Q = swap ? p : q;
    double re, im;
    if (!(fabs(P) >= 0.5)) {
        brushsym_ediv_near_(P, Q, &re, &im);
    } else if (!(fabs(P) >= 2.0)) {
        brushsym_ediv_series_(P, Q, &re, &im);
    } else {
        const int reflect = (P < 0.0) != (Q < 0.0) && Q != 0.0 && 2.0 * fabs(Q) >= fabs(P);
        const double r = reflect ? -Q : Q;
        const double d = P - r, t = d - P, dlo = (P - (d - t)) + (-r - t);
        const double hr = 0.5 * r, cr = cos(hr), sr = sin(hr);
        const double gr = r != 0.0 ? sr / hr : 1.0;
        const double er_re = cr * cr - sr * sr, er_im = 2.0 * cr * sr;
        const double Er_re = cr * gr, Er_im = sr * gr;
        const double hd = 0.5 * d, cd = cos(hd), sd = sin(hd);
        const double gd = d != 0.0 ? sd / hd : 1.0;
        const double f = d != 0.0 ? dlo / d : 0.0;
        const double Ed0_re = cd * gd, Ed0_im = sd * gd;
        const double Ed_re = Ed0_re + f * (1.0 - d * Ed0_im - Ed0_re);
        const double Ed_im = Ed0_im + f * (d * Ed0_re - Ed0_im);
        const double W_re = er_re * Ed_re - er_im * Ed_im - Er_re;
        const double W_im = er_re * Ed_im + er_im * Ed_re - Er_im;
        if (reflect) {
            const double g = d / P, h = P - Q;
            re = (g * W_re) / h;
            im = (g * W_im + 2.0 * Er_im) / h;
        } else {
            re = W_re / P;
            im = W_im / P;
        }
    }
    return re + im * I;
}
