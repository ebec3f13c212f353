# toolchain-armhf.cmake - cross-build for 32-bit ARM hard-float Linux
# (Debian armhf: ARMv7-A, Thumb-2 code by default, VFPv3-D16, the
# hard-float ABI) with Debian's arm-linux-gnueabihf-gcc and the armhf
# builds of OpenBLAS, LAPACKE and Check installed by multiarch
# (dpkg --add-architecture armhf; .ci/cross.sh installs everything):
#
#   cmake -S . -B build-armhf \
#         -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-armhf.cmake
#
# The tests run through qemu-arm (Debian's qemu-user; no binfmt needed):
# CMake puts CMAKE_CROSSCOMPILING_EMULATOR before every test whose command
# is an executable target, and tests/cli/run_cli_tests.sh gets it as
# arguments. Without -L, the multiarch loader of libc6:armhf
# (/lib/ld-linux-armhf.so.3) loads the armhf libraries of
# /usr/lib/arm-linux-gnueabihf, those the programs were linked with; with
# -L /usr/arm-linux-gnueabihf (the cross compiler's own libc) tft
# segfaults at start-up (in OpenBLAS's initialisation). Another emulator:
# -DCMAKE_CROSSCOMPILING_EMULATOR=program;option;...
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-linux-gnueabihf-gcc)

# Multiarch: the target's headers and libraries are in this machine's
# /usr (/usr/include/arm-linux-gnueabihf, /usr/lib/arm-linux-gnueabihf),
# where the compiler looks and CMake finds them through
# CMAKE_LIBRARY_ARCHITECTURE. Programs (pkg-config, sh, python3) are this
# machine's.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)

# pkg-config reads the target's .pc files only. CMake reads this file on
# every configure, so a re-run sees the same.
set(ENV{PKG_CONFIG_LIBDIR}
    "/usr/lib/arm-linux-gnueabihf/pkgconfig:/usr/share/pkgconfig")
set(ENV{PKG_CONFIG_PATH} "")

if(NOT DEFINED CMAKE_CROSSCOMPILING_EMULATOR)
  set(CMAKE_CROSSCOMPILING_EMULATOR qemu-arm)
endif()
