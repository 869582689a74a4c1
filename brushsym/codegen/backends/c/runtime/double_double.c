/* p = a*b rounded, *err = a*b - p exactly (TwoProduct: fma where it is a hardware
   instruction, else Dekker's product with Veltkamp's splitting, |a|, |b| < 2^995) */
static inline double brushsym_two_prod_(double a, double b, double *err)
{
    const double p = a * b;
#ifdef FP_FAST_FMA
    *err = fma(a, b, -p);
#else
    const double sa = 134217729.0 * a, sb = 134217729.0 * b;
    const double ah = sa - (sa - a), bh = sb - (sb - b);
    const double al = a - ah, bl = b - bh;
    *err = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
#endif
    return p;
}

/* (a*b)^2 as hi + *lo, with a relative error of a few 2^-106 */
static inline double brushsym_dd_square_(double a, double b, double *lo)
{
    double l, e;
    const double h = brushsym_two_prod_(a, b, &l);
    const double hh = brushsym_two_prod_(h, h, &e);
    *lo = e + l * (2.0 * h + l);
    return hh;
}
