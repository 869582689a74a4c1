/* s/z, 1 at z = 0, with s = sin(z): Sinc(z) from a sine the kernel computes anyway
   (brushsym.special.Sinc, as lowered by brushsym.codegen.printing.rewrite_sinc) */
static inline double brushsym_sin_over_(double z, double s)
{
    return z != 0.0 ? s / z : 1.0;
}
