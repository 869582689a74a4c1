def _brushsym_ellipse_depth(x, y, a, b):
    """1 - x**2/a**2 - y**2/b**2 (brushsym.symbolic.special.EllipseDepth) with a small relative
    error near the ellipse: (a2 b2 - b2 x2 - a2 y2)/(a2 b2) with the squares and
    their sum in double-double, the arguments scaled by powers of 2 (exactly)."""
    x, y, a, b = numpy.broadcast_arrays(*(numpy.asarray(v, dtype=numpy.float64)
                                          for v in (x, y, a, b)))
    ea, eb = numpy.frexp(a)[1], numpy.frexp(b)[1]
    x, a = numpy.ldexp(x, -ea), numpy.ldexp(a, -ea)
    y, b = numpy.ldexp(y, -eb), numpy.ldexp(b, -eb)
    h1, l1 = _brushsym_dd_square(a, b)
    h2, l2 = _brushsym_dd_square(b, x)
    h3, l3 = _brushsym_dd_square(a, y)
    s1 = h1 - h2
    t = s1 - h1
    e1 = (h1 - (s1 - t)) + (-h2 - t)
    s2 = s1 - h3
    t = s2 - s1
    e2 = (s1 - (s2 - t)) + (-h3 - t)
    with numpy.errstate(divide="ignore", invalid="ignore"):
        quot = (s2 + ((e1 + e2) + ((l1 - l2) - l3))) / h1
        return quot - quot * (l1 / h1)
