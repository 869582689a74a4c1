"""Bad arguments of ``brushsym verify``, ``codegen`` and ``figures``: found before any work
starts, reported as ``error: ...`` with exit status 2, never a traceback; codegen writes all or
none.  No real claim, figure or kernel is computed here (they are replaced by cheap fakes where
an argument could reach them)."""

from __future__ import annotations

import os
import stat
import time
import types
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from brushsym.verification import cache, verify
from brushsym import cli, outputs
from brushsym.sphinx import figures
from brushsym.verification.checks import CheckResult, Method
from brushsym.codegen import generate
from brushsym.errors import InputError

PNG = b"\x89PNG\r\n\x1a\n"


def run(capsys, *argv):
    try:
        rc = cli.main(list(argv))
    except SystemExit as exc:  # a usage error of argparse
        rc = exc.code
    out = capsys.readouterr()
    return rc, out.out, out.err


def _fake_result(cid="fake.claim"):
    return verify.ClaimResult(cid, ("42a",), "4.1", "t", "s", False, True, "proved", "exact symbolic",
                              0.5, [CheckResult("c", Method.EXACT, True, "proved", "0", 0.1)],
                              "2026-12-16T18:00:00Z")


@pytest.fixture
def no_work(monkeypatch):
    """Every long computation the three commands could start raises: a test passing with this
    fixture shows the error came before the work."""
    def forbidden(*a, **kw):
        raise AssertionError("work started before the arguments were checked")

    monkeypatch.setattr(verify, "run_claims", forbidden)
    monkeypatch.setattr(verify, "run_claim", forbidden)
    monkeypatch.setattr(generate, "load_kernels", forbidden)
    monkeypatch.setattr(generate, "render_all", forbidden)
    monkeypatch.setattr(figures, "importlib", types.SimpleNamespace(import_module=forbidden))


# --------------------------------------------------------------------------- output paths
def test_check_file_accepts_new_and_existing_files(tmp_path):
    assert outputs.check_file(tmp_path / "new.json") == tmp_path / "new.json"
    (tmp_path / "old.json").write_text("{}")
    assert outputs.check_file(str(tmp_path / "old.json")) == tmp_path / "old.json"
    assert not (tmp_path / "new.json").exists()  # nothing created


@pytest.mark.parametrize("bad, why", [
    ("", "non-empty path"), ("   ", "non-empty path"), ("a\0b", "without NUL"),
    ("DIR", "is a file, not a folder"), ("DIR/.", "is a file, not a folder"),
    ("missing/x.json", "exists"), ("new.json/", "names a folder"), ("FILE/x.json", "lies in a folder"),
    ("x" * 5000, "examined"),
])
def test_check_file_refuses(tmp_path, bad, why):
    (tmp_path / "DIR").mkdir()
    (tmp_path / "FILE").write_text("")
    path = bad if bad in ("", "   ") else f"{tmp_path}/{bad}"
    with pytest.raises(InputError, match=why):
        outputs.check_file(path, "the report")


def test_check_file_refuses_what_cannot_be_written(tmp_path, monkeypatch):
    (tmp_path / "ro.json").write_text("")
    # os.access is the test (root may write anything, so it is what is replaced here)
    monkeypatch.setattr(outputs.os, "access", lambda p, mode: False)
    with pytest.raises(InputError, match="is writable"):
        outputs.check_file(tmp_path / "ro.json")
    with pytest.raises(InputError, match="folder of the output file is writable"):
        outputs.check_file(tmp_path / "new.json")
    with pytest.raises(InputError, match="is writable"):
        outputs.check_dir(tmp_path)


def test_check_dir(tmp_path):
    (tmp_path / "FILE").write_text("")
    assert outputs.check_dir(tmp_path) == tmp_path
    assert outputs.check_dir(tmp_path / "a" / "b") == tmp_path / "a" / "b"  # can be created
    assert not (tmp_path / "a").exists()
    for bad, why in (("", "non-empty"), (str(tmp_path / "FILE"), "is a folder"),
                     (str(tmp_path / "FILE" / "sub"), "lies in a folder"), ("x\0", "NUL")):
        with pytest.raises(InputError, match=why):
            outputs.check_dir(bad)
    with pytest.raises(InputError, match="exists"):
        outputs.check_dir(tmp_path / "a", exist=True)
    with pytest.raises(InputError, match="is a path"):
        outputs.check_dir(None)
    for bad in (tmp_path / "new" / ("x" * 300) / "deeper", tmp_path / ("x" * 300)):
        with pytest.raises(InputError, match="names of at most|examined"):
            outputs.check_dir(bad)
    with pytest.raises(InputError, match="fewer than|examined"):
        outputs.check_dir(tmp_path / "/".join(["x" * 200] * 30))
    (tmp_path / "LINK").symlink_to(tmp_path / "nowhere")
    for bad in (tmp_path / "LINK", tmp_path / "LINK" / "sub"):
        with pytest.raises(InputError, match="dangling symbolic link"):
            outputs.check_dir(bad)
    with pytest.raises(InputError, match="dangling symbolic link"):
        outputs.check_file(tmp_path / "LINK")


# --------------------------------------------------------------------------- the commands
def test_verify_json_empty_is_an_error(capsys, no_work):
    rc, out, err = run(capsys, "verify", "--json", "")
    assert rc == 2 and err.startswith("error: ") and "non-empty path" in err and out == ""


@pytest.mark.parametrize("target", ["DIR", "missing/v.json", "FILE/v.json"])
def test_verify_json_path_is_checked_before_any_claim(tmp_path, capsys, no_work, target):
    (tmp_path / "DIR").mkdir()
    (tmp_path / "FILE").write_text("")
    rc, out, err = run(capsys, "verify", "--only", "classic.steady_state", "--json", str(tmp_path / target))
    assert rc == 2 and err.startswith("error: ") and "verify --json FILE" in err
    assert "Traceback" not in err


def test_verify_names_every_pattern_that_matches_nothing(capsys, no_work):
    rc, _, err = run(capsys, "verify", "--only", "classic.steady_state", "no.such.*", "99z", "42a")
    assert rc == 2 and "'no.such.*'" in err and "'99z'" in err
    assert "classic.steady_state" not in err and "'42a'" not in err  # those match
    rc, _, err = run(capsys, "verify", "--only", "")
    assert rc == 2 and "no claim matches ''" in err


def test_verify_coverage_takes_no_selection(capsys, tmp_path):
    rc, _, err = run(capsys, "verify", "--coverage", "--json", str(tmp_path / "c.json"))
    assert rc == 2 and "--coverage" in err and not (tmp_path / "c.json").exists()


def test_verify_writes_the_json_it_checked(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(verify, "run_claims", lambda patterns, progress=None: [_fake_result()])
    rc, out, _ = run(capsys, "verify", "--only", "classic.steady_state", "--json", str(tmp_path / "v.json"))
    assert rc == 0 and '"fake.claim"' in (tmp_path / "v.json").read_text()


def test_a_refused_cache_folder_is_one_warning_line(tmp_path, capsys, monkeypatch):
    d = tmp_path / "c"
    d.mkdir()
    os.chmod(d, 0o777)
    monkeypatch.setenv(cache.ENV, str(d))
    monkeypatch.setattr(cache, "_WARNED", set())

    def claims(patterns, progress=None):
        cache.cache_dir()
        return [_fake_result()]

    monkeypatch.setattr(verify, "run_claims", claims)
    rc, _, err = run(capsys, "verify", "--only", "classic.steady_state", "--quiet")
    assert rc == 0 and err.startswith("warning: brushsym cache not used: ")
    assert "writable by its group or by others" in err and "Traceback" not in err


def test_figures_arguments_are_checked_before_any_figure(tmp_path, capsys, no_work):
    (tmp_path / "FILE").write_text("")
    rc, _, err = run(capsys, "figures", str(tmp_path / "FILE"), "--only", "figure_transient_spin")
    assert rc == 2 and "is a folder" in err
    rc, _, err = run(capsys, "figures", str(tmp_path / "out"), "--only", "figure_transient_spin",
                     "no_such_figure*", "neither")
    assert rc == 2 and "'no_such_figure*'" in err and "'neither'" in err
    assert "figure_transient_spin'" not in err and not (tmp_path / "out").exists()
    rc, _, err = run(capsys, "figures", "")
    assert rc == 2 and "non-empty path" in err


def test_figures_without_docs_is_an_input_error(tmp_path):
    with pytest.raises(InputError, match="documentation folder"):
        figures.regenerate(tmp_path / "out", docs=tmp_path / "nodocs")


def test_codegen_outdir_is_checked_before_any_work(tmp_path, capsys, no_work):
    (tmp_path / "FILE").write_text("")
    for argv, why in ((["--outdir", str(tmp_path / "FILE")], "is a folder"),
                      (["--outdir", str(tmp_path / "FILE" / "x")], "lies in a folder"),
                      (["--outdir", ""], "non-empty path"),
                      (["--check", "--outdir", str(tmp_path / "none")], "exists")):
        rc, _, err = run(capsys, "codegen", *argv)
        assert rc == 2 and err.startswith("error: ") and why in err, (argv, err)


# --------------------------------------------------------------------------- all or none
def _folder(d):
    return {p.name: p.read_bytes() for p in sorted(Path(d).iterdir())}


def test_write_files_writes_all_keeping_modes(tmp_path):
    (tmp_path / "a.py").write_bytes(b"old a")
    os.chmod(tmp_path / "a.py", 0o640)
    assert outputs.write_files({"a.py": b"new a", "b.c": b"new b"}, tmp_path) == ["a.py", "b.c"]
    assert _folder(tmp_path) == {"a.py": b"new a", "b.c": b"new b"}  # no temporaries left
    assert stat.S_IMODE(os.stat(tmp_path / "a.py").st_mode) == 0o640


def test_a_failure_while_writing_leaves_the_old_files(tmp_path):
    old = {"a.py": b"old a", "b.h": b"old b", "c.c": b"old c"}
    for n, b in old.items():
        (tmp_path / n).write_bytes(b)
    with pytest.raises(TypeError):  # the third file cannot be written
        outputs.write_files({"a.py": b"new a", "b.h": b"new b", "c.c": object()}, tmp_path)
    assert _folder(tmp_path) == old


def test_a_failure_while_renaming_puts_the_old_files_back(tmp_path, monkeypatch):
    old = {"a.py": b"old a", "b.h": b"old b"}
    for n, b in old.items():
        (tmp_path / n).write_bytes(b)
    real, calls = os.replace, []

    def failing(src, dst):
        calls.append(dst)
        if len(calls) == 3:  # a.py and b.h renamed, then the new c.c fails
            raise OSError(28, "No space left on device")
        return real(src, dst)

    monkeypatch.setattr(outputs.os, "replace", failing)
    with pytest.raises(OSError, match="No space"):
        outputs.write_files({"a.py": b"new a", "b.h": b"new b", "c.c": b"new c"}, tmp_path)
    monkeypatch.setattr(outputs.os, "replace", real)
    assert _folder(tmp_path) == old  # a.py and b.h restored, c.c (new) removed


def test_codegen_write_is_all_or_none(tmp_path, monkeypatch):
    generate.write({"x.py": "x = 1\n", "y.h": "/* y */\n"}, tmp_path)
    before = _folder(tmp_path)
    real, n = os.replace, []

    def failing(src, dst):
        n.append(1)
        if len(n) == 2:
            raise OSError(5, "Input/output error")
        return real(src, dst)

    monkeypatch.setattr(outputs.os, "replace", failing)
    with pytest.raises(OSError):
        generate.write({"x.py": "x = 2\n", "y.h": "/* y2 */\n"}, tmp_path)
    assert _folder(tmp_path) == before
    monkeypatch.setattr(outputs.os, "replace", real)
    assert generate.write({"x.py": "x = 2\n", "y.h": "/* y */\n"}, tmp_path) == ["x.py"]
    assert _folder(tmp_path) == {"x.py": b"x = 2\n", "y.h": b"/* y */\n"}


# --------------------------------------------------------------------------- property test
#: path pieces a user (or a script) might pass; every path is built under the test's folder
PIECES = st.sampled_from(["", ".", "a", "FILE", "DIR", "x.json", "/", "//", "\0", "é", " ", "-",
                          "--help", "*", "x" * 300, "LINK", "new/deeper"])
HOSTILE_TEXT = st.text(st.characters(blacklist_categories=("Cs",)), max_size=12)


def _paths(root):
    rel = st.lists(PIECES, min_size=0, max_size=4).map("/".join)
    return st.one_of(rel.map(lambda r: f"{root}/{r}"), st.sampled_from(["", " ", "\0", "-"]))


def _fakes(monkeypatch):
    """Cheap stand-ins for the work of the commands (no claim, figure or kernel computed)."""
    monkeypatch.setattr(verify, "run_claims", lambda patterns, progress=None: [_fake_result()])

    def fig(path):
        Path(path).write_bytes(PNG)
        return "validated"

    monkeypatch.setattr(figures, "figure_names", lambda docs=None: [("fake.fig", "fake", "fig", "p.rst")])
    monkeypatch.setattr(figures, "importlib",
                        types.SimpleNamespace(import_module=lambda name: types.SimpleNamespace(fig=fig)))
    monkeypatch.setattr(generate, "load_kernels", lambda *a, **kw: [])
    monkeypatch.setattr(generate, "unverified", lambda kernels: [])
    monkeypatch.setattr(generate, "render_all", lambda kernels=None: {"fake.py": "x = 1\n"})
    monkeypatch.setattr(generate, "compare", lambda files, outdir: [])


def _argvs(root):
    paths = _paths(root)
    pats = st.lists(st.one_of(HOSTILE_TEXT, st.sampled_from(["*", "42a", "(42)", "fake.fig", "[", "no.such"])),
                    min_size=1, max_size=3)
    verify_argv = st.tuples(st.just(["verify"]),
                            st.one_of(st.just([]), pats.map(lambda p: ["--only", *p])),
                            st.one_of(st.just([]), paths.map(lambda p: ["--json", p])),
                            st.sampled_from([[], ["--quiet"], ["--coverage"]]))
    codegen_argv = st.tuples(st.just(["codegen"]), st.sampled_from([[], ["--check"]]),
                             paths.map(lambda p: ["--outdir", p]))
    figures_argv = st.tuples(st.just(["figures"]), paths.map(lambda p: [p]),
                             st.one_of(st.just([]), pats.map(lambda p: ["--only", *p])),
                             st.just(["--quiet"]))
    extra = st.sampled_from([[], [], ["--bogus"], ["--json"], ["--only"]])
    return st.tuples(st.one_of(verify_argv, codegen_argv, figures_argv), extra).map(
        lambda t: [a for part in t[0] for a in part] + t[1])


@pytest.fixture
def playground(tmp_path):
    (tmp_path / "FILE").write_text("")
    (tmp_path / "DIR").mkdir()
    (tmp_path / "LINK").symlink_to(tmp_path / "nowhere")
    return tmp_path


def test_hostile_arguments_exit_2_or_succeed(playground, monkeypatch, capsys):
    _fakes(monkeypatch)
    monkeypatch.setenv(cache.ENV, "")  # no cache folder: nothing written outside the playground
    monkeypatch.chdir(playground)  # relative paths ("-", say) land there too
    root = str(playground)

    @settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck))
    @given(argv=_argvs(root))
    def check(argv):
        t0 = time.perf_counter()
        try:
            rc = cli.main(argv)
        except SystemExit as exc:  # argparse: usage error (2) or --help (0)
            rc = exc.code
        out = capsys.readouterr()
        assert rc in (0, 2), (argv, rc, out.err)
        if rc == 2:
            assert "error: " in out.err and "Traceback" not in out.err, (argv, out.err)
        # a bound that only catches a hang (each call is milliseconds idle)
        assert time.perf_counter() - t0 < 300, argv

    check()
