"""Sphinx configuration of the trifocal API reference (ci/docs.sh).

The reference documents the installed package (autodoc imports it, so the
library must load). The options page is written here, at build time, from
the library's own option table: it cannot drift from the library.
"""

import os

import sphinx.util.inspect

import trifocal

project = "trifocal"
release = version = trifocal.__version__
copyright = "the libtrifocal authors"
extensions = ["sphinx.ext.autodoc", "sphinx.ext.napoleon"]
napoleon_google_docstring = True
napoleon_numpy_docstring = False
autodoc_member_order = "bysource"
autodoc_typehints = "description"
# the aliases of trifocal/_arrays.py by name, not expanded
autodoc_type_aliases = {name: "trifocal." + name for name in
                        ("ArrayInput", "FloatArray", "BoolArray")}
html_theme = "alabaster"

# Sphinx prints an alias inside Optional[...] as "TypeAliasForwardRef(name)";
# show its name, as it does for an alias on its own.
if hasattr(sphinx.util.inspect, "TypeAliasForwardRef"):
    sphinx.util.inspect.TypeAliasForwardRef.__repr__ = (  # type: ignore
        lambda self: self.name)
exclude_patterns = ["_build"]


def _options_page() -> str:
    """options.rst: one row per option of the library's table."""
    rows = []
    for info in trifocal.option_table().values():
        lo = "(" if info.min_excluded else "["
        hi = ")" if info.max == float("inf") else "]"
        if info.type == "enum":
            takes = ", ".join('``"%s"``' % v for v in info.values)
        elif info.min_or_max:
            num = "%d" if info.type == "int" else "%g"
            takes = ("%s " + num + " or " + num) % (info.type, info.min,
                                                    info.max)
        else:
            num = "%d" if info.type == "int" else "%g"
            takes = ("%s %s" + num + ", %s%s") % (
                info.type, lo, info.min,
                "inf" if info.max == float("inf") else num % info.max, hi)
        rows.append("   * - ``%s``\n     - %s\n     - ``%r``\n     - %s"
                    % (info.name, takes, info.default,
                       info.help.replace("|", "\\|")))
    head = ("Options\n=======\n\n"
            "The keyword options of :func:`trifocal.solve` and "
            ":class:`trifocal.Problem`, read from the loaded library "
            "(libtrifocal %s) by :func:`trifocal.option_table` when these "
            "pages were built. Enum options take the value names; '-' and "
            "'_' are alike in names.\n\n"
            ".. list-table::\n   :header-rows: 1\n   :widths: 20 25 15 40\n\n"
            "   * - name\n     - takes\n     - default\n     - meaning\n"
            % trifocal.library_version())
    return head + "\n".join(rows) + "\n"


_here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(_here, "options.rst"), "w") as _f:
    _f.write(_options_page())
