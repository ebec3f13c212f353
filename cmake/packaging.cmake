# Packages made by CPack from the install components of the top-level
# CMakeLists.txt:
#   runtime  libtrifocal.so.<release> and the SONAME link  -> libtrifocal1
#   dev      header, libtrifocal.so, libtrifocal.a, trifocal.pc, the CMake
#            package files                                 -> libtrifocal-dev
#   cli      the tft program                               -> trifocal-tools
# `cpack -G DEB` gives one .deb per component and needs a build configured
# with -DCMAKE_INSTALL_PREFIX=/usr (Debian's multiarch libdir, no rpath;
# .ci/debs.sh); `cpack -G TGZ` gives one relocatable .tar.gz of all three
# from any build (pkg-config's rpath and tft's $ORIGIN rpath then point
# into the unpacked tree).
set(CPACK_PACKAGE_NAME trifocal)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
# No CPACK_PACKAGE_DESCRIPTION_SUMMARY: CPackDeb would put it above each
# package's own synopsis (the first line of its description).
set(TFT_PACKAGE_CONTACT "libtrifocal developers <trifocal@invalid>" CACHE STRING
    "Maintainer field of the Debian packages")
set(CPACK_PACKAGE_CONTACT "${TFT_PACKAGE_CONTACT}")
set(CPACK_SYSTEM_NAME "${CMAKE_SYSTEM_NAME}-${CMAKE_SYSTEM_PROCESSOR}")
set(CPACK_GENERATOR TGZ)
set(CPACK_SOURCE_GENERATOR "")
set(CPACK_STRIP_FILES ON)
set(CPACK_COMPONENTS_ALL runtime dev cli)
set(CPACK_ARCHIVE_COMPONENT_INSTALL OFF) # one tarball holds everything

# ---- Debian ------------------------------------------------------------------
# Package names follow the SONAME (Debian Policy 8.1): libtrifocal.so.1 is in
# libtrifocal1; the -dev package pins the runtime of its own version.
set(TFT_DEB_RUNTIME libtrifocal${TFT_ABI_VERSION})
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_DEBIAN_PACKAGE_SECTION libs)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# dpkg-shlibdeps gives the library's own dependencies (libc6, liblapacke,
# libopenblas0-*) from its NEEDED entries.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME ${TFT_DEB_RUNTIME})
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION
"trifocal tensor from points and lines in three views - shared library
libtrifocal computes the trifocal tensor, epipoles, fundamental matrices,
cameras and a projective reconstruction from point and line
correspondences in three uncalibrated images (R. Hartley, IJCV 1997),
with Levenberg-Marquardt refinement and RANSAC.

This package contains the shared library.")
# DEBIAN/shlibs ("libtrifocal 1 libtrifocal1 (>= 1.0.0)") and the ldconfig
# trigger (cmake/debian/triggers); later 1.x releases keep the ABI (docs/ABI.md), hence >=.
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON) # only the runtime holds an ELF library
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS_POLICY ">=")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_EXTRA
    "${CMAKE_CURRENT_LIST_DIR}/debian/triggers")

set(CPACK_DEBIAN_DEV_PACKAGE_NAME libtrifocal-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
# The .pc file names lapacke and openblas (Requires.private) and
# trifocalConfig.cmake looks both up with pkg-config.
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
    "${TFT_DEB_RUNTIME} (= ${PROJECT_VERSION}), liblapacke-dev, libopenblas-dev, pkgconf | pkg-config")
set(CPACK_DEBIAN_DEV_DESCRIPTION
"trifocal tensor from points and lines in three views - development files
libtrifocal computes the trifocal tensor, epipoles, fundamental matrices,
cameras and a projective reconstruction from point and line
correspondences in three uncalibrated images (R. Hartley, IJCV 1997).

This package contains the header, the static library, the pkg-config
file and the CMake package (find_package(trifocal)).")

set(CPACK_DEBIAN_CLI_PACKAGE_NAME trifocal-tools)
set(CPACK_DEBIAN_CLI_PACKAGE_SECTION science)
# dpkg-shlibdeps finds libtrifocal.so.1 in the build tree (src/, where the
# target is built) but knows no package of it: named here.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS "${PROJECT_BINARY_DIR}/src")
set(CPACK_DEBIAN_CLI_PACKAGE_DEPENDS "${TFT_DEB_RUNTIME} (>= ${PROJECT_VERSION})")
set(CPACK_DEBIAN_CLI_DESCRIPTION
"trifocal tensor from points and lines in three views - the tft program
tft solves correspondence files (points and line segments in three
views) and prints the tensor, cameras, epipoles, structure and residuals
as JSON; `tft demo` solves a synthetic scene.")

# DEB needs the /usr configuration; say so instead of packing /usr/local.
set(CPACK_PROJECT_CONFIG_FILE "${CMAKE_CURRENT_BINARY_DIR}/CPackProjectConfig.cmake")
file(WRITE "${CPACK_PROJECT_CONFIG_FILE}"
"if(CPACK_GENERATOR STREQUAL \"DEB\" AND NOT \"${CMAKE_INSTALL_PREFIX}\" STREQUAL \"/usr\")
  message(FATAL_ERROR \"Debian packages: configure with -DCMAKE_INSTALL_PREFIX=/usr (this build has ${CMAKE_INSTALL_PREFIX})\")
endif()
")

include(CPack)
cpack_add_component(runtime DISPLAY_NAME "Shared library")
cpack_add_component(dev DISPLAY_NAME "Development files" DEPENDS runtime)
cpack_add_component(cli DISPLAY_NAME "tft program" DEPENDS runtime)
