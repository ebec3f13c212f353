# weighting: the study of equation weightings and epipole methods behind
# the library's default (README "Choice of the linear method"). Uses the
# library's internals (the re-weighting variant, the algebraic error).
add_executable(weighting weighting.c methods.c trial.c stats.c report.c
               check.c)
target_compile_options(weighting PRIVATE ${TFT_WARN})
target_link_libraries(weighting PRIVATE trifocal_internal tftsynth m)

# Quick mode for CI: one trial per class and noise level; fails if the
# algebraic minimisation raised the algebraic error, or a scene was solved
# by some methods and not by others.
add_test(NAME weighting_quick COMMAND weighting --trials 1 --check)
