"""Source text of figure modules for scratch Sphinx projects (the tests of the figure directive
and of the figure registry): :data:`PNG_HELPER` defines ``_png(path)``, which writes a 4 x 4 PNG,
and imports the ``figure`` decorator; a test appends its own decorated functions."""

PNG_HELPER = '''
import struct, zlib

from brushsym.sphinx.registry import figure


def _png(path):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    raw = b"".join(b"\\x00" + bytes([255, 0, 0] * 4) for _ in range(4))
    with open(path, "wb") as f:
        f.write(b"\\x89PNG\\r\\n\\x1a\\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 4, 4, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))

'''


def conf(plots_dir, module, require_all_figures=True) -> str:
    """The ``conf.py`` of a scratch project using the brushsym extension, with the figure module
    ``module`` (a file in ``plots_dir``) and no claim required on its pages."""
    return (f"import sys\nsys.path.insert(0, {str(plots_dir)!r})\n"
            f'extensions = ["sphinx.ext.mathjax", "brushsym.sphinx.ext"]\n'
            f'brushsym_figure_modules = ["{module}"]\n'
            f"brushsym_require_all_figures = {bool(require_all_figures)}\n"
            f"brushsym_require_all_claims = False\n"
            f'exclude_patterns = ["_build"]\n')
