# toolchain-arm64.cmake - cross-build for 64-bit ARM Linux (AArch64) with
# Debian's aarch64-linux-gnu-gcc and the arm64 builds of OpenBLAS, LAPACKE
# and Check installed by multiarch (dpkg --add-architecture arm64;
# .ci/cross.sh installs everything):
#
#   cmake -S . -B build-arm64 \
#         -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-arm64.cmake
#
# The tests run through qemu-aarch64 (Debian's qemu-user; no binfmt
# needed): CMake puts CMAKE_CROSSCOMPILING_EMULATOR before every test
# whose command is an executable target, and tests/cli/run_cli_tests.sh
# gets it as arguments. Without -L, the multiarch loader of libc6:arm64
# (/lib/ld-linux-aarch64.so.1) loads the arm64 libraries of
# /usr/lib/aarch64-linux-gnu, those the programs were linked with; with
# -L /usr/aarch64-linux-gnu (the cross compiler's own libc) tft hangs
# at start-up, printing nothing. Another emulator:
# -DCMAKE_CROSSCOMPILING_EMULATOR=program;option;...
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)

# Multiarch: the target's headers and libraries are in this machine's
# /usr (/usr/include/aarch64-linux-gnu, /usr/lib/aarch64-linux-gnu),
# where the compiler looks and CMake finds them through
# CMAKE_LIBRARY_ARCHITECTURE. Programs (pkg-config, sh, python3) are this
# machine's.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)

# pkg-config reads the target's .pc files only. CMake reads this file on
# every configure, so a re-run sees the same.
set(ENV{PKG_CONFIG_LIBDIR}
    "/usr/lib/aarch64-linux-gnu/pkgconfig:/usr/share/pkgconfig")
set(ENV{PKG_CONFIG_PATH} "")

if(NOT DEFINED CMAKE_CROSSCOMPILING_EMULATOR)
  set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64)
endif()
