# Concurrent handles: tft_threads solves (plain and robust) and refines
# different scenes from several threads at once and compares every result
# bit for bit with the single-threaded run. CI also runs it under
# ThreadSanitizer (-DTFT_TSAN=ON).
find_package(Threads REQUIRED)
add_executable(tft_threads threads.c)
target_compile_options(tft_threads PRIVATE ${TFT_WARN})
target_compile_definitions(tft_threads PRIVATE _XOPEN_SOURCE=700)
target_link_libraries(tft_threads PRIVATE trifocal tftsynth Threads::Threads m)
add_test(NAME threads COMMAND tft_threads 4 3)
math(EXPR TFT_THREADS_TIMEOUT "600 * ${TFT_TEST_TIMEOUT_FACTOR}")
set_tests_properties(threads PROPERTIES TIMEOUT ${TFT_THREADS_TIMEOUT}
  ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
