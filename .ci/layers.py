#!/usr/bin/env python3
"""layers.py - the layer rule of src/README.md, checked.

    layers.py SRC [OBJDIR]

Layers, bottom to top: base, mem, linalg, geom, lm, pipeline, robust, api.
A file may include headers of its own layer or one below, never above; the
CLI (src/cli) includes only the public header and its own files. With
OBJDIR (the build folder of the core's objects, e.g.
build/src/CMakeFiles/trifocal_obj.dir), every object's undefined tfti_
symbols must be defined in its own layer or one below, and only api/
objects may call a public tft_ function. Exit 1 on any upward edge.
"""
import os
import re
import subprocess
import sys

LAYERS = ["base", "mem", "linalg", "geom", "lm", "pipeline", "robust", "api"]
RANK = {name: k for k, name in enumerate(LAYERS)}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def sources(src):
    """(layer, path) of every .c and .h of the core and the CLI."""
    for layer in LAYERS + ["cli"]:
        folder = os.path.join(src, layer)
        for name in sorted(os.listdir(folder)) if os.path.isdir(folder) else []:
            if name.endswith((".c", ".h")):
                yield layer, os.path.join(folder, name)


def include_errors(src):
    errors = []
    for layer, path in sources(src):
        with open(path) as f:
            text = f.read()
        for inc in INCLUDE.findall(text):
            top = inc.split("/")[0] if "/" in inc else None
            if layer == "cli":
                if top is not None or inc in ("internal.h",):
                    errors.append("%s includes %s: the CLI uses the public "
                                  "header only" % (path, inc))
                continue
            if top is None:
                if inc != "trifocal.h":
                    errors.append("%s includes %s: name the layer" %
                                  (path, inc))
            elif top not in RANK:
                errors.append("%s includes %s: not a layer" % (path, inc))
            elif RANK[top] > RANK[layer]:
                errors.append("%s (%s) includes %s (%s): upward" %
                              (path, layer, inc, top))
    return errors


def symbols(obj, defined):
    flag = "--defined-only" if defined else "--undefined-only"
    out = subprocess.run(["nm", flag, obj], capture_output=True, text=True,
                         check=True).stdout
    return {l.split()[-1] for l in out.splitlines() if l.split()
            and (not defined or l.split()[-2] in "TDBRC")}


def objects(src, objdir):
    """(layer, path) of the object of every current source (a build folder
    may still hold objects of removed files)."""
    for layer in LAYERS:
        folder = os.path.join(objdir, layer)
        for name in sorted(os.listdir(folder)) if os.path.isdir(folder) else []:
            if name.endswith(".c.o") and os.path.isfile(
                    os.path.join(src, layer, name[:-2])):
                yield layer, os.path.join(folder, name)


def symbol_errors(src, objdir):
    objs = list(objects(src, objdir))
    if not objs:
        return ["no objects under %s" % objdir]
    owner = {}
    for layer, path in objs:
        for sym in symbols(path, True):
            owner[sym] = layer
    errors = []
    for layer, path in objs:
        for sym in sorted(symbols(path, False)):
            if sym.startswith("tft_") and layer != "api":
                errors.append("%s (%s) calls the public %s" %
                              (path, layer, sym))
            elif sym in owner and RANK[owner[sym]] > RANK[layer]:
                errors.append("%s (%s) uses %s of %s: upward" %
                              (path, layer, sym, owner[sym]))
    return errors


def main(argv):
    if not argv:
        print(__doc__, file=sys.stderr)
        return 2
    errors = include_errors(argv[0])
    if len(argv) > 1:
        errors += symbol_errors(argv[0], argv[1])
    for e in errors:
        print("layers: " + e)
    print("layers: %s" % ("FAILED" if errors else "every edge goes down"))
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
