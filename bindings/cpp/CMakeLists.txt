# C++ binding of libtrifocal: a header-only wrapper (include/trifocal.hpp),
# its tests and its example. A standalone project that uses an installed
# libtrifocal:
#
#   cmake -S bindings/cpp -B build/cpp -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build/cpp && ctest --test-dir build/cpp --output-on-failure
#   build/cpp/demo bindings/demo_scene.txt
#
# Consumers: find_package(trifocal_cpp) after `cmake --install build/cpp`,
# or add_subdirectory(bindings/cpp), then link trifocal::trifocal_cpp.
cmake_minimum_required(VERSION 3.16)
# The binding's version is the version of the C API it wraps.
project(trifocal_cpp VERSION 1.0.0 LANGUAGES CXX)

option(TRIFOCAL_CPP_BUILD_TESTS "Build the tests and the example" ON)
option(TRIFOCAL_CPP_SANITIZE "Build the tests with ASan + UBSan" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

# 1.0: the API this header wraps (any later 1.x has it too, docs/ABI.md).
find_package(trifocal 1.0 REQUIRED)
message(STATUS "Found trifocal ${trifocal_VERSION} in ${trifocal_DIR}")

include(GNUInstallDirs)

add_library(trifocal_cpp INTERFACE)
add_library(trifocal::trifocal_cpp ALIAS trifocal_cpp)
target_include_directories(trifocal_cpp INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(trifocal_cpp INTERFACE cxx_std_17)
target_link_libraries(trifocal_cpp INTERFACE trifocal::trifocal)

# ---- install: the header and a CMake package (trifocal::trifocal_cpp) ----
include(CMakePackageConfigHelpers)
install(FILES include/trifocal.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS trifocal_cpp EXPORT trifocal_cppTargets)
install(EXPORT trifocal_cppTargets NAMESPACE trifocal::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/trifocal_cpp)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/trifocal_cppConfig.cmake.in
"@PACKAGE_INIT@
include(CMakeFindDependencyMacro)
find_dependency(trifocal 1.0)
include(\"\${CMAKE_CURRENT_LIST_DIR}/trifocal_cppTargets.cmake\")
check_required_components(trifocal_cpp)
")
configure_package_config_file(
  ${CMAKE_CURRENT_BINARY_DIR}/trifocal_cppConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/trifocal_cppConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/trifocal_cpp)
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/trifocal_cppConfigVersion.cmake
  COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/trifocal_cppConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/trifocal_cppConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/trifocal_cpp)

if(NOT TRIFOCAL_CPP_BUILD_TESTS)
  return()
endif()

# ---- tests and the example ------------------------------------------------
enable_testing()
set(TRIFOCAL_CPP_DEMO_SCENE "${CMAKE_CURRENT_SOURCE_DIR}/../demo_scene.txt")

# Strict warnings: the header must stay clean under all of these.
set(TRIFOCAL_CPP_WARN -Wall -Wextra -Werror -pedantic -pedantic-errors
    -Wshadow -Wconversion -Wsign-conversion -Wold-style-cast
    -Wnon-virtual-dtor -Woverloaded-virtual -Wcast-qual -Wundef)
if(TRIFOCAL_CPP_SANITIZE)
  set(TRIFOCAL_CPP_SAN -fsanitize=address,undefined -fno-sanitize-recover=all
      -fno-omit-frame-pointer)
endif()

# Every test is built once per language standard: C++17 always, C++20 when
# the compiler has it.
set(TRIFOCAL_CPP_STANDARDS 17)
if("cxx_std_20" IN_LIST CMAKE_CXX_COMPILE_FEATURES)
  list(APPEND TRIFOCAL_CPP_STANDARDS 20)
endif()

function(trifocal_cpp_program name source std)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE trifocal::trifocal_cpp)
  set_target_properties(${name} PROPERTIES CXX_STANDARD ${std}
                        CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_compile_options(${name} PRIVATE ${TRIFOCAL_CPP_WARN} ${TRIFOCAL_CPP_SAN})
  target_link_options(${name} PRIVATE ${TRIFOCAL_CPP_SAN})
  target_compile_definitions(${name} PRIVATE
    TRIFOCAL_CPP_DEMO_SCENE="${TRIFOCAL_CPP_DEMO_SCENE}")
endfunction()

foreach(std IN LISTS TRIFOCAL_CPP_STANDARDS)
  foreach(t header results free errors oom raii robust options covariance)
    trifocal_cpp_program(test_${t}_cxx${std} tests/test_${t}.cpp ${std})
    add_test(NAME cpp_${t}_cxx${std}
             COMMAND test_${t}_cxx${std} ${TRIFOCAL_CPP_DEMO_SCENE})
  endforeach()
endforeach()

# The example: solves the bundled demo scene and prints the residuals.
trifocal_cpp_program(demo examples/demo.cpp 17)
add_test(NAME cpp_demo COMMAND demo ${TRIFOCAL_CPP_DEMO_SCENE})
set_tests_properties(cpp_demo PROPERTIES PASS_REGULAR_EXPRESSION
  "refined +points [0-9.e+-]+ px")
add_test(NAME cpp_demo_hex COMMAND demo --hex ${TRIFOCAL_CPP_DEMO_SCENE})
# exactly 27 lines of printf("%a"), nothing else
string(REPEAT "-?0x[0-9a-f.]+p[+-][0-9]+\n" 27 TRIFOCAL_CPP_HEX27)
set_tests_properties(cpp_demo_hex PROPERTIES PASS_REGULAR_EXPRESSION
  "^${TRIFOCAL_CPP_HEX27}$")
# The README's example, as the README shows it.
include(cmake/readme_example.cmake)
trifocal_cpp_readme_example(${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp)
trifocal_cpp_program(readme_example ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp 17)
add_test(NAME cpp_readme_example COMMAND readme_example)
set_tests_properties(cpp_readme_example PROPERTIES PASS_REGULAR_EXPRESSION
  "T_3\\^\\{11\\} = [0-9.-]+, P2\\[0\\]\\[3\\] = [0-9.-]+, [0-9]+ iterations, point RMS")
# A missing file: a message (and exit status 1), not a crash.
add_test(NAME cpp_demo_bad_file COMMAND demo /nonexistent/scene.txt)
set_tests_properties(cpp_demo_bad_file PROPERTIES PASS_REGULAR_EXPRESSION
  "demo: cannot read /nonexistent/scene.txt")
