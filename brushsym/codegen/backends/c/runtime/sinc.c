/* sin(z)/z, 1 at z = 0 (brushsym.special.Sinc) */
static inline double brushsym_sinc_(double z)
{
    return z != 0.0 ? sin(z) / z : 1.0;
}
