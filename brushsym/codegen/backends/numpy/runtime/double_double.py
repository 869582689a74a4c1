def _brushsym_two_prod(a, b):
    """(p, e) with p + e = a*b exactly (Dekker's product, Veltkamp's splitting: NumPy has
    no fma); |a|, |b| < 2**995."""
    p = a * b
    sa, sb = 134217729.0 * a, 134217729.0 * b
    ah, bh = sa - (sa - a), sb - (sb - b)
    al, bl = a - ah, b - bh
    return p, ((ah * bh - p) + ah * bl + al * bh) + al * bl


def _brushsym_dd_square(a, b):
    """(a*b)**2 as hi + lo, with a relative error of a few 2**-106."""
    h, l = _brushsym_two_prod(a, b)
    hh, e = _brushsym_two_prod(h, h)
    return hh, e + l * (2.0 * h + l)
