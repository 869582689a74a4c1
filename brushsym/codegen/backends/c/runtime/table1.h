/**
 * A function of one parameter tabulated on the uniform grid x0 + i dx, i = 0, ..., n - 1
 * (n >= 2, x0 finite, dx finite and > 0), for brushsym_table1_eval.
 */
typedef struct brushsym_table1 {
    double x0;            /**< first node */
    double dx;            /**< spacing of the nodes (finite, > 0) */
    size_t n;             /**< number of nodes (>= 2) */
    const double *values; /**< [n] values at the nodes */
} brushsym_table1;

/**
 * A brushsym_callback1 interpolating the table ctx (a const brushsym_table1 *) linearly: out[0]
 * = the interpolated value at p0. Outside [x0, x0 + (n - 1) dx] (accepted up to 1e-12 of its
 * length beyond either end, a rounding margin), for a malformed table (n < 2, values NULL, x0
 * or dx not finite, dx <= 0) or a NULL ctx it leaves out[0] = NaN, which the kernel reports as
 * BRUSHSYM_E_CALLBACK.
 */
void brushsym_table1_eval(double p0, double *out, void *ctx);
