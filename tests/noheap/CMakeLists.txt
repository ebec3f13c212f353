# noheap: a handle in a caller-owned buffer makes no allocator call. The
# executable interposes malloc & co., so it cannot run under ASan, which
# owns the allocator: skipped with TFT_SANITIZE.
if(TFT_SANITIZE)
  message(STATUS "noheap test skipped (TFT_SANITIZE replaces malloc)")
  return()
endif()
add_executable(tft_noheap noheap.c)
target_compile_options(tft_noheap PRIVATE ${TFT_WARN})
target_compile_definitions(tft_noheap PRIVATE _GNU_SOURCE
  $<$<BOOL:${TFT_MINIMAL}>:TFT_MINIMAL>)
target_link_libraries(tft_noheap PRIVATE trifocal_static tftsynth)
add_test(NAME noheap COMMAND tft_noheap)
math(EXPR TFT_NOHEAP_TIMEOUT "300 * ${TFT_TEST_TIMEOUT_FACTOR}")
set_tests_properties(noheap PROPERTIES TIMEOUT ${TFT_NOHEAP_TIMEOUT})
