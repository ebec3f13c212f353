#!/usr/bin/env python3
"""test_layers.py SRC OBJDIR - the layer checker (.ci/layers.py) passes on
the tree as it is and fails on planted upward edges: an include, a call of
an upper layer's function, and an internal call of the public API."""
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
CHECKER = os.path.join(HERE, "..", "..", ".ci", "layers.py")


def run(*args):
    r = subprocess.run([sys.executable, CHECKER] + list(args),
                       capture_output=True, text=True)
    return r.returncode, r.stdout


def expect(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    return 0 if ok else 1


def planted_include(src, tmp):
    copy = os.path.join(tmp, "src")
    shutil.copytree(src, copy)
    target = os.path.join(copy, "geom", "normalize.c")
    with open(target, "a") as f:
        f.write('\n#include "pipeline/pipeline.h"\n')
    rc, out = run(copy)
    return expect(rc == 1 and "normalize.c (geom) includes pipeline/"
                  "pipeline.h (pipeline): upward" in out,
                  "a planted upward include is refused")


def compile_obj(tmp, layer, name, code):
    folder = os.path.join(tmp, "obj", layer)
    os.makedirs(folder, exist_ok=True)
    os.makedirs(os.path.join(tmp, "fake", layer), exist_ok=True)
    source = os.path.join(tmp, "fake", layer, name + ".c")
    with open(source, "w") as f:
        f.write(code)
    subprocess.run(["cc", "-c", source, "-o",
                    os.path.join(folder, name + ".c.o")], check=True)


def planted_calls(tmp):
    compile_obj(tmp, "pipeline", "up", "int tfti_up(void) { return 1; }\n")
    compile_obj(tmp, "geom", "low",
                "int tfti_up(void);\nint tft_solve(void *);\n"
                "int tfti_low(void) { return tfti_up() + tft_solve(0); }\n")
    rc, out = run(os.path.join(tmp, "fake"), os.path.join(tmp, "obj"))
    bad = expect(rc == 1 and "uses tfti_up of pipeline: upward" in out,
                 "a planted call of an upper layer is refused")
    return bad + expect("calls the public tft_solve" in out,
                        "a planted call of the public API is refused")


def main(src, objdir):
    rc, out = run(src, objdir)
    bad = expect(rc == 0, "the tree as it is: " + out.strip().splitlines()[-1])
    with tempfile.TemporaryDirectory() as tmp:
        bad += planted_include(src, tmp)
        bad += planted_calls(tmp)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:3]))
