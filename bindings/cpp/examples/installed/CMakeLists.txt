# Builds ../demo.cpp and the example of bindings/cpp/README.md against an
# installed C++ binding, to prove that find_package(trifocal_cpp) works
# (after `cmake --install build/cpp --prefix PREFIX`, with libtrifocal
# installed in PREFIX or elsewhere on CMAKE_PREFIX_PATH):
#   cmake -S bindings/cpp/examples/installed -B build/cpp-installed -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build/cpp-installed && build/cpp-installed/demo bindings/demo_scene.txt
#   build/cpp-installed/readme_example
cmake_minimum_required(VERSION 3.16)
project(trifocal_cpp_installed_example LANGUAGES CXX)

find_package(trifocal_cpp 1.0 REQUIRED)
message(STATUS "Found trifocal_cpp ${trifocal_cpp_VERSION} in ${trifocal_cpp_DIR}")

add_executable(demo ../demo.cpp)
target_link_libraries(demo PRIVATE trifocal::trifocal_cpp)
target_compile_definitions(demo PRIVATE
  TRIFOCAL_CPP_DEMO_SCENE="${CMAKE_CURRENT_SOURCE_DIR}/../../../demo_scene.txt")

include(../../cmake/readme_example.cmake)
trifocal_cpp_readme_example(${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp)
add_executable(readme_example ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp)
target_link_libraries(readme_example PRIVATE trifocal::trifocal_cpp)
