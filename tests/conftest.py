"""Fixtures of the documentation tests: the docs are built once per session
(``sphinx-build -W``, in a subprocess, into a temporary folder) and the build
is shared by ``test_docs.py`` and ``test_docs_browser.py``."""

from __future__ import annotations

import dataclasses
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"


@dataclasses.dataclass
class DocsBuild:
    srcdir: Path
    outdir: Path
    seconds: float
    output: str


def sphinx_build(srcdir, outdir, *extra, timeout=1800):
    """Run ``sphinx-build -W --keep-going -b html`` in a subprocess."""
    cmd = [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-b", "html", *extra,
           str(srcdir), str(outdir)]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, timeout=timeout)
    return proc, time.perf_counter() - t0


@pytest.fixture(scope="session")
def docs_build(tmp_path_factory) -> DocsBuild:
    """The documentation of this checkout, built once per session."""
    outdir = tmp_path_factory.mktemp("docs") / "html"
    proc, seconds = sphinx_build(DOCS, outdir)
    output = proc.stdout + proc.stderr
    if proc.returncode != 0:
        pytest.fail(f"sphinx-build -W failed (exit {proc.returncode}) after {seconds:.0f} s:\n"
                    f"{proc.stderr[-8000:]}\n--- stdout (end) ---\n{proc.stdout[-3000:]}",
                    pytrace=False)
    return DocsBuild(DOCS, outdir, seconds, output)
