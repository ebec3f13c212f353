# The Check test suite: one runner, tft_tests, registered as the ctest
# "unit". TFT_VECTORS_DIR passes through the environment; the runner makes
# a relative value absolute against the source tree (the clone).
pkg_check_modules(CHECK REQUIRED IMPORTED_TARGET check)

file(GLOB TFT_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/run_all.c
     ${CMAKE_CURRENT_SOURCE_DIR}/check_*.c
     ${CMAKE_CURRENT_SOURCE_DIR}/support/*.c)

# The minimal core (TFT_MINIMAL, src/minimal.txt) lacks what these suites
# test; run_all.c leaves them out there too, and the other suites skip
# their tests of left-out features (#ifndef TFT_MINIMAL).
set(TFT_FULL_ONLY_SUITES six_point degeneracy robust refine_robust parse
    line_points covariance covariance_api covariance_mc covariance_sum
    first_order sprt refine_start)
if(TFT_MINIMAL)
  foreach(suite ${TFT_FULL_ONLY_SUITES})
    list(REMOVE_ITEM TFT_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/check_${suite}.c)
  endforeach()
endif()

add_executable(tft_tests ${TFT_TEST_SOURCES})
target_include_directories(tft_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_options(tft_tests PRIVATE ${TFT_WARN})
target_compile_definitions(tft_tests PRIVATE _XOPEN_SOURCE=700
  TFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" $<$<BOOL:${TFT_MINIMAL}>:TFT_MINIMAL>)
target_link_libraries(tft_tests PRIVATE trifocal_internal tftsynth
  PkgConfig::CHECK m)

math(EXPR TFT_UNIT_TIMEOUT "600 * ${TFT_TEST_TIMEOUT_FACTOR}")
# Under an emulator the suite takes minutes (qemu-user: about 2.5
# CPU-minutes in light mode), so a cross build registers every suite of
# support/suites.h as a test of its own, unit_<suite> (CK_RUN_SUITE),
# which ctest -j spreads over the cores. A suite that runs no check fails.
if(CMAKE_CROSSCOMPILING_EMULATOR)
  set(TFT_UNIT_PER_SUITE_DEFAULT ON)
else()
  set(TFT_UNIT_PER_SUITE_DEFAULT OFF)
endif()
option(TFT_UNIT_PER_SUITE "One ctest test per Check suite (unit_<suite>)"
       ${TFT_UNIT_PER_SUITE_DEFAULT})
if(TFT_UNIT_PER_SUITE)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
               ${CMAKE_CURRENT_SOURCE_DIR}/support/suites.h)
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/support/suites.h TFT_SUITES
       REGEX "^Suite \\*[a-z0-9_]+_suite\\(void\\);$")
  list(TRANSFORM TFT_SUITES REPLACE "^Suite \\*([a-z0-9_]+)_suite.*" "\\1")
  foreach(suite IN LISTS TFT_SUITES)
    # Not built in the minimal core, or (tensor, cameras: the free
    # functions and the camera methods) with no test of its own there.
    if(TFT_MINIMAL AND (suite IN_LIST TFT_FULL_ONLY_SUITES OR
                        suite STREQUAL "tensor" OR suite STREQUAL "cameras"))
      continue()
    endif()
    add_test(NAME unit_${suite} COMMAND tft_tests)
    set_tests_properties(unit_${suite} PROPERTIES TIMEOUT ${TFT_UNIT_TIMEOUT}
      ENVIRONMENT "CK_RUN_SUITE=${suite}"
      FAIL_REGULAR_EXPRESSION "Checks: 0,")
  endforeach()
else()
  add_test(NAME unit COMMAND tft_tests)
  set_tests_properties(unit PROPERTIES TIMEOUT ${TFT_UNIT_TIMEOUT})
endif()

# No allocator call from a handle in a caller-owned buffer (own executable).
add_subdirectory(noheap)
if(NOT TFT_MINIMAL) # its jobs solve robustly
  add_subdirectory(threads)
endif()

# The layer rule of src/README.md over includes and object symbols, and
# the checker refusing planted upward edges.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME layers COMMAND ${Python3_EXECUTABLE}
           ${CMAKE_CURRENT_SOURCE_DIR}/layers/test_layers.py
           ${PROJECT_SOURCE_DIR}/src
           ${PROJECT_BINARY_DIR}/src/CMakeFiles/trifocal_obj.dir)
endif()
