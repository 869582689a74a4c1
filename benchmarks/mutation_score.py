"""Mutation score of the claims: does ``brushsym verify`` notice a deliberate error?

Each mutation is one textual edit of a source file (a transcription of the paper, the model of
Sect. 2 or a case table): a sign, a factor, swapped symbols, a dropped case, a flipped inequality.
For each, the script copies the package into a temporary folder (never editing the checkout),
applies the edit there, and runs ``brushsym verify --only <the affected claims>`` in a subprocess
whose ``sys.path`` starts with that copy (the script checks that the copy is the one imported).
A mutation is *killed* when a claim fails (exit status 1), *survives* when every claim still passes
(status 0); anything else (the edit does not apply, no claim matches, a crash, the time limit) is
reported as an error, not counted as killed.

It prints one line per mutation, the score and every survivor; it asserts nothing.

    .venv/bin/python benchmarks/mutation_score.py              # every mutation, 2 at a time
    .venv/bin/python benchmarks/mutation_score.py -j 1 --only 'model.*'
    .venv/bin/python benchmarks/mutation_score.py --list       # the mutations, nothing run
    .venv/bin/python benchmarks/mutation_score.py --sample 10 --seed 3

The list is fixed (the order of the run is shuffled with ``--seed``, default 20220102, so that a
partial run samples every part of the paper); the claims of each mutation are chosen among those that
run in seconds (none of exact.rectangle.forces, exact.ellipse.classic_limit, exact.ellipse.forces).
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import dataclasses
import fnmatch
import json
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


@dataclasses.dataclass(frozen=True)
class Mutation:
    id: str
    kind: str  # sign | factor | swap | drop | flip
    file: str  # relative to the repository root
    old: str  # must occur exactly once in the file
    new: str
    claims: tuple  # the claims to run (ids or glob patterns of brushsym verify --only)
    note: str = ""


M = Mutation
MODEL, SECT2 = "brushsym/symbolic/model.py", "derivations/sect2_model.py"
CLASSIC, EXACT = "derivations/sect4_1_classic.py", "derivations/sect3_exact.py"
SLIDING, LEMMAS = "derivations/sect4_2_sliding.py", "derivations/appB_lemmas.py"
FRICTION = "derivations/sect3_friction.py"
SECT2_CLAIMS = ("model.*", "classic.micro_sliding_local")

MUTATIONS = [
    # --- the model of Sect. 2 (brushsym/symbolic/model.py) ---------------------------------------------
    M("model.K_transposed", "swap", MODEL, "    return K * u\n", "    return K.T * u\n",
      SECT2_CLAIMS + ("sliding.friction_bound",), "(7): K u replaced by K^T u"),
    M("model.K_sign", "sign", MODEL, "    return K * u\n", "    return -K * u\n",
      SECT2_CLAIMS + ("sliding.friction_bound",), "(7): q_t = -K_t u_t"),
    M("model.K8_swapped", "swap", MODEL, "return sp.Matrix([[S.kxx, S.kxy], [S.kyx, S.kyy]])",
      "return sp.Matrix([[S.kxx, S.kyx], [S.kxy, S.kyy]])", SECT2_CLAIMS, "(8): k_xy and k_yx swapped"),
    M("model.K_iso_factor", "factor", MODEL, "return S.k * sp.eye(2)", "return 2 * S.k * sp.eye(2)",
      SECT2_CLAIMS + ("sliding.friction_bound",), "K_t = 2k I for the isotropic bristle"),
    M("model.spin_tensor_sign", "sign", MODEL, "return sp.Matrix([[0, -phi], [phi, 0]])",
      "return sp.Matrix([[0, phi], [-phi, 0]])", SECT2_CLAIMS + ("classic.steady_state",), "(2b) transposed"),
    M("model.camber_tensor_sign", "sign", MODEL, "return sp.Matrix([[0, phi_gamma], [-phi_gamma, 0]])",
      "return sp.Matrix([[0, -phi_gamma], [phi_gamma, 0]])", ("exact.circles", "model.*"), "(2c) transposed"),
    M("model.velocity_field_sign", "sign", MODEL, "return -E_X + camber_tensor(phi_gamma) * xv",
      "return E_X + camber_tensor(phi_gamma) * xv", ("exact.circles",), "(2a): +e_x"),
    M("model.rotation_camber_flip", "sign", MODEL, "return sp.Matrix([[c, sn], [-sn, c]])",
      "return sp.Matrix([[c, -sn], [sn, c]])", ("model.rotation_matrices",), "(21a) transposed"),
    M("model.rotation_turn_flip", "sign", MODEL, "return sp.Matrix([[c, -sn], [sn, c]])",
      "return sp.Matrix([[c, sn], [-sn, c]])", ("model.rotation_matrices",), "(21b) transposed"),
    M("model.transition_camber_flip", "sign", MODEL,
      "return sp.Matrix([[sp.cos(ang), sp.sin(ang)], [-sp.sin(ang), sp.cos(ang)]])",
      "return sp.Matrix([[sp.cos(ang), -sp.sin(ang)], [sp.sin(ang), sp.cos(ang)]])",
      ("exact.transition_matrices",), "(18a) transposed"),
    M("model.micro_sliding_chi_psi", "sign", MODEL, "(xv + chi_psi * u) + transport",
      "(xv - chi_psi * u) + transport", ("exact.steady_state", "exact.transient", "model.*"), "(1): x - chi_psi u"),
    M("model.micro_sliding_sigma", "sign", MODEL, "return -sigma - spin_tensor(phi) * (xv",
      "return sigma - spin_tensor(phi) * (xv", ("classic.micro_sliding_local", "classic.steady_state"),
      "(1): +sigma"),
    M("model.micro_sliding_chi_gamma", "sign", MODEL, "vbar = velocity_field(xv, (1 - chi_psi) * phi)",
      "vbar = velocity_field(xv, (1 + chi_psi) * phi)", ("exact.steady_state", "exact.transient", "model.*"),
      "(1), (3): chi_gamma = 1 + chi_psi"),
    M("model.classic_rhs_xi", "sign", MODEL, "spin_tensor(phi) * sp.Matrix([xL - xi, eta])",
      "spin_tensor(phi) * sp.Matrix([xL + xi, eta])", ("classic.steady_state", "classic.transient"),
      "(39): x_L + xi"),
    M("model.sliding_indicator_sign", "sign", MODEL, "return sp.sqrt(q[0] ** 2 + q[1] ** 2) - mu * qz",
      "return sp.sqrt(q[0] ** 2 + q[1] ** 2) + mu * qz", ("model.sliding_indicator",), "(12): + mu q_z"),
    # --- transcriptions of Sect. 2 (derivations/sect2_model.py) ----------------------------------
    M("sect2.38_sigma", "sign", SECT2, "paper = (-S.sigma - M.spin_tensor()", "paper = (S.sigma - M.spin_tensor()",
      ("classic.micro_sliding_local",), "(38): +sigma"),
    M("sect2.12_factor", "factor", SECT2, "paper = S.k * sp.sqrt(ux ** 2 + uy ** 2) - S.mu * qz",
      "paper = S.k * sp.sqrt(ux ** 2 + 2 * uy ** 2) - S.mu * qz", ("model.sliding_indicator",),
      "(12), isotropic: 2 u_y^2"),
    M("sect2.14_swapped", "swap", SECT2, "sp.Matrix([[kyy, -kxy], [-kyx, kxx]]) / det8",
      "sp.Matrix([[kyy, -kyx], [-kxy, kxx]]) / det8", ("model.constitutive_law",),
      "(14): K^-T instead of K^-1"),
    M("sect2.7_swapped", "swap", SECT2, "paper = sp.Matrix([kxx * ux + kxy * uy, kyx * ux + kyy * uy])",
      "paper = sp.Matrix([kxx * ux + kyx * uy, kxy * ux + kyy * uy])", ("model.constitutive_law",),
      "(7) written out with k_xy and k_yx swapped"),
    # --- the classic theory (Sect. 4.1) ----------------------------------------------------------
    M("classic.42a_factor", "factor", CLASSIC, "xi * sp.Matrix([xL - xi / 2, eta])",
      "xi * sp.Matrix([xL - xi, eta])", ("classic.steady_state",), "(42a): x_L - xi"),
    M("classic.42a_sign", "sign", CLASSIC, "return S.sigma * xi + M.spin_tensor(phi) * xi",
      "return S.sigma * xi - M.spin_tensor(phi) * xi", ("classic.steady_state",), "(42a): - A_phi"),
    M("classic.42b_factor", "factor", CLASSIC, "sp.Matrix([xL - xi + s / 2, eta]) + U0",
      "sp.Matrix([xL - xi + s / 3, eta]) + U0", ("classic.transient",), "(42b): s/3"),
    M("classic.42b_sign", "sign", CLASSIC, "return S.sigma * s + M.spin_tensor(phi) * s",
      "return -S.sigma * s + M.spin_tensor(phi) * s", ("classic.transient",), "(42b): -sigma s"),
    M("classic.travelling_edge_flip", "sign", CLASSIC, 'paper=sp.Eq(sp.Symbol("gamma_Sigma"), xi - s)',
      'paper=sp.Eq(sp.Symbol("gamma_Sigma"), s - xi)', ("classic.travelling_edge",), "gamma_Sigma = s - xi"),
    # --- the exact theory (Sect. 3) --------------------------------------------------------------
    M("exact.26a_sign", "sign", EXACT, "return v[0] ** 2 + (v[1] - 1 / pg) ** 2",
      "return v[0] ** 2 + (v[1] + 1 / pg) ** 2", ("exact.circles",), "(26a): centre at -1/phi_gamma"),
    M("exact.26b_factor", "factor", EXACT, "- sp.atan(v0[0] / (v0[1] - 1 / pg))) / pg",
      "- sp.atan(v0[0] / (v0[1] - 1 / pg))) / (2 * pg)", ("exact.circles",),
      "(26b): 1/(2 phi_gamma)"),
    M("exact.27_sign", "sign", EXACT, "return M.rotation_turn(Sig, pp) * (-u_tilde(entry)) + u_tilde(X)",
      "return M.rotation_turn(Sig, pp) * (u_tilde(entry)) + u_tilde(X)", ("exact.steady_state",),
      "(27): Psi = +u tilde"),
    M("exact.33_sign", "sign", EXACT, "return M.rotation_turn(dist, pp) * (u0 - u_tilde(x0)) + u_tilde(X)",
      "return M.rotation_turn(dist, pp) * (u0 + u_tilde(x0)) + u_tilde(X)", ("exact.transient",),
      "(33): u_t0 + u tilde"),
    M("exact.25_sign", "sign", EXACT, "return -M.turn_tensor(pp).inv() * S.sigma - v + x_Cpsi()",
      "return M.turn_tensor(pp).inv() * S.sigma - v + x_Cpsi()", ("exact.steady_state", "exact.constant_slips"),
      "(25): +A^-1 sigma"),
    # --- sliding (Sect. 4.2) ---------------------------------------------------------------------
    M("sliding.43_factor", "factor", SLIDING, "paper = S.mu / S.k * q * shat", "paper = S.mu * S.k * q * shat",
      ("sliding.friction_bound",), "(43): mu k q_z s_t"),
    M("sliding.44a_sign", "sign", SLIDING, "m = k * sp.Abs(sy) - mu * dq if eps == 1",
      "m = k * sp.Abs(sy) + mu * dq if eps == 1", ("sliding.pure_lateral",), "(44a): + mu q_z'"),
    M("sliding.50a_sign", "sign", SLIDING, "m = k * ((sp.Abs(phi) - pc) * (a - xi) if eps == 1",
      "m = k * ((sp.Abs(phi) + pc) * (a - xi) if eps == 1", ("sliding.pure_spin",), "(50a): |phi| + phi_cr"),
    M("sliding.52a_sign", "sign", SLIDING, "m = sp.Abs(sy) - (pc - sp.Abs(phi) * sg) * (a - xi)",
      "m = sp.Abs(sy) - (pc + sp.Abs(phi) * sg) * (a - xi)", ("sliding.combined",),
      "(52a): phi_cr + |phi| sgn"),
    M("sliding.52b_flip", "flip", SLIDING, "m = (pc + sp.Abs(phi) * sg) * (xi - a) - sp.Abs(sy)",
      "m = (pc + sp.Abs(phi) * sg) * (a - xi) - sp.Abs(sy)", ("sliding.combined",),
      "(52b): (a - xi) for (xi - a), the inequality reversed"),
    M("sliding.52_drop_case", "drop", SLIDING, "[(1, 1), (1, -1), (-1, 1), (-1, -1)]",
      "[(1, 1), (1, -1), (-1, 1)]", ("sliding.combined",),
      "(52): the sign case sigma_y < 0, phi < 0 dropped"),
    M("sliding.44_50_drop_case", "drop", SLIDING, "cases = [(1,), (-1,)] if case", "cases = [(1,)] if case",
      ("sliding.pure_lateral", "sliding.pure_spin"), "(44), (50): the sign case of a negative slip (spin) dropped"),
    # --- the friction solver's law and the brush model (Sect. 3.3) --------------------------------
    M("friction.lambda_sign", "sign", FRICTION, "lam_formula = ((s.T * K * f)[0] - S.mu * qz.diff(vs))",
      "lam_formula = ((s.T * K * f)[0] + S.mu * qz.diff(vs))", ("friction.sliding_law",),
      "lambda with + mu q_z'"),
    M("friction.theta_iso_swap", "swap", FRICTION, "th_iso_paper = S.k * (sp_.T * f)[0] / (S.mu * qz)",
      "th_iso_paper = S.k * (s.T * f)[0] / (S.mu * qz)", ("friction.sliding_law",),
      "isotropic theta' with s for s_perp"),
    M("friction.brush_Mz_factor", "factor", FRICTION, "Mz_lit = -mu * Fz * a * L * (1 - L) ** 3",
      "Mz_lit = -mu * Fz * a * L * (1 - L) ** 2", ("friction.brush_parabolic",), "M_z with (1 - L)^2"),
    M("friction.brush_G_sign", "sign", FRICTION, "G = 3 * L - 3 * L ** 2 + L ** 3",
      "G = 3 * L - 3 * L ** 2 - L ** 3", ("friction.brush_parabolic",), "F with - L^3"),
    # --- the lemmas of App. B --------------------------------------------------------------------
    M("lemmas.76a_printed_flip", "flip", LEMMAS,
      "return [sp.Implies(sp.And(_ge(sy, 0), _le(kap, mu * dq(xi))), _lt(qy, mu * q(xi))),",
      "return [sp.Implies(sp.And(_ge(sy, 0), _le(kap, mu * dq(xi))), _gt(qy, mu * q(xi))),", ("lemma.B1",),
      "printed (76a) of ClaimBody.paper with q_y > mu q_z (former survivor)"),
    M("lemmas.81c_copy_of_81a", "drop", LEMMAS, "sp.Implies(sp.And(_lt(sy, 0), up[0]), up[1])",
      "sp.Implies(sp.And(_ge(sy, 0), up[0]), up[1])", ("lemma.B2", "lemma.B2.hypotheses"),
      "case (81c) of the printed case table replaced by a copy of (81a) (former survivor)"),
    M("lemmas.81c_steps_copy_of_81a", "drop", LEMMAS, '("81c", -1, "upper")', '("81a", 1, "upper")',
      ("lemma.B2",), "case (81c) of the table of steps (82), (83) replaced by a copy of (81a)"),
    M("lemmas.B7_ic_premise", "factor", LEMMAS,
      "def _lemma_b7_ic(ic_scale=1):", "def _lemma_b7_ic(ic_scale=sp.Rational(9, 10)):",
      ("lemma.B7.ic",), "the IC of the erratum scaled by 9/10: q_y(xi, s) < mu q_z, the premise of (87a) false "
      "(former survivor)"),
    M("lemmas.76_drop_case", "drop", LEMMAS, ', ("76d", -1, "upper", "minus slope")]', "]", ("lemma.B1",),
      "case (76d) dropped from the table of steps (77)-(80) (former survivor)"),
    M("lemmas.76b_bound_flip", "flip", LEMMAS, '("76b", 1, "lower", "minus slope")',
      '("76b", 1, "upper", "minus slope")', ("lemma.B1",), "(76b) with the upper bound"),
    M("lemmas.76_condition_sign", "sign", LEMMAS, 'return mu * dq(xi) - kappa if which == "slope"',
      'return kappa - mu * dq(xi) if which == "slope"', ("lemma.B1",), "(76a), (76c): condition reversed"),
    M("lemmas.gap_flip", "flip", LEMMAS, 'return mu * q(X) - qy if bound == "upper"',
      'return qy - mu * q(X) if bound == "upper"', ("lemma.B1", "lemma.B2"), "upper bound gap reversed"),
    M("lemmas.81a_printed_flip", "flip", LEMMAS, "return [sp.Implies(sp.And(_ge(sy, 0), up[0]), up[1]),",
      "return [sp.Implies(sp.And(_ge(sy, 0), up[0]), _lt(qyd, mu * q(xi + ds))),", ("lemma.B2",),
      "printed (81a) of ClaimBody.paper with q_y < mu q_z after delta_s (former survivor)"),
    M("lemmas.76c_printed_sign", "sign", LEMMAS,
      "sp.Implies(sp.And(_lt(sy, 0), _le(kap, mu * dq(xi))), _gt(qy, -mu * q(xi)))",
      "sp.Implies(sp.And(_lt(sy, 0), _le(kap, mu * dq(xi))), _gt(qy, mu * q(xi)))", ("lemma.B1",),
      "printed (76c) with q_y > +mu q_z"),
    M("lemmas.81bd_printed_flip", "flip", LEMMAS, "lo = (_le(qy, -mu * q(xi)), _lt(qyd, -mu * q(xi + ds)))",
      "lo = (_le(qy, -mu * q(xi)), _gt(qyd, -mu * q(xi + ds)))", ("lemma.B2",),
      "printed (81b), (81d) with q_y > -mu q_z after delta_s"),
    M("lemmas.76d_printed_drop", "drop", LEMMAS,
      "            sp.Implies(sp.And(_lt(sy, 0), _ge(kap, -mu * dq(xi))), _lt(qy, mu * q(xi)))]",
      "            ]", ("lemma.B1",), "case (76d) dropped from the printed case table"),
    M("lemmas.46_transient_sign", "sign", LEMMAS, "return k * sig * Sd + k * u0(X - Sd)",
      "return k * sig * Sd + k * u0(X + Sd)", ("lemma.B1", "lemma.B2"), "(46), transient part: u_y0(xi + s)"),
]


def _copy_tree(dest: Path):
    """The package as imported from ``dest``: brushsym/ with derivations/ and numeric/ inside it
    (the mapping of pyproject.toml), without the generated build products."""
    ignore = shutil.ignore_patterns("__pycache__", "*.so", "*.o", "_build")
    shutil.copytree(ROOT / "brushsym", dest / "brushsym", ignore=ignore)
    shutil.copytree(ROOT / "derivations", dest / "brushsym" / "derivations", ignore=ignore)
    shutil.copytree(ROOT / "numeric", dest / "brushsym" / "numeric", ignore=ignore)


def _target(dest: Path, rel: str) -> Path:
    parts = Path(rel).parts
    if parts[0] == "derivations":
        return dest / "brushsym" / Path(*parts)
    return dest / rel


def applies(m: Mutation) -> str | None:
    """``None`` when ``m.old`` occurs exactly once in the checkout's file, else why not."""
    text = (ROOT / m.file).read_text()
    n = text.count(m.old)
    return None if n == 1 else f"the text to mutate occurs {n} times in {m.file}"


_RUNNER = r"""
import json, sys
sys.path.insert(0, sys.argv[1])
import brushsym
if not brushsym.__file__.startswith(sys.argv[1]):
    print("IMPORTED-FROM-ELSEWHERE " + brushsym.__file__); sys.exit(3)
from brushsym.cli import main
sys.exit(main(["verify", "--quiet", "--json", sys.argv[2], "--only"] + sys.argv[3:]))
"""


def run_one(m: Mutation, timeout: float, python: str) -> dict:
    t0 = time.perf_counter()
    why = applies(m)
    if why:
        return {"id": m.id, "outcome": "error", "detail": why, "seconds": 0.0}
    with tempfile.TemporaryDirectory(prefix="brushsym-mut-") as tmp:
        tmp = Path(tmp)
        _copy_tree(tmp)
        f = _target(tmp, m.file)
        f.write_text(f.read_text().replace(m.old, m.new, 1))
        env = {k: v for k, v in os.environ.items() if k not in ("BRUSHSYM_CACHE_DIR", "PYTHONPATH")}
        out = tmp / "result.json"
        try:
            p = subprocess.run([python, "-c", _RUNNER, str(tmp), str(out), *m.claims], env=env, cwd=tmp,
                               capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return {"id": m.id, "outcome": "error", "detail": f"time limit {timeout:.0f} s",
                    "seconds": time.perf_counter() - t0}
        failed = []
        if out.exists():
            data = json.loads(out.read_text())
            failed = [c["id"] for c in data["claims"] if not c["ok"]]
        if p.returncode == 0:
            outcome, detail = "survived", "every claim passes"
        elif p.returncode == 1:
            outcome, detail = "killed", "failed: " + ", ".join(failed)
        else:
            outcome = "error"
            detail = f"exit {p.returncode}: " + (p.stderr.strip().splitlines() or p.stdout.strip().splitlines()
                                                  or [""])[-1][:200]
        return {"id": m.id, "outcome": outcome, "detail": detail, "seconds": time.perf_counter() - t0}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-j", "--jobs", type=int, default=2, help="mutations run at the same time (default 2)")
    ap.add_argument("--only", nargs="+", metavar="PATTERN", help="mutation ids (glob patterns)")
    ap.add_argument("--sample", type=int, default=None, help="run only this many mutations (seeded choice)")
    ap.add_argument("--seed", type=int, default=20220102, help="seed of the order (and of --sample)")
    ap.add_argument("--timeout", type=float, default=1800.0, help="time limit per mutation (s)")
    ap.add_argument("--list", action="store_true", help="list the mutations and whether they apply")
    ap.add_argument("--json", metavar="FILE", help="also write the results as JSON")
    args = ap.parse_args(argv)
    if args.jobs < 1:
        ap.error("-j must be at least 1")
    muts = [m for m in MUTATIONS if not args.only or any(fnmatch.fnmatchcase(m.id, p) for p in args.only)]
    if not muts:
        ap.error(f"no mutation matches {args.only}")
    if args.list:
        for m in muts:
            print(f"{m.id:32s} {m.kind:6s} {m.file:32s} {applies(m) or 'applies'}  [{', '.join(m.claims)}]  {m.note}")
        print(f"{len(muts)} mutations")
        return 0
    rng = random.Random(args.seed)
    order = list(muts)
    rng.shuffle(order)
    if args.sample is not None:
        order = order[:max(0, args.sample)]
    t0 = time.perf_counter()
    results = []
    with cf.ThreadPoolExecutor(max_workers=args.jobs) as ex:
        futs = {ex.submit(run_one, m, args.timeout, sys.executable): m for m in order}
        for fut in cf.as_completed(futs):
            r = fut.result()
            results.append(r)
            print(f"{r['outcome']:8s} {r['id']:32s} {r['seconds']:7.1f} s  {r['detail']}", flush=True)
    wall = time.perf_counter() - t0
    by = {m.id: m for m in MUTATIONS}
    killed = [r for r in results if r["outcome"] == "killed"]
    surv = [r for r in results if r["outcome"] == "survived"]
    err = [r for r in results if r["outcome"] == "error"]
    counted = len(killed) + len(surv)
    print()
    print(f"mutation score: {len(killed)}/{counted} killed"
          + (f" ({100 * len(killed) / counted:.1f} %)" if counted else "")
          + f", {len(surv)} survived, {len(err)} errors (not counted); {len(results)} mutations, "
            f"{wall:.0f} s wall time with -j {args.jobs}")
    for r in sorted(surv, key=lambda r: r["id"]):
        m = by[r["id"]]
        print(f"SURVIVOR {m.id} ({m.kind}, {m.file}): {m.note}; ran {', '.join(m.claims)}")
    for r in sorted(err, key=lambda r: r["id"]):
        print(f"ERROR {r['id']}: {r['detail']}")
    if args.json:
        Path(args.json).write_text(json.dumps({"results": results, "wall_seconds": wall}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
