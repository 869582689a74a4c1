def _gauss_legendre_sum(density, name, nodes, shape, args, nout):
    """The sums over the rule ``nodes`` (rows t, s, weight) of the ``nout`` outputs of kernel
    ``density`` (named ``name``) at the points of ``args`` (the parameters after the two node
    coordinates, prepared to ``shape``): every point is validated first by evaluating the
    density at the first node, then the points are summed in chunks."""
    m = nodes.shape[0]
    if int(numpy.prod(shape)) > MAX_POINTS // m:  # time: m evaluations a point
        raise InputError(f'at most {MAX_POINTS // m} operating points in one call (each takes '
                         f'{m} evaluations of {name})', None,
                         f'the arguments broadcast to shape {shape}: split them into several calls')
    density(nodes[0, 0], nodes[0, 1], *args)  # validates every point
    flat = [numpy.broadcast_to(v, shape).reshape(-1, 1) for v in args]
    size = flat[0].shape[0]
    res = [numpy.zeros(size) for _ in range(nout)]
    step = max(1, 65536 // m)
    for i in range(0, size, step):
        r = density(nodes[:, 0], nodes[:, 1], *[v[i:i + step] for v in flat])
        for j in range(nout):
            res[j][i:i + step] = r[j] @ nodes[:, 2]
    return tuple(v.reshape(shape) for v in res)
