# Benchmarks (not ctest tests): bench_linear times the linear pipeline and
# reports its memory; run_bench.sh BUILD_DIR runs it against the numpy
# reference (numpy_pipeline.py, bench_numpy.py).
add_executable(bench_linear bench_linear.c)
target_compile_options(bench_linear PRIVATE ${TFT_WARN})
set_target_properties(bench_linear PROPERTIES C_STANDARD 99
  C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(bench_linear PRIVATE trifocal_internal tftsynth m)
