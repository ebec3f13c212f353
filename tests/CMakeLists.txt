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
if(TFT_MINIMAL)
  foreach(suite six_point degeneracy robust refine_robust parse line_points)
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

add_test(NAME unit COMMAND tft_tests)
set_tests_properties(unit PROPERTIES TIMEOUT 600)

# No allocator call from a handle in a caller-owned buffer (own executable).
add_subdirectory(noheap)
add_subdirectory(threads)

# The layer rule of src/README.md over includes and object symbols, and
# the checker refusing planted upward edges.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME layers COMMAND ${Python3_EXECUTABLE}
           ${CMAKE_CURRENT_SOURCE_DIR}/layers/test_layers.py
           ${PROJECT_SOURCE_DIR}/src
           ${PROJECT_BINARY_DIR}/src/CMakeFiles/trifocal_obj.dir)
endif()
