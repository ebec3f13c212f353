"""Checks an installed trifocal wheel from the outside (ci/wheel_check.sh).

    python wheel_smoke.py SCENE [C_CLI]

Run by the venv's interpreter, in a directory away from the repository,
without TRIFOCAL_LIBRARY: the package must load the library inside it, the
numerical libraries the repaired wheel bundles (trifocal.libs/) and no
system copy of them, solve SCENE, and its `tft` command and
``python -m trifocal`` must print the JSON of the C program (byte for byte
the output of C_CLI, the CLI built from the repository, when given).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from typing import List, Tuple

import numpy as np
import numpy.typing as npt

import trifocal

#: libraries a manylinux wheel may take from the system
SYSTEM = ("linux-vdso", "ld-linux", "libc.so", "libm.so", "libgcc_s",
          "libpthread", "libdl.so", "librt.so")


def fail(msg: str) -> None:
    print("wheel_smoke: FAIL: " + msg, file=sys.stderr)
    sys.exit(1)


def mapped_libraries() -> List[str]:
    """Shared objects mapped into this process (Linux)."""
    with open("/proc/self/maps") as f:
        paths = {line.split()[-1] for line in f if ".so" in line}
    return sorted(p for p in paths if p.startswith("/"))


def check_libraries() -> None:
    pkg = os.path.dirname(os.path.abspath(trifocal.__file__))
    site = os.path.dirname(pkg)
    lib = os.path.abspath(trifocal.library_path)
    if os.path.dirname(lib) != pkg:
        fail("library %s is not the packaged one (in %s)" % (lib, pkg))
    ours = [p for p in mapped_libraries()
            if any(k in os.path.basename(p) for k in
                   ("trifocal", "lapack", "blas", "gfortran", "quadmath"))]
    outside = [p for p in ours if not p.startswith(site + os.sep)]
    if outside:
        fail("libraries loaded from outside the wheel: %s" % outside)
    bundled = os.path.join(site, "trifocal.libs") + os.sep
    if not any(p.startswith(bundled) and "lapacke" in p for p in ours):
        fail("LAPACKE is not loaded from %s" % bundled)
    print("wheel_smoke: library %s" % lib)
    print("wheel_smoke: bundled: %s" % ", ".join(
        os.path.relpath(p, site) for p in ours))


def run(cmd: List[str]) -> str:
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode:
        fail("%s exited %d: %s" % (" ".join(cmd), r.returncode, r.stderr))
    return r.stdout


def check_cli(scene: str, c_cli: str) -> None:
    """tft (console script) and python -m trifocal print the C CLI's JSON;
    the binding gives the same tensor bit for bit."""
    tft = os.path.join(os.path.dirname(sys.executable), "tft")
    args = ["solve", "--no-refine", scene]
    out = run([tft] + args)
    if run([sys.executable, "-m", "trifocal"] + args) != out:
        fail("python -m trifocal and tft print different output")
    if c_cli and run([c_cli] + args) != out:
        fail("the wheel's tft and %s print different output" % c_cli)
    j = json.loads(out)
    r = trifocal.solve(*read_scene(scene), refine=False)
    if not np.array_equal(r.tensor.ravel(), np.array(j["tensor"])):
        fail("the binding's tensor differs from tft's")
    if r.residuals["linear"] != j["residuals"]["linear"]:
        fail("the binding's residuals differ from tft's")
    print("wheel_smoke: tft, python -m trifocal%s and the binding agree "
          "(linear rms %s)" % (", " + c_cli if c_cli else "",
                               r.residuals["linear"]))


def read_scene(path: str) -> Tuple[npt.NDArray[np.float64],
                                   npt.NDArray[np.float64]]:
    pts: List[List[float]] = []
    segs: List[List[float]] = []
    with open(path) as f:
        for raw in f:
            w = raw.split("#", 1)[0].split()
            if w:
                (pts if w[0] == "p" else segs).append([float(v)
                                                       for v in w[1:]])
    return np.array(pts).reshape(-1, 6), np.array(segs).reshape(-1, 12)


def main() -> int:
    scene = sys.argv[1]
    c_cli = sys.argv[2] if len(sys.argv) > 2 else ""
    if "TRIFOCAL_LIBRARY" in os.environ:
        fail("TRIFOCAL_LIBRARY is set")
    check_libraries()
    check_cli(scene, c_cli)
    r = trifocal.solve(*read_scene(scene))          # refined, as a user
    print("wheel_smoke: OK, trifocal %s: refined rms %s" % (
        trifocal.__version__, r.residuals["refined"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
