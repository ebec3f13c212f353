# tft: the command-line program, the project's only place with I/O.
add_executable(tft
  main.c args.c options.c usage.c read_file.c status.c result.c
  output.c json_out.c json_result.c ply_out.c cmd_solve.c
  demo.c demo_args.c demo_print.c demo_truth.c dump.c robust_opts.c
  json_robust.c covariance.c json_covariance.c)
target_include_directories(tft PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(tft PRIVATE ${TFT_WARN})
target_link_libraries(tft PRIVATE trifocal tftsynth m)
# Installed next to the library: find it relative to the binary, except in
# /usr (the loader's own path; the Debian package).
if(NOT CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set_target_properties(tft PROPERTIES
    INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()
install(TARGETS tft RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)

# Conformance vectors live outside the repository (../shared/vectors);
# the CLI test uses them when the folder exists and skips them otherwise.
# A cross build's tft runs through CMAKE_CROSSCOMPILING_EMULATOR.
set(TFT_VECTORS_DIR "${PROJECT_SOURCE_DIR}/../shared/vectors" CACHE PATH
    "Folder of conformance vectors (NAME.txt + NAME.expected.json)")
add_test(NAME cli
  COMMAND sh ${PROJECT_SOURCE_DIR}/tests/cli/run_cli_tests.sh
          $<TARGET_FILE:tft> "${TFT_VECTORS_DIR}"
          ${CMAKE_CROSSCOMPILING_EMULATOR})
