cmake_minimum_required(VERSION 3.16)
project(trifocal VERSION 0.1.0 LANGUAGES C)

# ABI major (SONAME) is kept apart from the release number.
set(TFT_ABI_VERSION 1)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(TFT_WERROR "Treat warnings as errors" OFF)
option(TFT_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
option(TFT_TSAN "Build with ThreadSanitizer (the thread test)" OFF)
option(TFT_BUILD_TESTS "Build the Check test suite" ON)
option(TFT_BUILD_BENCH "Build the benchmark programs" ON)
option(TFT_BUILD_CLI "Build the tft command-line program" ON)
option(TFT_FUZZ "Build the libFuzzer targets (clang; see .ci/fuzz.sh)" OFF)

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke)
pkg_check_modules(OPENBLAS REQUIRED IMPORTED_TARGET openblas)

# Large-file support for every program (CLI, tests, examples): on 32-bit
# targets (armhf) off_t, ino_t and the file calls (stat, readdir, fopen,
# fseeko ...) become their 64-bit forms; without it readdir fails with
# EOVERFLOW where a directory offset or an inode number needs more than
# 32 bits (ext4 directories read through qemu-user, XFS, NFS) and stat
# does so on a file over 2 GiB. No effect on 64-bit targets, nor on the
# core, which does no I/O and has no off_t in its API.
add_compile_definitions(_FILE_OFFSET_BITS=64)

set(TFT_WARN -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes)
if(TFT_WERROR)
  list(APPEND TFT_WARN -Werror)
endif()
if(TFT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(TFT_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# The ctest time limits (TIMEOUT) are for native runs. Under an emulator
# (a cross build's CMAKE_CROSSCOMPILING_EMULATOR: qemu-user runs the
# tests 20 to 30 times slower) they are multiplied by this factor.
if(CMAKE_CROSSCOMPILING_EMULATOR)
  set(TFT_TIMEOUT_FACTOR_DEFAULT 5)
else()
  set(TFT_TIMEOUT_FACTOR_DEFAULT 1)
endif()
set(TFT_TEST_TIMEOUT_FACTOR ${TFT_TIMEOUT_FACTOR_DEFAULT} CACHE STRING
    "Multiplier of the ctest time limits (5 under an emulator, else 1)")

enable_testing()
add_subdirectory(src)
if(TFT_BUILD_CLI)
  add_subdirectory(src/cli)
endif()
if(TFT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(TFT_BUILD_BENCH)
  add_subdirectory(tests/bench)
endif()
if(TFT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
add_subdirectory(examples)

# ---- install: header, both libraries, pkg-config, CMake package ----
include(CMakePackageConfigHelpers)
install(FILES include/trifocal.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS trifocal trifocal_static EXPORT trifocalTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT trifocalTargets NAMESPACE trifocal::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/trifocal)
configure_package_config_file(cmake/trifocalConfig.cmake.in
        ${CMAKE_CURRENT_BINARY_DIR}/trifocalConfig.cmake
        INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/trifocal)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/trifocalConfigVersion.cmake
        COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/trifocalConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/trifocalConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/trifocal)
# The .pc file finds its prefix from its own folder, so an install with
# --prefix P (decided after configuring) is found too.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(TFT_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  file(RELATIVE_PATH TFT_PC_UP "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
  string(REGEX REPLACE "/$" "" TFT_PC_UP "${TFT_PC_UP}")
  set(TFT_PC_PREFIX "\${pcfiledir}/${TFT_PC_UP}")
endif()
configure_file(cmake/trifocal.pc.in ${CMAKE_CURRENT_BINARY_DIR}/trifocal.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/trifocal.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
