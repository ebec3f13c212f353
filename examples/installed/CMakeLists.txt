# Builds examples/minimal.c against an installed libtrifocal, to prove that
# find_package(trifocal) works:
#   cmake -S examples/installed -B build-installed -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build-installed && build-installed/minimal
cmake_minimum_required(VERSION 3.16)
project(trifocal_installed_example LANGUAGES C)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)

find_package(trifocal REQUIRED)
message(STATUS "Found trifocal ${trifocal_VERSION} in ${trifocal_DIR}")

add_executable(minimal ../minimal.c)
target_link_libraries(minimal trifocal::trifocal)

enable_testing()
add_test(NAME minimal COMMAND minimal)
