"""Every page of the built documentation, opened in headless Chromium.

Nothing may be fetched from the network (every request is intercepted: only
``file://`` is let through, anything else is recorded, aborted and fails the
test), MathJax must finish typesetting with no error, no math may be left
unrendered and the console must stay free of errors.
"""

from __future__ import annotations

import contextlib
import shutil
from pathlib import Path

import pytest

pytestmark = [pytest.mark.browser, pytest.mark.slow]

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
# the bound of one page operation (load, typeset, inspect): it catches a hang, nothing else; the
# largest page on a loaded 2-core machine takes minutes
PAGE_TIMEOUT_MS = 1_800_000
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--no-first-run"]

#: what is checked on each page once MathJax is done
INSPECT = r"""
() => {
  const out = {};
  out.hasMathJax = !!(window.MathJax && window.MathJax.startup);
  out.mathCount = document.querySelectorAll('.math').length;
  out.containers = document.querySelectorAll('mjx-container').length;
  out.merrors = Array.from(document.querySelectorAll('mjx-merror, [data-mjx-error]'))
      .map(e => (e.getAttribute('data-mjx-error') || e.textContent).slice(0, 200));
  out.unrendered = Array.from(document.querySelectorAll('.math'))
      .filter(e => !e.querySelector('mjx-container'))
      .map(e => e.textContent.slice(0, 200));
  const skip = new Set(['SCRIPT', 'STYLE', 'PRE', 'CODE', 'TEXTAREA', 'NOSCRIPT']);
  const leftovers = [];
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    let p = n.parentElement, skipped = false;
    while (p) {
      if (skip.has(p.tagName) || p.tagName.startsWith('MJX-')) { skipped = true; break; }
      p = p.parentElement;
    }
    if (skipped) continue;
    const t = n.textContent;
    if (/\\[(\[]|\\[)\]]/.test(t)) leftovers.push(t.trim().slice(0, 200));
  }
  out.leftovers = leftovers;
  out.inputError = /Math input error|Undefined control sequence|Missing (open|close) brace/
      .test(document.body.innerText);
  return out;
}
"""


def html_pages(outdir: Path):
    skip = {"_static", "_sources", "_images", ".doctrees"}
    return sorted(p for p in outdir.rglob("*.html") if not skip & set(p.relative_to(outdir).parts))


@contextlib.contextmanager
def chromium(profile: Path):
    """Headless Debian Chromium with a fresh profile; fails (never skips) when it is missing."""
    if not Path(CHROMIUM).exists():
        pytest.fail(f"Chromium is not installed at {CHROMIUM}: the browser tests need Debian's "
                    f"chromium; install it with 'apt-get install chromium'", pytrace=False)
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:  # pragma: no cover
        pytest.fail("playwright is not installed: pip install -e '.[test]'", pytrace=False)
    with sync_playwright() as p:
        context = p.chromium.launch_persistent_context(
            str(profile), executable_path=CHROMIUM, headless=True, args=ARGS,
            viewport={"width": 1280, "height": 900})
        try:
            yield context
        finally:
            context.close()


def open_page(context, path: Path):
    """Load ``path``; return (inspection, blocked requests, console errors, page errors)."""
    blocked, console, errors = [], [], []
    page = context.new_page()
    # a large page (Appendix A) on a loaded machine, the other test workers running beside it,
    # takes well over Playwright's default 30 s to load and typeset; the bound only catches a hang
    page.set_default_timeout(PAGE_TIMEOUT_MS)
    page.set_default_navigation_timeout(PAGE_TIMEOUT_MS)

    def route(r):
        url = r.request.url
        if url.startswith("file://"):
            r.continue_()
        else:
            blocked.append(url)
            r.abort()

    page.route("**/*", route)
    page.on("console", lambda m: console.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    try:
        page.goto(path.as_uri(), wait_until="load")  # MathJax is deferred: it has run by now
        try:
            page.evaluate("() => (window.MathJax && MathJax.startup && MathJax.startup.promise) "
                          "? MathJax.startup.promise.then(() => true) : false")
        except Exception as exc:  # the promise rejected: MathJax failed
            errors.append(f"MathJax.startup.promise: {exc}")
        info = page.evaluate(INSPECT)
    finally:
        page.close()
    return info, blocked, console, errors


def test_every_page_renders_offline_without_math_errors(docs_build, tmp_path):
    pages = html_pages(docs_build.outdir)
    names = {p.name for p in pages}
    assert {"index.html", "sect4_1.html", "coverage.html", "api.html"} <= names
    problems, typeset = [], 0
    with chromium(tmp_path / "chromium-profile") as browser:
        results = [(path, open_page(browser, path)) for path in pages]
    for path, (info, blocked, console, errors) in results:
        name = path.relative_to(docs_build.outdir).as_posix()
        if blocked:
            problems.append(f"{name}: network requests attempted (blocked): {blocked[:5]}")
        if console:
            problems.append(f"{name}: console errors: {console[:5]}")
        if errors:
            problems.append(f"{name}: page errors: {errors[:5]}")
        if info["mathCount"] and not info["hasMathJax"]:
            problems.append(f"{name}: {info['mathCount']} math elements but MathJax is not loaded")
        if info["merrors"]:
            problems.append(f"{name}: MathJax errors: {info['merrors'][:5]}")
        if info["inputError"]:
            problems.append(f"{name}: 'Math input error' text on the page")
        if info["unrendered"]:
            problems.append(f"{name}: {len(info['unrendered'])} math elements not rendered, e.g. "
                            f"{info['unrendered'][:3]}")
        if info["leftovers"]:
            problems.append(f"{name}: unrendered TeX delimiters in the text: {info['leftovers'][:3]}")
        typeset += info["containers"]
    assert not problems, "\n".join(problems)
    assert typeset > 100, f"only {typeset} formulas typeset in the whole documentation"
