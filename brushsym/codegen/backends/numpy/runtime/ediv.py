def _brushsym_ediv_far(P, Q):
    """Ediv(P, Q) for |P| >= max(2, |Q|): (exp(i r) E(delta) - E(r))/P with r = Q,
    delta = P - r (its rounding error added to first order), or for Q near -P the
    reflection (delta Ediv(P, r) + 2 i Im E(r))/(P - Q) with r = -Q, delta = P + Q."""
    reflect = ((P < 0) != (Q < 0)) & (Q != 0) & (2.0 * numpy.abs(Q) >= numpy.abs(P))
    r = numpy.where(reflect, -Q, Q)
    d = P - r
    t = d - P
    dlo = (P - (d - t)) + (-r - t)
    hr = 0.5 * r
    cr, sr = numpy.cos(hr), numpy.sin(hr)
    nzr = r != 0
    gr = numpy.where(nzr, sr / numpy.where(nzr, hr, 1.0), 1.0)
    er_re, er_im = cr * cr - sr * sr, 2.0 * cr * sr
    Er_re, Er_im = cr * gr, sr * gr
    hd = 0.5 * d
    cd, sd = numpy.cos(hd), numpy.sin(hd)
    nzd = d != 0
    gd = numpy.where(nzd, sd / numpy.where(nzd, hd, 1.0), 1.0)
    Ed_re, Ed_im = cd * gd, sd * gd
    f = numpy.where(nzd, dlo / numpy.where(nzd, d, 1.0), 0.0)
    Ed_re, Ed_im = Ed_re + f * (1.0 - d * Ed_im - Ed_re), Ed_im + f * (d * Ed_re - Ed_im)
    W_re = er_re * Ed_re - er_im * Ed_im - Er_re
    W_im = er_re * Ed_im + er_im * Ed_re - Er_im
    g, h = d / P, numpy.where(reflect, P - Q, 1.0)
    return (numpy.where(reflect, (g * W_re) / h, W_re / P),
            numpy.where(reflect, (g * W_im + 2.0 * Er_im) / h, W_im / P))


def _brushsym_ediv(p, q):
    """The divided difference (E(p) - E(q))/(p - q) of E(z) = (exp(i z) - 1)/(i z),
    E'(p) at p = q (brushsym.symbolic.special.Ediv), as a complex128 array."""
    p, q = numpy.broadcast_arrays(numpy.asarray(p, dtype=numpy.float64),
                                  numpy.asarray(q, dtype=numpy.float64))
    shape = p.shape
    p, q = p.ravel(), q.ravel()
    swap = (numpy.abs(q) > numpy.abs(p)) | ((numpy.abs(q) == numpy.abs(p)) & (q > p))
    P, Q = numpy.where(swap, q, p), numpy.where(swap, p, q)
    out = numpy.empty(p.shape, dtype=numpy.complex128)
    near = ~(numpy.abs(P) >= 0.5)
    series = ~(numpy.abs(P) >= 2.0) & ~near
    far = ~near & ~series
    for mask, fn in ((near, _brushsym_ediv_near), (series, _brushsym_ediv_series),
                     (far, _brushsym_ediv_far)):
        if mask.any():
            out.real[mask], out.imag[mask] = fn(P[mask], Q[mask])
    return out.reshape(shape)
