#!/usr/bin/env python3
"""abi.py - the ABI check of CI.

    abi.py HEADER LIBRARY ABI_FILE          compare (exit 1 on a break)
    abi.py HEADER LIBRARY ABI_FILE --write  regenerate ABI_FILE

ABI_FILE (checked in) lists every exported function with its prototype and
every enum constant with its value, as the header declares them. A function
or constant that disappears, a changed prototype or value, or a listed
function the library does not export fails the check; additions are allowed
(they are printed, and --write records them).
"""
import re
import subprocess
import sys


def declarations(header):
    text = re.sub(r"/\*.*?\*/", " ", open(header).read(), flags=re.S)
    out = {}
    for m in re.finditer(r"^TFT_API\s+([^;]*?);", text, flags=re.M | re.S):
        proto = " ".join(m.group(1).split())
        name = re.search(r"(tft_\w+)\s*\(", proto).group(1)
        out["fn " + name] = proto
    for m in re.finditer(r"\b(TFT_[A-Z0-9_]+)\s*=\s*(-?\d+)", text):
        out["const " + m.group(1)] = m.group(2)
    return out


def exported(library):
    nm = subprocess.run(["nm", "-D", "--defined-only", library],
                        capture_output=True, text=True, check=True).stdout
    return {l.split()[2].split("@")[0] for l in nm.splitlines()
            if len(l.split()) == 3 and l.split()[1] == "T"}


def main(header, library, abi_file, write=False):
    now = declarations(header)
    syms = exported(library)
    bad = [s for s in syms if not s.startswith("tft_")]
    for s in bad:
        print("exported without the tft_ prefix: " + s)
    if write:
        with open(abi_file, "w") as f:
            for k in sorted(now):
                f.write("%s|%s\n" % (k, now[k]))
        return 0
    ok = not bad
    frozen = dict(l.rstrip("\n").split("|", 1) for l in open(abi_file) if "|" in l)
    for k, v in sorted(frozen.items()):
        if k not in now:
            print("ABI break: %s disappeared" % k)
            ok = False
        elif now[k] != v:
            print("ABI break: %s changed\n  was: %s\n  now: %s" % (k, v, now[k]))
            ok = False
        if k.startswith("fn ") and k[3:] not in syms:
            print("ABI break: %s is not exported by %s" % (k[3:], library))
            ok = False
    for k in sorted(set(now) - set(frozen)):
        print("new (allowed; record it with --write): " + k)
    print("%d functions, %d constants checked: %s" % (
        sum(k.startswith("fn ") for k in frozen),
        sum(k.startswith("const ") for k in frozen), "OK" if ok else "FAILED"))
    return 0 if ok else 1


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "--write"]
    sys.exit(main(*args, write="--write" in sys.argv))
