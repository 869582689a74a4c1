"""The README's main command works end to end (set-up, verify, codegen check, docs)."""

import json
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import HANG_TIMEOUT, SHORT_TIMEOUT

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.slow
def test_main_job_verifies_checks_code_and_builds_the_docs():
    proc = subprocess.run([sys.executable, str(ROOT / "tasks.py"), "main"], cwd=ROOT,
                          capture_output=True, text=True, timeout=HANG_TIMEOUT)
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-4000:]
    index = ROOT / "docs" / "_build" / "html" / "index.html"
    assert f"Open {index}" in proc.stdout and index.is_file()
    report = json.loads((ROOT / "build" / "verify.json").read_text())
    assert report["failed"] == 0 and report["passed"] == len(report["claims"]) > 0


def test_tasks_without_a_command_prints_its_usage():
    proc = subprocess.run([sys.executable, str(ROOT / "tasks.py")], cwd=ROOT,
                          capture_output=True, text=True, timeout=SHORT_TIMEOUT)
    assert proc.returncode != 0 and "python3 tasks.py test" in proc.stderr
