def _brushsym_sin_over(z, s):
    """s/z, 1 at z = 0, with s = sin(z): Sinc(z) from a sine the kernel computes anyway
    (brushsym.symbolic.special.Sinc, as lowered by brushsym.codegen.printing.rewrite_sinc)."""
    z = numpy.asarray(z, dtype=numpy.float64)
    nonzero = z != 0
    return numpy.where(nonzero, s / numpy.where(nonzero, z, 1.0), 1.0)
