"""The README's main command works end to end (set-up, verify, codegen check, docs)."""

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from support import HANG_TIMEOUT, SHORT_TIMEOUT

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.slow
def test_main_job_verifies_checks_code_and_builds_the_docs(docs_build, tmp_path):
    """``tasks.py main`` into a folder of its own (nothing is written into the checkout),
    updating a copy of the session's documentation build (the docs are built once per session;
    claim results, kernels and figures come from the session's cache)."""
    build = tmp_path / "build"
    shutil.copytree(docs_build.outdir, build / "html", symlinks=True)
    proc = subprocess.run([sys.executable, str(ROOT / "tasks.py"), "main", "--builddir", str(build)],
                          cwd=ROOT, capture_output=True, text=True, timeout=HANG_TIMEOUT)
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-4000:]
    index = build.resolve() / "html" / "index.html"
    assert f"Open {index}" in proc.stdout and index.is_file()
    report = json.loads((build / "verify.json").read_text())
    assert report["failed"] == 0 and report["passed"] == len(report["claims"]) > 0
    assert all(isinstance(c["cpu"], float) and c["cpu"] >= 0 for c in report["claims"])


def test_tasks_without_a_command_prints_its_usage():
    proc = subprocess.run([sys.executable, str(ROOT / "tasks.py")], cwd=ROOT,
                          capture_output=True, text=True, timeout=SHORT_TIMEOUT)
    assert proc.returncode != 0 and "python3 tasks.py test" in proc.stderr


def test_main_refuses_an_unknown_argument_before_any_work(tmp_path):
    proc = subprocess.run([sys.executable, str(ROOT / "tasks.py"), "main", "--bogus"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=SHORT_TIMEOUT)
    assert proc.returncode != 0 and "--builddir DIR" in proc.stderr
    assert not (tmp_path / "build").exists()


def test_the_c_library_is_built_once_per_session(tmp_path):
    """The session's build of the committed C sources is shared (tests/conftest.py): a later
    request copies that library (it is not compiled again)."""
    import os

    from brushsym.codegen import cbuild

    for d in "ab":
        (tmp_path / d).mkdir()
    a = cbuild.compile_library(tmp_path / "a")
    (shared,) = Path(os.environ["BRUSHSYM_TEST_SESSION_DIR"]).glob("clib-*/libbrushsym_numeric.so")
    stamp = shared.stat().st_mtime_ns
    b = cbuild.compile_library(tmp_path / "b")
    assert shared.stat().st_mtime_ns == stamp, "compiled again"
    assert a.parent == tmp_path / "a" and b.parent == tmp_path / "b"
    assert a.read_bytes() == b.read_bytes() == shared.read_bytes()
