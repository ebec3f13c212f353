#!/usr/bin/env bash
# cross_packages.sh ARCH - install (idempotent, Debian multiarch) what a
# cross build for ARCH (armhf, arm64) needs: the cross compiler, qemu-user
# and ARCH's libc6-dev, libopenblas-dev (cblas.h is per architecture),
# liblapacke-dev and check. Used by cross.sh and footprint.sh.
set -euo pipefail
ARCH=${1:-}
case "$ARCH" in
  armhf) TRIPLET=arm-linux-gnueabihf ;;
  arm64) TRIPLET=aarch64-linux-gnu ;;
  *) echo "usage: .ci/cross_packages.sh armhf|arm64" >&2; exit 64 ;;
esac
cd "$(dirname "$0")/.."
PKGS="gcc-$TRIPLET qemu-user libc6-dev:$ARCH libopenblas-dev:$ARCH
      liblapacke-dev:$ARCH check:$ARCH"
sh .ci/setup # cmake, pkg-config, make, python3 (this machine's)
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
if ! dpkg --print-foreign-architectures | grep -qx "$ARCH"; then
  $SUDO dpkg --add-architecture "$ARCH"
fi
missing=""
for p in $PKGS; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" ||
    missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "installing:$missing"
  $SUDO apt-get update -qq -o DPkg::Lock::Timeout=600
  # shellcheck disable=SC2086
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq \
    -o DPkg::Lock::Timeout=600 --no-install-recommends $missing >/dev/null
  sh .ci/setup # the install may have rebuilt the locale archive (see there)
fi
