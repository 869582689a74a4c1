/* 1 - x^2/a^2 - y^2/b^2 (brushsym.special.EllipseDepth) with a small relative error
   near the ellipse: (a2 b2 - b2 x2 - a2 y2)/(a2 b2) with the squares and their sum in
   double-double, the arguments scaled by powers of 2 (exactly) when they are large or
   small */
static inline double brushsym_ellipse_depth_(double x, double y, double a, double b)
{
    double l1, l2, l3;
    if (!(a >= 1e-60 && a <= 1e60 && b >= 1e-60 && b <= 1e60 && fabs(x) <= 1e60
          && fabs(y) <= 1e60)) {
        int ea, eb;
        (void)frexp(a, &ea);
        (void)frexp(b, &eb);
        x = ldexp(x, -ea);
        a = ldexp(a, -ea);
        y = ldexp(y, -eb);
        b = ldexp(b, -eb);
    }
    {
        const double h1 = brushsym_dd_square_(a, b, &l1);
        const double h2 = brushsym_dd_square_(b, x, &l2);
        const double h3 = brushsym_dd_square_(a, y, &l3);
        const double s1 = h1 - h2, t1 = s1 - h1, e1 = (h1 - (s1 - t1)) + (-h2 - t1);
        const double s2 = s1 - h3, t2 = s2 - s1, e2 = (s1 - (s2 - t2)) + (-h3 - t2);
        const double quot = (s2 + ((e1 + e2) + ((l1 - l2) - l3))) / h1;
        return quot - quot * (l1 / h1);
    }
}
