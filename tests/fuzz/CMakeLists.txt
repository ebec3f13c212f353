# libFuzzer targets (issue 5): configure a separate build with CC=clang and
# -DTFT_FUZZ=ON (.ci/fuzz.sh does). The core is compiled again from the same
# sources as trifocal_obj, instrumented for coverage and with ASan + UBSan;
# OpenBLAS/LAPACKE stay uninstrumented.
if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TFT_FUZZ needs clang (libFuzzer): CC=clang")
endif()

set(TFT_FUZZ_SAN -fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer -g)

get_target_property(TFT_FUZZ_CORE_SOURCES trifocal_obj SOURCES)
add_library(tft_fuzz_core STATIC ${TFT_FUZZ_CORE_SOURCES})
target_include_directories(tft_fuzz_core
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(tft_fuzz_core PRIVATE TFT_BUILDING)
target_compile_options(tft_fuzz_core PRIVATE ${TFT_WARN}
  -fsanitize=fuzzer-no-link ${TFT_FUZZ_SAN})
target_link_libraries(tft_fuzz_core PUBLIC PkgConfig::LAPACKE
  PkgConfig::OPENBLAS m)

add_library(tft_fuzz_support STATIC fuzz_alloc.c fuzz_check.c fuzz_text.c
  fuzz_decode.c)
target_compile_options(tft_fuzz_support PRIVATE ${TFT_WARN}
  -fsanitize=fuzzer-no-link ${TFT_FUZZ_SAN})
target_link_libraries(tft_fuzz_support PUBLIC tft_fuzz_core)

add_executable(fuzz_parse fuzz_parse.c)
add_executable(fuzz_api fuzz_api.c fuzz_api_input.c fuzz_api_free.c
  fuzz_api_robust.c)
foreach(t fuzz_parse fuzz_api)
  target_compile_options(${t} PRIVATE ${TFT_WARN} -fsanitize=fuzzer
    ${TFT_FUZZ_SAN})
  target_link_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${t} PRIVATE tft_fuzz_support)
endforeach()
