/* the lesser / greater of a and b, NaN if either is NaN (as numpy.minimum, numpy.maximum) */
static inline double brushsym_min_(double a, double b)
{
    return (a < b || isnan(a)) ? a : b;
}

static inline double brushsym_max_(double a, double b)
{
    return (a > b || isnan(a)) ? a : b;
}
