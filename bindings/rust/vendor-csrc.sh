#!/bin/sh
# Fills trifocal-sys/csrc/ with the C sources that the feature `bundled`
# builds, from the repository's HEAD, so that a packaged trifocal-sys
# (cargo package / publish) carries them: its build script looks in csrc/
# first and only then in the repository around the crate. csrc/ is not
# committed (.gitignore); Cargo.toml's `include` puts it into the package.
#
#   sh bindings/rust/vendor-csrc.sh && (cd bindings/rust && cargo package -p trifocal-sys)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(git -C "$here" rev-parse --show-toplevel)
dest="$here/trifocal-sys/csrc"
rm -rf "$dest"
mkdir -p "$dest"
# What the top-level CMakeLists.txt configures with tests, benchmarks and
# the CLI off: examples/ is always added, its figures are not needed.
git -C "$root" archive --format=tar HEAD -- CMakeLists.txt cmake include src examples \
    ':(exclude)examples/experiments/figures' | tar -x -C "$dest"
echo "vendor-csrc: $(find "$dest" -type f | wc -l) files in $dest"
