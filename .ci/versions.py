#!/usr/bin/env python3
"""versions.py [BUILD] - every version number of the project equals the C
library's, which is written once, in include/trifocal.h
(TFT_VERSION_MAJOR, _MINOR, _PATCH). Exit 1 on any difference.

Read here:
  C           include/trifocal.h (the source)
  CMake       the project() version, taken from the header by the top-level
              CMakeLists.txt; with BUILD also its cache and trifocal.pc
  Python      bindings/python/pyproject.toml: a literal [project] version,
              or a dynamic one from scikit-build-core's regex provider (the
              file and regex it names are read here the same way)
  Rust        bindings/rust/Cargo.toml [workspace.package] version, every
              member crate's version (literal or version.workspace), the
              members' requirements on each other, Cargo.lock's entries
  C++         bindings/cpp/CMakeLists.txt project(... VERSION x.y.z)
  Go          go.mod carries no version (a Go module's version is its tag,
              bindings/go/vX.Y.Z); checked: the module path ends in /vN
              exactly when the major N >= 2 (semantic import versioning),
              and any string constant named *Version in the package's
              non-test files that holds a literal x.y.z equals the header's
"""
import glob
import os
import re
import sys
import tomllib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SEMVER = re.compile(r"\d+\.\d+\.\d+")


def read(rel):
    with open(os.path.join(ROOT, rel), encoding="utf-8") as f:
        return f.read()


def toml(rel):
    with open(os.path.join(ROOT, rel), "rb") as f:
        return tomllib.load(f)


def header_version():
    text = read("include/trifocal.h")
    part = [re.search(r"^#define TFT_VERSION_%s (\d+)$" % p, text, re.M)
            for p in ("MAJOR", "MINOR", "PATCH")]
    if not all(part):
        sys.exit("versions.py: include/trifocal.h lacks TFT_VERSION_MAJOR/MINOR/PATCH")
    return ".".join(m.group(1) for m in part)


def cmake_versions(build):
    cml = read("CMakeLists.txt")
    found = [("CMakeLists.txt project()",
              "from the header" if "file(STRINGS include/trifocal.h" in cml
              and "VERSION ${TFT_VERSION_MAJOR}.${TFT_VERSION_MINOR}."
                  "${TFT_VERSION_PATCH}" in cml else "not from the header")]
    if build:
        cache = open(os.path.join(build, "CMakeCache.txt")).read()
        m = re.search(r"^CMAKE_PROJECT_VERSION:\w+=(.*)$", cache, re.M)
        found.append(("CMake cache of " + build, m.group(1) if m else None))
        pc = open(os.path.join(build, "trifocal.pc")).read()
        m = re.search(r"^Version: (.*)$", pc, re.M)
        found.append(("trifocal.pc of " + build, m.group(1) if m else None))
    return found


# scikit-build-core's default pattern for its regex provider.
DEFAULT_REGEX = r"""(?i)^(__version__|VERSION)(?: ?\: ?str)? *= *(['"])v?(?P<value>.+?)\2"""


def version_providers(doc):
    """The settings of every provider of the version field: the tables
    [tool.scikit-build.metadata.version] and [tool.dynamic-metadata.version],
    or the [[tool.dynamic-metadata]] entries with field = "version"."""
    tool = doc.get("tool", {})
    found = [tool.get("scikit-build", {}).get("metadata", {}).get("version")]
    dyn = tool.get("dynamic-metadata", [])
    if isinstance(dyn, dict):
        found.append(dyn.get("version"))
    else:
        found += [d for d in dyn if d.get("field") == "version"]
    return [f for f in found if f]


def python_version():
    rel = "bindings/python/pyproject.toml"
    doc = toml(rel)
    project = doc.get("project", {})
    if "version" in project:
        return [(rel + " [project] version", project["version"])]
    for p in version_providers(doc):
        if p.get("provider", "").endswith(".regex") and "input" in p:
            src = os.path.join("bindings/python", p["input"])
            m = re.search(p.get("regex", DEFAULT_REGEX), read(src), re.M)
            return [(rel + " (regex on %s)" % src,
                     m.group("value") if m else None)]
    return [(rel + " (no version, or a provider not read here)", None)]


def rust_versions():
    ws = toml("bindings/rust/Cargo.toml")
    wsv = ws.get("workspace", {}).get("package", {}).get("version")
    found = [("bindings/rust/Cargo.toml [workspace.package]", wsv)]
    names = set()
    for path in sorted(glob.glob(os.path.join(ROOT, "bindings/rust/*/Cargo.toml"))):
        rel = os.path.relpath(path, ROOT)
        doc = toml(rel)
        pkg = doc.get("package", {})
        v = pkg.get("version")
        names.add(pkg.get("name"))
        found.append((rel, wsv if isinstance(v, dict) and v.get("workspace")
                      else v))
    for path in sorted(glob.glob(os.path.join(ROOT, "bindings/rust/*/Cargo.toml"))):
        rel = os.path.relpath(path, ROOT)
        for dep, spec in toml(rel).get("dependencies", {}).items():
            if dep in names and isinstance(spec, dict) and "version" in spec:
                found.append(("%s requires %s" % (rel, dep),
                              spec["version"].lstrip("=^~ ")))
    lock = os.path.join(ROOT, "bindings/rust/Cargo.lock")
    if os.path.exists(lock):
        for pkg in toml("bindings/rust/Cargo.lock").get("package", []):
            if pkg["name"] in names:
                found.append(("Cargo.lock " + pkg["name"], pkg["version"]))
    return found


def cpp_version():
    rel = "bindings/cpp/CMakeLists.txt"
    m = re.search(r"project\(\s*\w+\s+VERSION\s+([0-9.]+)", read(rel))
    return [(rel + " project()", m.group(1) if m else None)]


def go_versions(want):
    gomod = read("bindings/go/go.mod")
    path = re.search(r"^module\s+(\S+)", gomod, re.M).group(1)
    major = int(want.split(".")[0])
    suffix = re.search(r"/v(\d+)$", path)
    ok = (int(suffix.group(1)) == major) if suffix else major < 2
    found = [("bindings/go/go.mod module %s" % path,
              want if ok else "major %s" % (suffix.group(1) if suffix else "0/1"))]
    for f in sorted(glob.glob(os.path.join(ROOT, "bindings/go/*.go"))):
        if f.endswith("_test.go"):
            continue
        for name, value in re.findall(
                r'\b(\w*Version\w*)\s*(?:string\s*)?=\s*"([^"]*)"', open(f).read()):
            if SEMVER.fullmatch(value):
                found.append(("%s %s" % (os.path.relpath(f, ROOT), name), value))
    return found


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else None
    want = header_version()
    rows = [("include/trifocal.h", want)]
    rows += [(k, want if v == "from the header" else v)
             for k, v in cmake_versions(build)]
    rows += python_version() + rust_versions() + cpp_version() + go_versions(want)
    bad = [(k, v) for k, v in rows if v != want]
    width = max(len(k) for k, _ in rows)
    for k, v in rows:
        print("%-*s %s%s" % (width, k, v, "" if v == want else "   <- differs"))
    if bad:
        print("versions.py: %d of %d differ from include/trifocal.h (%s)"
              % (len(bad), len(rows), want), file=sys.stderr)
        sys.exit(1)
    print("versions: all %d equal %s" % (len(rows), want))


if __name__ == "__main__":
    main()
