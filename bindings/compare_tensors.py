#!/usr/bin/env python3
"""compare_tensors.py - the cross-language bit-identity check.

    compare_tensors.py FILE...

Each FILE holds the 27 tensor entries T[9i+3j+k], one per line, either as
16 hex digits of the IEEE-754 bits (Rust, Go, Python) or in C's "%a"
notation (C++), or is the JSON printed by `tft solve` (its "tensor").
Exits non-zero unless every file holds exactly the same 27 doubles.
"""
import json
import struct
import sys


def bits(value):
    return struct.unpack("<Q", struct.pack("<d", value))[0]


def read(path):
    text = open(path).read().strip()
    if text.startswith("{"):
        return [bits(v) for v in json.loads(text)["tensor"]]
    out = []
    for line in text.split():
        if line.startswith(("0x", "-0x")) and ("p" in line or "." in line):
            out.append(bits(float.fromhex(line)))
        else:
            out.append(int(line, 16))
    return out


def main(paths):
    tensors = {p: read(p) for p in paths}
    ref_path, ref = paths[0], tensors[paths[0]]
    ok = len(ref) == 27
    for p, t in tensors.items():
        same = t == ref
        print("%-40s %s" % (p, "identical" if same else "DIFFERS"))
        ok &= same and len(t) == 27
    print("%d tensors, %s" % (len(paths), "bit-identical" if ok else "MISMATCH"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
