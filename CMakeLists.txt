cmake_minimum_required(VERSION 3.16)

# The version is written once, in include/trifocal.h; the ABI major (the
# SONAME) is kept apart from the release number (docs/ABI.md).
file(STRINGS include/trifocal.h TFT_VERSION_LINES
     REGEX "^#define TFT_(VERSION_(MAJOR|MINOR|PATCH)|ABI_VERSION) [0-9]+$")
foreach(line ${TFT_VERSION_LINES})
  string(REGEX MATCH "TFT_([A-Z_]+) ([0-9]+)" _ "${line}")
  set(TFT_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
endforeach()
project(trifocal
  VERSION ${TFT_VERSION_MAJOR}.${TFT_VERSION_MINOR}.${TFT_VERSION_PATCH}
  LANGUAGES C)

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
option(TFT_MINIMAL "Build the minimal core: the linear pipeline, the LM and caller memory (src/minimal.txt)" OFF)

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
# tests 20 to 30 times slower) they are multiplied by this factor, and
# under the sanitizers (a Debug build with ASan + UBSan or TSan checks:
# the unit suite took 10 minutes on a loaded 2-core machine) by 3.
if(CMAKE_CROSSCOMPILING_EMULATOR)
  set(TFT_TIMEOUT_FACTOR_DEFAULT 5)
elseif(TFT_SANITIZE OR TFT_TSAN)
  set(TFT_TIMEOUT_FACTOR_DEFAULT 3)
else()
  set(TFT_TIMEOUT_FACTOR_DEFAULT 1)
endif()
set(TFT_TEST_TIMEOUT_FACTOR ${TFT_TIMEOUT_FACTOR_DEFAULT} CACHE STRING
    "Multiplier of the ctest time limits (5 under an emulator, 3 under the sanitizers, else 1)")

enable_testing()
add_subdirectory(src)
# The CLI and the benchmarks use what the minimal core leaves out (the
# text parser, robust estimation, the six-point solver): not built there.
if(TFT_BUILD_CLI AND NOT TFT_MINIMAL)
  add_subdirectory(src/cli)
endif()
if(TFT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(TFT_BUILD_BENCH AND NOT TFT_MINIMAL)
  add_subdirectory(tests/bench)
endif()
if(TFT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
# The examples use what the minimal core leaves out (the free functions,
# the text parser, robust estimation, the covariances).
if(NOT TFT_MINIMAL)
  add_subdirectory(examples)
endif()

# ---- install: header, both libraries, pkg-config, CMake package ----
# Components (the Debian packages of cmake/packaging.cmake): runtime (the
# versioned library and its SONAME link), dev (everything a build against
# the library reads), cli (src/cli/CMakeLists.txt).
include(CMakePackageConfigHelpers)
install(FILES include/trifocal.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        COMPONENT dev)
install(TARGETS trifocal trifocal_static EXPORT trifocalTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
                COMPONENT runtime NAMELINK_COMPONENT dev
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT trifocalTargets NAMESPACE trifocal::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/trifocal COMPONENT dev)
configure_package_config_file(cmake/trifocalConfig.cmake.in
        ${CMAKE_CURRENT_BINARY_DIR}/trifocalConfig.cmake
        INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/trifocal)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/trifocalConfigVersion.cmake
        COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/trifocalConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/trifocalConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/trifocal COMPONENT dev)
# The .pc file finds its prefix from its own folder, so an install with
# --prefix P (decided after configuring) is found too.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(TFT_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  file(RELATIVE_PATH TFT_PC_UP "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
  string(REGEX REPLACE "/$" "" TFT_PC_UP "${TFT_PC_UP}")
  set(TFT_PC_PREFIX "\${pcfiledir}/${TFT_PC_UP}")
endif()
# A program linked by `pkg-config --libs trifocal` runs without
# LD_LIBRARY_PATH: the Libs line carries an rpath to the libdir, except for
# an install into /usr (the system's loader path; the Debian packages).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(TFT_PC_RPATH "")
else()
  set(TFT_PC_RPATH " -Wl,-rpath,\${libdir}")
endif()
configure_file(cmake/trifocal.pc.in ${CMAKE_CURRENT_BINARY_DIR}/trifocal.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/trifocal.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT dev)

# The API reference (Doxygen, docs/Doxyfile.in): `cmake --build B --target
# docs` writes B/docs/c/html; any Doxygen warning fails it. Not in the
# Python sdist's copy of the sources (no docs/ there).
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/docs/Doxyfile.in)
  set(TFT_DOCS_DIR "${CMAKE_CURRENT_BINARY_DIR}/docs/c")
  configure_file(docs/Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -E make_directory ${TFT_DOCS_DIR}
    COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
    DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile include/trifocal.h
            docs/reference.md docs/ABI.md
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "Doxygen reference of include/trifocal.h"
    VERBATIM)
endif()

# Packages (.deb set, .tar.gz) when this is the top-level project, not a
# subproject (the Python wheel's build).
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  include(cmake/packaging.cmake)
endif()
