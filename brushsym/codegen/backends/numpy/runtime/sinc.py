def _brushsym_sinc(z):
    """sin(z)/z, 1 at z = 0 (brushsym.symbolic.special.Sinc)."""
    z = numpy.asarray(z, dtype=numpy.float64)
    nonzero = z != 0
    zs = numpy.where(nonzero, z, 1.0)
    return numpy.where(nonzero, numpy.sin(zs) / zs, 1.0)
