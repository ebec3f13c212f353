# Example programs (not installed). minimal.c is the README's example;
# examples/installed/ builds it again against an installed copy.
add_executable(minimal minimal.c)
target_compile_options(minimal PRIVATE ${TFT_WARN})
target_link_libraries(minimal PRIVATE trifocal)

add_executable(solve_file solve_file.c)
target_compile_options(solve_file PRIVATE ${TFT_WARN})
target_link_libraries(solve_file PRIVATE trifocal)

# minimal exits non-zero unless it recovers the true tensor.
add_test(NAME example_minimal COMMAND minimal)
if(TFT_VECTORS_DIR AND EXISTS "${TFT_VECTORS_DIR}/exact-7-points.txt")
  add_test(NAME example_solve_file
           COMMAND solve_file ${TFT_VECTORS_DIR}/exact-7-points.txt)
endif()

# The paper's Graphs 1-5 (examples/experiments/).
add_subdirectory(experiments)

# Real data (Oxford VGG multi-view sets), read from TFT_DATA_DIR.
add_subdirectory(realdata)

# The covariance of point transfer on real data (after realdata/, whose
# TFT_DATA_DIR it reads).
add_subdirectory(covariance)
