/* the sign of x as a double: -1, 0 (x itself), 1, NaN for NaN (as numpy.sign) */
static inline double brushsym_sign_(double x)
{
    return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : x);
}
