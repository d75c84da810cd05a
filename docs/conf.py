"""Sphinx configuration of dynsym's documentation site.

Sources are Markdown (MyST); the API reference comes from the numpydoc docstrings
(autodoc); the chapter notebooks are executed into the pages by myst-nb (set
``DYNSYM_DOCS_EXECUTE=off`` when they were executed already, as the test suite does:
``tests/docs/test_site.py`` builds the site with warnings as errors).
"""

import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "_ext"))
sys.path.insert(0, str(HERE.parent))

import dynsym  # noqa: E402

# the chapter notebooks are pages of the site through the link docs/notebooks -> ../notebooks
# (kept once in git; an unpacked sdist lacks the link, made here again)
if not (HERE / "notebooks").exists() and (HERE.parent / "notebooks").is_dir():
    (HERE / "notebooks").symlink_to(Path("..") / "notebooks", target_is_directory=True)

project = "dynsym"
author = "The dynsym maintainers"
copyright = "2026, The dynsym maintainers"
release = version = dynsym.__version__

extensions = [
    "myst_nb",                 # Markdown pages and executed notebooks
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinxcontrib.katex",     # math set by KaTeX, served from the site itself
    "sphinx.ext.intersphinx",
    "numpydoc",
    "dynsym_docs",             # the CLI's help, the gallery of bundled examples
]

source_suffix = {".md": "myst-nb", ".ipynb": "myst-nb"}
exclude_patterns = ["_build", "**/.ipynb_checkpoints"]
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 3

# the notebooks: executed here unless told they were executed already
nb_execution_mode = os.environ.get("DYNSYM_DOCS_EXECUTE", "cache")
nb_execution_timeout = 600
nb_execution_raise_on_error = True
nb_execution_cache_path = str(HERE / "_build" / ".jupyter_cache")

autodoc_member_order = "bysource"
autodoc_typehints = "none"         # numpydoc's Parameters sections say the types
numpydoc_show_class_members = False
numpydoc_xref_param_type = False
numpydoc_class_members_toctree = False

intersphinx_mapping = {}           # no network at build time: no inventories fetched

html_theme = "furo"
html_title = f"dynsym {version}"
# KaTeX as dynsym serve ships it (dynsym/serve/static/katex: script, style sheet, fonts), so
# the pages show their math without a network; sphinxcontrib.katex sets the math up
KATEX = str(Path(dynsym.__file__).resolve().parent / "serve" / "static" / "katex")
html_static_path = [KATEX]
katex_css_path = "katex.min.css"
suppress_warnings = ["mystnb.unknown_mime_type"]


def _shipped_katex_last(app) -> None:
    """Copy the shipped KaTeX after sphinxcontrib.katex's own (older) script, so the script
    is of the style sheet's version."""
    paths = [p for p in app.config.html_static_path if str(p) != KATEX]
    app.config.html_static_path = [*paths, KATEX]


def setup(app):
    app.connect("builder-inited", _shipped_katex_last, priority=900)
