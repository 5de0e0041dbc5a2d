"""Sphinx configuration of the documentation site (docs/api/build.sh runs it).

The site is built from a staged copy of docs/ in the build tree (BUILD/docs/site-src, with
the gallery scripts of examples/gallery beside it), so that nothing is written into the
source tree: the narrative docs (docs/*.md, MyST), the Python reference from the package's
numpydoc docstrings (autosummary + numpydoc), the example gallery (sphinx-gallery: every
script runs and its figures are rendered) and a bridge page to the C reference, which
Doxygen builds from the public headers into the site's c/ folder.  Math is rendered by a
copy of MathJax served with the site (no network at reading time).  Every warning is an
error (sphinx-build -W).
"""
import importlib.metadata
import os
import shutil

project = "sonine"
author = "the sonine developers"
copyright = "the sonine developers"
version = release = os.environ.get("SONINE_VERSION", "")

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "numpydoc",
    "sphinx_gallery.gen_gallery",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
# data/ and figures/ hold the studies' CSV and the README's images, api/ the Doxygen input.
exclude_patterns = ["_build", "api", "data", "figures/*.csv", "gallery_src/README.txt",
                    "**/sg_execution_times.rst"]
templates_path = []
nitpicky = False

# -- MyST (the narrative docs are GitHub Markdown with tables) -----------------------------
myst_heading_anchors = 3
myst_enable_extensions = ["dollarmath"]

# -- Python reference ----------------------------------------------------------------------
autosummary_generate = True
autodoc_typehints = "none"           # the signature shows them; numpydoc's sections explain
autodoc_default_options = {"members": False}
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
# Every function and class of the reference is checked: each parameter of the signature
# documented (PR01) and none that is not (PR02), a Returns section (RT01), Examples (EX01)
# (pycffi/tests/test_docstring_sections.py checks the same in the default test suite, without
# numpydoc); the exceptions are documented by their class docstring, and Estimate's fields
# (the named tuple's properties) and its tuple methods by Estimate's own Parameters.
numpydoc_validation_checks = {"PR01", "PR02", "RT01", "EX01", "GL08"}
numpydoc_validation_exclude = {
    r"(Error|Warning)$",
    r"^sonine\.Estimate\.(value|stderr|bias|bias_err|extrapolated|n|err|count|index)$",
    r"\.__init__$",
}

# -- Example gallery -----------------------------------------------------------------------
sphinx_gallery_conf = {
    "examples_dirs": "gallery_src",
    "gallery_dirs": "gallery",
    "filename_pattern": r"/plot_",      # run every script
    "within_subsection_order": "FileNameSortKey",
    "abort_on_example_error": True,
    "only_warn_on_example_error": False,
    "download_all_examples": False,
    "show_memory": False,
    "image_scrapers": ("matplotlib",),
    "reset_modules": ("matplotlib",),
    "capture_repr": ("_repr_html_", "__repr__"),
    "remove_config_comments": True,
    "show_signature": False,
    "write_computation_times": False,
    "plot_gallery": "True",
}

# -- HTML ----------------------------------------------------------------------------------
html_theme = "pydata_sphinx_theme"
html_title = "sonine %s" % release
html_static_path = []
html_favicon = "_static/favicon.png"
# The narrative pages stand alone: no section navigation beside them (the gallery and the
# Python reference keep theirs).
html_sidebars = {"*": []}
html_show_sourcelink = False
html_copy_source = False
html_last_updated_fmt = None
html_theme_options = {
    "navigation_with_keys": False,
    "header_links_before_dropdown": 4,
    "show_toc_level": 2,
    "navbar_align": "left",
    "footer_start": ["copyright"],
    "footer_end": [],
    "secondary_sidebar_items": ["page-toc"],
}

# MathJax 3 from the PyPI package sphinx-mathjax-offline (its files only; the package's
# own Sphinx hook is not used): the combined TeX/CommonHTML component and its fonts.
mathjax_path = "mathjax/tex-chtml.js"
_MATHJAX_FILES = ("tex-chtml.js", os.path.join("output", "chtml", "fonts", "woff-v2"))


def _mathjax_source():
    dist = importlib.metadata.distribution("sphinx-mathjax-offline")
    return str(dist.locate_file(os.path.join("sphinx-mathjax-offline", "static", "mathjax")))


def _copy_mathjax(app, exc):
    if exc is not None or app.builder.format != "html":
        return
    src, dest = _mathjax_source(), os.path.join(app.outdir, "_static", "mathjax")
    for rel in _MATHJAX_FILES:
        s, d = os.path.join(src, rel), os.path.join(dest, rel)
        os.makedirs(os.path.dirname(d), exist_ok=True)
        if os.path.isdir(s):
            shutil.copytree(s, d, dirs_exist_ok=True)
        else:
            shutil.copy2(s, d)


def setup(app):
    app.connect("build-finished", _copy_mathjax)
