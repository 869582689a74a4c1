"""SymPy's ground types are gmpy2's, as the claims were verified with, although python-flint (for
the certified references) is installed: brushsym sets ``SYMPY_GROUND_TYPES`` before SymPy is
imported and warns when SymPy was imported first with other ones."""

import os
import subprocess
import sys

import brushsym

CODE = "from sympy.external.gmpy import GROUND_TYPES; print(GROUND_TYPES)"


def _run(code):
    env = {k: v for k, v in os.environ.items() if k != "SYMPY_GROUND_TYPES"}
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=600)


def test_this_session_uses_gmpy_ground_types():
    from sympy.external.gmpy import GROUND_TYPES

    assert GROUND_TYPES == brushsym.GROUND_TYPES == "gmpy"


def test_importing_brushsym_first_sets_them_without_the_variable():
    out = _run(f"import brushsym; {CODE}")
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "gmpy" and "RuntimeWarning" not in out.stderr


def test_sympy_imported_first_with_flint_is_warned_about():
    """The check can fail: without the variable SymPy picks python-flint, and brushsym says so."""
    out = _run(f"import sympy; import brushsym; {CODE}")
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "flint"
    assert "RuntimeWarning" in out.stderr and "SYMPY_GROUND_TYPES=gmpy" in out.stderr
