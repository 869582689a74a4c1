"""Which numbered equations (1)–(87) of the paper are covered, and by what.

Every equation of the paper is listed with a few words on what it is; each is
either covered by one or more claims, or recorded as a definition (with the
function implementing it), or shown as not yet covered.

A claim *cites* the equations it lists (``brushsym verify --only 42a`` selects
the claims citing (42a)); it *exercises* an equation when its checks depend on
that equation's transcription. That is not declared but recorded: the functions
implementing an equation (:func:`brushsym.verification.claims.implements`, e.g. those of
:mod:`brushsym.symbolic.model`) note their use while a claim is built or checked, and a
claim exercises its own printed form (``ClaimBody.paper``, the equation it
lists first) only when one of its checks compares that very object
(:attr:`brushsym.verification.claims.Claim.exercised`). :func:`exercise_rows` and
``brushsym verify --coverage`` show, for each equation, the claims that
exercise it and those that only cite it.
"""

from __future__ import annotations

import re

from .claims import REGISTRY

#: The numbered equations of the paper, with a short description.
EQUATIONS = {
    1: "micro-sliding velocity", 2: "velocity field, spin and camber tensors",
    3: "camber and turn spin", 4: "adhesion and sliding conditions", 5: "sliding direction",
    6: "adhesion and sliding regions", 7: "constitutive law", 8: "stiffness matrix",
    9: "leading, neutral and trailing edges", 10: "BC on the leading edge", 11: "IC",
    12: "sliding-edge function", 13: "sliding edge", 14: "BC from adhesion to sliding",
    15: "PDE of the exact theory", 16: "characteristic system", 17: "integral solution",
    18: "transition matrices", 19: "noncharacteristic condition det J != 0",
    20: "characteristics for constant slips", 21: "camber and turn rotation matrices",
    22: "cambering centre", 23: "zeta tilde", 24: "turning centre", 25: "u tilde",
    26: "characteristic circles, varsigma and s0", 27: "steady-state solution (exact theory)",
    28: "Sigma and Psi", 29: "travelling-edge function", 30: "steady-state domain P-",
    31: "transient solution, general slips", 32: "x0(x, s), general slips",
    33: "transient solution, constant slips", 34: "x0(x, s), constant slips",
    35: "transient domain P+", 36: "global solution", 37: "local coordinates (distance from entrance)",
    38: "micro-sliding velocity, classic theory", 39: "PDE of the classic theory",
    40: "BC, classic theory", 41: "IC, classic theory", 42: "steady-state and transient solutions, classic",
    43: "sliding deflection", 44: "sliding solutions, pure lateral slip",
    45: "global solution with limited friction", 46: "adhesion solution, pure lateral slip",
    47: "adhesion and sliding sets", 48: "admissible IC", 49: "parabolic pressure",
    50: "sliding solutions, pure spin", 51: "adhesion solution, pure spin",
    52: "sliding solutions, lateral slip and spin", 53: "adhesion solution, lateral slip and spin",
    54: "conditions y < R_gamma", 55: "rectangular patch", 56: "leading edges of the rectangle",
    57: "subdomains P1, P2, P3", 58: "Gamma(x)", 59: "radii R0-R4", 60: "circles C0-C4",
    61: "steady and transient subdomains", 62: "steady-state solutions on P1, P2, P3",
    63: "Sigma_1, Sigma_2, Sigma_3", 64: "Psi_1, Psi_2, Psi_3", 65: "elliptical patch",
    66: "leading and trailing edges of the ellipse", 67: "radii of the ellipse",
    68: "circles C1, C2 of the ellipse", 69: "y0(rho(x)) for the ellipse",
    70: "det J0 for the BC", 71: "det J0 as boundary flux", 72: "normal and edge velocity",
    73: "unit normal", 74: "det J0 != 0 on the leading edge", 75: "det J0 for the IC",
    76: "Lemma B.1", 77: "Lemma B.1, proof step", 78: "Lemma B.1, proof step",
    79: "Lemma B.1, proof step", 80: "Lemma B.1, proof step", 81: "Lemma B.2",
    82: "Lemma B.2, proof step", 83: "Lemma B.2, proof step", 84: "Lemma B.3, proof",
    85: "Lemma B.4", 86: "Lemma B.6", 87: "Lemma B.7",
}


#: Sub-labels of the equations numbered with letters in the paper.
SUBLABELS = {
    2: "abc", 3: "ab", 4: "ab", 6: "ab", 9: "abc", 16: "abc", 17: "abc", 18: "ab", 20: "abc",
    21: "ab", 26: "abc", 28: "ab", 42: "ab", 44: "ab", 47: "ab", 50: "ab", 52: "ab", 54: "ab",
    56: "abc", 57: "abc", 60: "abcde", 61: "abc", 62: "abc", 63: "abc", 64: "abcdef", 66: "ab",
    68: "ab", 76: "abcd", 81: "abcd", 85: "ab", 86: "abcd", 87: "abcd",
}


def _covered(n, labels):
    """``"full"``, ``"partial"`` or ``None``: how the cited ``labels`` cover equation ``n``
    (citing ``42`` covers all of (42a), (42b); citing only ``56a`` covers (56) in part)."""
    mine = {lab for lab in labels if _base(lab) == n}
    if not mine:
        return None
    if str(n) in mine or n not in SUBLABELS:
        return "full"
    return "full" if {f"{n}{c}" for c in SUBLABELS[n]} <= mine else "partial"


def _base(label: str) -> int:
    m = re.match(r"(\d+)", label)
    return int(m.group(1)) if m else -1


def coverage():
    """Rows ``(number, description, claims, definitions, state)`` for (1)–(87).

    ``state`` is ``claim`` (claims cover the equation, all its sub-equations),
    ``partial claim`` (claims cover some of its sub-equations), ``definition``,
    ``partial definition`` or ``not yet covered``."""
    REGISTRY.load()
    rows = []
    all_claims = REGISTRY.select()
    for n, what in EQUATIONS.items():
        claims = [c for c in all_claims if any(_base(e) == n for e in c.equations)]
        defs = [d for d in REGISTRY.definitions if any(_base(e) == n for e in d.equations)]
        by_claims = _covered(n, [e for c in claims for e in c.equations])
        by_defs = _covered(n, [e for d in defs for e in d.equations])
        if by_claims == "full":
            state = "claim"
        elif by_claims == "partial":
            state = "partial claim"
        elif by_defs:
            state = "definition" if by_defs == "full" else "partial definition"
        else:
            state = "not yet covered"
        rows.append((n, what, claims, defs, state))
    return rows


def exercised(claims=None, skip_costly=True):
    """``{claim id: frozenset of labels}``: the equations each claim exercises
    (:attr:`brushsym.verification.claims.Claim.exercised`; each body is built, once per process), or
    ``None`` when that is not determined: the build fails, or the claim's build takes minutes
    (:attr:`brushsym.verification.claims.Registry.costly_builds`, with ``skip_costly``) and has not run in
    this process."""
    REGISTRY.load()
    out = {}
    for c in (REGISTRY.select() if claims is None else claims):
        if skip_costly and c.id in REGISTRY.costly_builds and c._body is None:
            out[c.id] = None
            continue
        try:
            out[c.id] = c.exercised
        except Exception:  # noqa: BLE001 - a claim that cannot be built exercises nothing known
            out[c.id] = None
    return out


def exercise_rows(claims=None, uses=None):
    """Rows ``(number, exercised_by, cites_only, undetermined, uncited)`` for (1)-(87): the claims
    citing the equation whose checks exercise it, those citing it that do not, those citing it
    for which it is not determined (:func:`exercised`), and the claims exercising it without
    citing it (``--only`` does not select those)."""
    REGISTRY.load()
    claims = REGISTRY.select() if claims is None else list(claims)
    uses = exercised(claims) if uses is None else uses

    def hits(c, n):
        return any(_base(e) == n for e in uses.get(c.id) or ())

    rows = []
    for n in EQUATIONS:
        citing = [c for c in claims if any(_base(e) == n for e in c.equations)]
        unknown = [c for c in citing if uses.get(c.id) is None]
        ex = [c for c in citing if hits(c, n)]
        only = [c for c in citing if c not in ex and c not in unknown]
        other = [c for c in claims if c not in citing and hits(c, n)]
        rows.append((n, ex, only, unknown, other))
    return rows


def format_coverage(rows=None, exercise=True, claims=None) -> str:
    """The listing of ``brushsym verify --coverage``: for each equation its state, what it is and
    what covers it; with ``exercise`` (the default: every claim is built, except those of
    :attr:`brushsym.verification.claims.Registry.costly_builds` not built yet), each covered equation also says
    which citing claims exercise it and which only cite it (among ``claims``, default all)."""
    rows = rows or coverage()
    ex = {r[0]: r for r in exercise_rows(claims)} if exercise else {}
    out = [f"{'eq':>4}  {'state':16}  description / covered by"]
    for n, what, claims, defs, state in rows:
        who = ", ".join(c.id for c in claims) or ", ".join(d.where for d in defs)
        if n in ex and (claims or ex[n][4]):
            _, by, only, unknown, other = ex[n]
            who = (f"exercised by: {', '.join(c.id for c in by) or 'none'}"
                   f"; cites only: {', '.join(c.id for c in only) or 'none'}")
            if unknown:
                who += f"; not determined (not built): {', '.join(c.id for c in unknown)}"
            if other:
                who += f"; also exercised, uncited, by {len(other)} claim(s)"
            if not claims and defs:
                who = ", ".join(d.where for d in defs) + "; " + who
        out.append(f"({n:>2})  {state:16}  {what}" + (f"  [{who}]" if who else ""))
    count = {st: sum(r[4] == st for r in rows) for st in
             ("claim", "partial claim", "definition", "partial definition", "not yet covered")}
    out.append(f"{count['claim']} equations covered by claims, {count['partial claim']} in part, "
               f"{count['definition']} definitions ({count['partial definition']} in part), "
               f"{count['not yet covered']} not yet covered, of {len(rows)}")
    if exercise:
        cited = sum(bool(ex[n][1]) or bool(ex[n][2]) for n in ex)
        exer = sum(bool(ex[n][1]) for n in ex)
        out.append(f"of the {cited} equations cited by claims, {exer} are exercised by a citing claim "
                   f"(its checks depend on the equation's transcription); the others are only cited. "
                   f"'verify --only N' selects the claims citing (N), exercising or not.")
    return "\n".join(out)
