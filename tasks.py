#!/usr/bin/env python3
"""The two commands a newcomer needs (see README.md).

    python3 tasks.py main   set up, verify every claim, check the generated
                            code, build the documentation
    python3 tasks.py test   set up, run the whole test suite

Set-up is included and idempotent: a virtual environment in .venv with the
project installed in editable mode (reinstalled when pyproject.toml changes;
by uv, which pip installs first, or by pip where uv is not to be had),
and, for the tests, gcc and Debian's chromium (for the generated C and the
browser checks of the docs), installed with apt-get when missing.
Extra arguments after ``test`` are passed to pytest.  The tests run in
parallel on every core (pytest-xdist; ``-n 0`` or ``-p no:xdist`` runs them in
one process); the tests that build the documentation or run the main command
share one xdist group, so that the documentation is built once and the main
command updates that build; claim results, lowered kernels, figures and the C
library are computed once per run and shared by every worker
(tests/conftest.py).  ``main --builddir DIR`` writes the JSON report and the
HTML under DIR instead of build/ and docs/_build/ (the tests use it, so that
they write nothing into the checkout).
"""

import hashlib
import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent
# SymPy's ground types for every command started from here (brushsym/__init__.py explains why)
os.environ.setdefault("SYMPY_GROUND_TYPES", "gmpy")
VENV = ROOT / ".venv"
BIN = VENV / ("Scripts" if os.name == "nt" else "bin")
PY = BIN / "python"


def run(*cmd, **kw):
    print("+", " ".join(str(c) for c in cmd), flush=True)
    return subprocess.run([str(c) for c in cmd], cwd=ROOT, **kw).returncode


def apt_install(*packages):
    """Install Debian packages (as root), or say which command would."""
    if os.geteuid() != 0:
        sys.exit(f"missing system packages: run 'sudo apt-get install {' '.join(packages)}'")
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    if run("apt-get", "update", "-qq", env=env) or \
            run("apt-get", "install", "-y", "-qq", *packages, env=env):
        sys.exit(f"installing {' '.join(packages)} failed")


def pip_is_recent(minimum=(21, 3)):
    """Whether the virtual environment's pip installs a pyproject.toml project in editable
    mode (PEP 660: pip 21.3 or newer); only an older one is upgraded (a minute or two)."""
    out = subprocess.run([str(PY), "-m", "pip", "--version"], capture_output=True, text=True)
    try:
        version = tuple(int(p) for p in out.stdout.split()[1].split(".")[:2])
    except (IndexError, ValueError):
        return False
    return out.returncode == 0 and version >= minimum


def install_project():
    """Install the project in editable mode with its dependencies; 0 on success.

    pip installs uv (one wheel) and uv installs the rest: it downloads and unpacks in parallel,
    about half of pip's time on a fresh machine (benchmarks/README.md). The bytecode is compiled
    at install, as pip does. Where uv cannot be installed or fails, pip installs the project."""
    uv = BIN / ("uv.exe" if os.name == "nt" else "uv")
    if run(PY, "-m", "pip", "install", "--quiet", "uv") == 0 and uv.exists():
        if run(uv, "pip", "install", "--quiet", "--python", PY, "--compile-bytecode", "-e", ".[dev]") == 0:
            return 0
        print("uv could not install the project; pip installs it", flush=True)
    return run(PY, "-m", "pip", "install", "--quiet", "-e", ".[dev]")


def setup():
    if not PY.exists():
        if run(sys.executable, "-m", "venv", VENV):
            # Debian and Ubuntu ship venv's pip bootstrap separately
            shutil.rmtree(VENV, ignore_errors=True)
            apt_install("python3-venv")
            if run(sys.executable, "-m", "venv", VENV):
                sys.exit("could not create the virtual environment")
    stamp = VENV / ".brushsym-installed"
    digest = hashlib.sha256((ROOT / "pyproject.toml").read_bytes()).hexdigest()
    if not stamp.exists() or stamp.read_text() != digest:
        if (not pip_is_recent() and run(PY, "-m", "pip", "install", "--quiet", "--upgrade", "pip")) or \
                install_project():
            sys.exit("installing brushsym and its dependencies failed")
        stamp.write_text(digest)


def ensure_test_tools():
    """gcc (the generated C is compiled by the tests) and Debian's chromium
    (the browser checks of the documentation)."""
    missing = []
    if not shutil.which("gcc"):
        missing += ["gcc", "libc6-dev"]
    if not shutil.which("chromium"):
        missing.append("chromium")
    if missing:
        apt_install(*missing)


def main_job(args=()):
    """``main [--builddir DIR]``: the JSON report goes to ``build/verify.json`` and the HTML to
    ``docs/_build/html`` (with ``--builddir DIR``: ``DIR/verify.json`` and ``DIR/html``, an
    existing build there is updated)."""
    builddir, html = ROOT / "build", ROOT / "docs" / "_build" / "html"
    args = list(args)
    if args:
        if len(args) != 2 or args[0] != "--builddir" or not args[1]:
            sys.exit("usage: python3 tasks.py main [--builddir DIR]")
        builddir = Path(args[1]).resolve()
        html = builddir / "html"
    setup()
    builddir.mkdir(parents=True, exist_ok=True)
    steps = [
        ("verify every claim", [BIN / "brushsym", "verify", "--json", builddir / "verify.json"]),
        ("check the generated code is up to date", [BIN / "brushsym", "codegen", "--check"]),
        ("build the documentation", [BIN / "sphinx-build", "-W", "--keep-going", "-q", "-j", "auto", "-b", "html",
                                     ROOT / "docs", html]),
    ]
    for what, cmd in steps:
        print(f"== {what}", flush=True)
        if run(*cmd):
            sys.exit(f"failed: {what}")
    print(f"\nAll claims verified, generated code up to date, documentation built.\n"
          f"Open {html / 'index.html'}")


def test(args):
    setup()
    ensure_test_tools()
    if not any(a.startswith(("-n", "--numprocesses")) or a == "no:xdist" for a in args):
        args = ["-n", str(max(1, os.cpu_count() or 1)), "--dist", "loadgroup", *args]
    sys.exit(run(PY, "-m", "pytest", *args))


if __name__ == "__main__":
    if len(sys.argv) < 2 or sys.argv[1] not in ("main", "test"):
        sys.exit(__doc__)
    if sys.argv[1] == "main":
        main_job(sys.argv[2:])
    else:
        test(sys.argv[2:])
