"""What the documentation shows of a claim's derivation, as text (LaTeX blocks), and its cache.

The Sphinx extension (:mod:`brushsym.sphinx.ext`) shows, for each claim, the paper's form, the
derived form, the steps and further expressions of its body.  Building a body (the derivation)
is most of a page's cost; :func:`display` keeps its text in the disk cache
(:mod:`brushsym.verification.cache`, as authenticated JSON) keyed like the claim's result, and
:func:`keep_display` stores it when ``brushsym verify`` has just built the body, so that the
documentation build after ``verify`` builds no derivation again.
"""

from __future__ import annotations


def _sympy():
    import sympy

    return sympy


def tex(obj) -> str:
    """LaTeX of one SymPy object: matrices as ``bmatrix``."""
    sp = _sympy()
    if isinstance(obj, str):
        return sp.latex(sp.Symbol(obj))
    return sp.latex(obj, mat_str="bmatrix", mat_delim="")


def _is_eq(obj) -> bool:
    sp = _sympy()
    return isinstance(obj, sp.Equality)


def _aligned(pairs) -> str:
    rows = [f"{tex(lhs)} &= {tex(rhs)}" for lhs, rhs in pairs]
    return r"\begin{aligned}" + r" \\ ".join(rows) + r"\end{aligned}"


def latex_blocks(obj) -> list[str]:
    """The display-math blocks showing ``obj``.

    ``None`` gives no block; a list of equations one aligned block; another
    list one block per item; a dict ``{symbol: expr}`` one aligned block.
    """
    sp = _sympy()
    if obj is None:
        return []
    if isinstance(obj, dict):
        items = sorted(obj.items(), key=lambda kv: sp.default_sort_key(sp.sympify(kv[0])
                                                                      if not isinstance(kv[0], str)
                                                                      else sp.Symbol(kv[0])))
        return [_aligned(items)] if items else []
    if isinstance(obj, (list, tuple)):
        if obj and all(_is_eq(o) for o in obj):
            return [_aligned([(o.lhs, o.rhs) for o in obj])]
        out = []
        for o in obj:
            out.extend(latex_blocks(o))
        return out
    return [tex(obj)]


def display_of(claim) -> dict:
    """What a claim's section shows of its body, as text: the LaTeX blocks of the paper's and
    the derived forms, the steps ``[text, blocks]``, the further expressions ``[key, blocks,
    text]`` and the notes; ``{"error": ...}`` when the body cannot be built."""
    try:
        body = claim.body()
    except Exception as exc:  # noqa: BLE001 - shown on the page, and failed by the checks
        return {"error": f"{type(exc).__name__}: {exc}"}
    return {"paper": latex_blocks(body.paper), "derived": latex_blocks(body.derived),
            "steps": [[str(text), latex_blocks(obj)] for text, obj in (body.steps or [])],
            "extra": [[str(k), latex_blocks(v), str(v)] for k, v in (body.extra or {}).items()],
            "notes": str(body.notes or "")}


def _decode_display(d):
    def texts(v):
        return isinstance(v, list) and all(isinstance(t, str) for t in v)

    ok = (isinstance(d, dict) and set(d) == {"paper", "derived", "steps", "extra", "notes"}
          and texts(d["paper"]) and texts(d["derived"]) and isinstance(d["notes"], str)
          and all(isinstance(s, list) and len(s) == 2 and isinstance(s[0], str) and texts(s[1])
                  for s in d["steps"])
          and all(isinstance(e, list) and len(e) == 3 and isinstance(e[0], str) and texts(e[1])
                  and isinstance(e[2], str) for e in d["extra"]))
    if not ok:
        raise ValueError("not a claim display")
    return d


def display(claim) -> dict:
    """:func:`display_of`, kept in the disk cache (as authenticated JSON, keyed like the claim's
    result on what the claim depends on, :func:`brushsym.verification.verify.claim_deps`): building a body
    (the derivation) is most of a page's cost, and its text is a function of the same sources.
    A body that cannot be built is never kept."""
    from brushsym.verification import cache
    from brushsym.verification.verify import _shared, claim_deps

    if not _shared(claim):
        return display_of(claim)
    shown = cache.get_or_compute("display", claim.id, lambda: display_of(claim),
                                 valid=lambda d: isinstance(d, dict) and "error" not in d,
                                 encode=dict, decode=_decode_display, deps=claim_deps(claim))
    return shown


def keep_display(claim) -> None:
    """Store :func:`display_of` ``claim`` in the disk cache when its body is built in this
    process (``brushsym verify`` runs the checks on it), so that the documentation build does
    not build it again."""
    from brushsym.verification import cache
    from brushsym.verification.verify import _shared, claim_deps

    if getattr(claim, "_body", None) is None or not _shared(claim):
        return
    shown = display_of(claim)
    if "error" not in shown:
        cache.store("display", claim.id, shown, encode=dict, decode=_decode_display,
                    deps=claim_deps(claim))
