"""Sphinx configuration of the shiproll documentation (MyST Markdown pages, numpydoc API)."""

from __future__ import annotations

import sys
from pathlib import Path

import shiproll

sys.path.insert(0, str(Path(__file__).parent / "_ext"))

project = "shiproll"
author = "shiproll developers"
release = version = shiproll.__version__

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "numpydoc",
    "matplotlib.sphinxext.plot_directive",  # gallery figures drawn by their code at build time
    "cli_reference",  # docs/_ext: the command-line reference, written from the typer app
]
source_suffix = {".md": "markdown", ".rst": "restructuredtext"}
myst_enable_extensions = ["dollarmath"]
myst_heading_anchors = 3
exclude_patterns = ["_build"]
suppress_warnings = ["myst.xref_missing"]  # links to files of the repository (data, examples) outside the site

plot_include_source = True
plot_html_show_source_link = False
plot_html_show_formats = False
plot_formats = [("png", 110)]
plot_rcparams = {"figure.dpi": 110}

autosummary_generate = True
autodoc_default_options = {"members": True, "inherited-members": False}
numpydoc_show_class_members = False
numpydoc_validation_checks = set()

html_theme = "pydata_sphinx_theme"
html_title = f"shiproll {version}"
html_theme_options = {"navigation_depth": 2, "show_toc_level": 2}
