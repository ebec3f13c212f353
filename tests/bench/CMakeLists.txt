# Benchmarks (not ctest tests; README.md says what each measures):
# run_all.sh BUILD_DIR runs them all against the baselines in one table.
# bench_linear times the linear pipeline and reports its memory;
# run_bench.sh BUILD_DIR runs it against the numpy loop reference
# (numpy_pipeline.py, bench_numpy.py).
add_executable(bench_linear bench_linear.c whole_a.c)
target_compile_options(bench_linear PRIVATE ${TFT_WARN})
set_target_properties(bench_linear PROPERTIES C_STANDARD 99
  C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(bench_linear PRIVATE trifocal_internal tftsynth m)

# bench_six_point: the six-point minimal solver vs the linear 7-point solve.
add_executable(bench_six_point bench_six_point.c)
target_compile_options(bench_six_point PRIVATE ${TFT_WARN})
set_target_properties(bench_six_point PROPERTIES C_STANDARD 99
  C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(bench_six_point PRIVATE trifocal_internal tftsynth m)

# ---- bench_refine + Ceres comparison (bench_refine*.c, ceres/) ----------
# bench_refine times tft_refine and a dense normal-equation baseline;
# --export DIR writes the start for ceres/bench_ceres, which is built only
# when Ceres Solver is found (Debian: libceres-dev).
add_executable(bench_refine bench_refine.c)
target_compile_options(bench_refine PRIVATE ${TFT_WARN})
set_target_properties(bench_refine PROPERTIES C_STANDARD 99
  C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(bench_refine PRIVATE trifocal_internal tftsynth m)
find_package(Ceres QUIET)
if(Ceres_FOUND)
  enable_language(CXX)
  add_executable(bench_ceres ceres/bench_ceres.cc)
  set_target_properties(bench_ceres PROPERTIES CXX_STANDARD 17
    CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  # TFT_WARN holds C-only flags: the C++ program gets its own.
  target_compile_options(bench_ceres PRIVATE -Wall -Wextra -Wshadow
    $<$<BOOL:${TFT_WERROR}>:-Werror>)
  target_link_libraries(bench_ceres PRIVATE Ceres::ceres)
  message(STATUS "bench_ceres: Ceres ${Ceres_VERSION} found")
else()
  message(STATUS "bench_ceres: Ceres Solver not found, not built")
endif()
# ---- end bench_refine + Ceres ---------------------------------------------

# bench_speed: the speed table through the public API (any library version).
add_executable(bench_speed bench_speed.c ../support/toutlier.c)
target_compile_options(bench_speed PRIVATE ${TFT_WARN})
target_include_directories(bench_speed PRIVATE ../support)
target_link_libraries(bench_speed PRIVATE trifocal tftsynth m)

# ---- BoofCV comparison (boofcv/) ------------------------------------------
# A Java program against BoofCV 1.1.7 from Maven Central: boofcv/run.sh builds
# it with Maven (into boofcv/target/) and runs it, and says "skipped" without
# Maven or a JDK. The target bench_boofcv only exists when both are found and
# is not part of ALL (Maven may need the network on its first build).
find_program(TFT_MVN mvn)
find_package(Java 17 QUIET COMPONENTS Development)
if(TFT_MVN AND Java_JAVAC_EXECUTABLE)
  add_custom_target(bench_boofcv
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/boofcv/run.sh --build VERBATIM)
  message(STATUS "bench_boofcv: Maven and JDK ${Java_VERSION_STRING} found (target bench_boofcv)")
else()
  message(STATUS "bench_boofcv: Maven or a JDK >= 17 not found, not built")
endif()
# ---- end BoofCV ------------------------------------------------------------

# bench_lapack_floor: the dgesvd calls of a 7-point paper-mode solve alone
# (the floor issue 12 states), and the BLAS/compiler for run_all.sh.
add_executable(bench_lapack_floor bench_lapack_floor.c)
target_compile_options(bench_lapack_floor PRIVATE ${TFT_WARN})
set_target_properties(bench_lapack_floor PROPERTIES C_STANDARD 99
  C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(bench_lapack_floor PRIVATE PkgConfig::LAPACKE
  PkgConfig::OPENBLAS)

# bench_robust: 7-point linear vs 6-point samples in tft_solve_robust.
add_executable(bench_robust bench_robust.c ../support/toutlier.c)
target_compile_options(bench_robust PRIVATE ${TFT_WARN})
target_include_directories(bench_robust PRIVATE ../support)
target_link_libraries(bench_robust PRIVATE trifocal tftsynth m)

# study_degeneracy: false rejections of random scenes, catch rates of the
# degenerate families under noise, robust samples refused (public API).
add_executable(study_degeneracy study_degeneracy.c ../support/tdegenerate.c
  ../support/tgeom.c ../support/toutlier.c)
target_compile_options(study_degeneracy PRIVATE ${TFT_WARN})
target_include_directories(study_degeneracy PRIVATE ../support)
target_link_libraries(study_degeneracy PRIVATE trifocal tftsynth m)

# bench_covariance: tft_get_covariance against the refine it follows.
add_executable(bench_covariance bench_covariance.c)
target_compile_options(bench_covariance PRIVATE ${TFT_WARN})
target_link_libraries(bench_covariance PRIVATE trifocal tftsynth m)
