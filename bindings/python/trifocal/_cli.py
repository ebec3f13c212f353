"""The `tft` console command and ``python -m trifocal``: the C program.

The wheel ships the C command-line program itself (trifocal/bin/tft,
built from src/cli with the library, its rpath pointing at the packaged
copy), so the command has the same options and prints the same JSON as
the C CLI by construction; this module only finds it and hands over the
process (nothing of the ctypes binding is used).
"""

from __future__ import annotations

import os
import subprocess
import sys
from typing import List, Optional

PROGRAM = "tft.exe" if sys.platform == "win32" else "tft"


def program_path() -> str:
    """The packaged C program (it may be absent in a source checkout)."""
    return os.path.join(os.path.dirname(os.path.abspath(__file__)), "bin",
                        PROGRAM)


def main(argv: Optional[List[str]] = None) -> int:
    """Run tft with argv (default: this process's arguments): replaces the
    process where the OS allows (exit status, signals and standard streams
    are the program's own), else runs it and returns its status."""
    args = sys.argv[1:] if argv is None else argv
    exe = program_path()
    if not os.access(exe, os.X_OK):
        print("tft: the C program is not part of this installation (%s "
              "missing); install the trifocal wheel, or build src/cli "
              "(cmake --build BUILD) and run BUILD/src/cli/tft" % exe,
              file=sys.stderr)
        return 127
    if os.name == "posix":
        sys.stdout.flush()
        sys.stderr.flush()
        os.execv(exe, ["tft"] + args)
    return subprocess.call([exe] + args)
