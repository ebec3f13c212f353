# The wheel's C part (scikit-build-core runs this; see pyproject.toml): the
# repository's own CMake project builds libtrifocal and the tft program,
# and only those two are installed, inside the package:
#   trifocal/libtrifocal.so.<ABI>   found first by trifocal/_loader.py
#   trifocal/bin/tft                run by the `tft` console script
# scikit-build-core installs into the wheel's platlib, so DESTINATION
# trifocal is site-packages/trifocal.
cmake_minimum_required(VERSION 3.16)
project(trifocal_python LANGUAGES C)

# The C project: the repository root in a checkout; in an sdist, the copy
# that pyproject.toml's sdist.force-include puts in libtrifocal/.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/libtrifocal/CMakeLists.txt")
  set(TFT_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/libtrifocal")
else()
  get_filename_component(TFT_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.."
                         ABSOLUTE)
endif()
if(NOT EXISTS "${TFT_SOURCE_DIR}/include/trifocal.h")
  message(FATAL_ERROR "libtrifocal sources not found in ${TFT_SOURCE_DIR}")
endif()

# Nothing but the library and the program: no tests, benchmarks or fuzzers
# (the examples are configured by the root project, not built).
set(TFT_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(TFT_BUILD_BENCH OFF CACHE BOOL "" FORCE)
set(TFT_FUZZ OFF CACHE BOOL "" FORCE)
set(TFT_BUILD_CLI ON CACHE BOOL "" FORCE)
add_subdirectory("${TFT_SOURCE_DIR}" libtrifocal EXCLUDE_FROM_ALL)
add_custom_target(trifocal_wheel ALL DEPENDS trifocal tft)

# The library under its SONAME alone: a wheel cannot hold the symlinks of
# a versioned install, it would copy the file three times.
get_target_property(TFT_SOVERSION trifocal SOVERSION)
if(APPLE)
  set(TFT_WHEEL_LIB "libtrifocal.${TFT_SOVERSION}.dylib")
else()
  set(TFT_WHEEL_LIB "libtrifocal.so.${TFT_SOVERSION}")
endif()
install(FILES "$<TARGET_FILE:trifocal>" DESTINATION trifocal
        RENAME "${TFT_WHEEL_LIB}")

# The program finds the packaged library next to its folder.
if(APPLE)
  set_target_properties(tft PROPERTIES INSTALL_RPATH "@loader_path/..")
else()
  set_target_properties(tft PROPERTIES INSTALL_RPATH "$ORIGIN/..")
endif()
install(TARGETS tft RUNTIME DESTINATION trifocal/bin)
