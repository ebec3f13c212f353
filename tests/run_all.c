/*
 * run_all.c - the single Check runner: every module's suite, default
 * (fork) mode so a crash in one test is reported and the rest still run.
 */
#include <stdio.h>
#include <stdlib.h>
#include "suites.h"
#include "tfiles.h"

int main(void)
{
    /* The minimal core (TFT_MINIMAL) leaves out what the suites marked
     * full-only test (tests/CMakeLists.txt does not build them there). */
    Suite *(*const suites[])(void) = {
        synth_suite, tensor_suite, solve_suite, noise_suite,
        invariance_suite, errors_suite, alloc_suite,
#ifndef TFT_MINIMAL
        parse_suite, line_points_suite, refine_robust_suite, robust_suite,
        six_point_suite, degeneracy_suite,
#endif
        vectors_suite, refine_suite, refine_api_suite,
#ifndef TFT_MINIMAL
        refine_start_suite,
#endif
        refine_stats_suite, refine_jac_suite,
        lm_trust_suite, refine_alloc_suite, infinity_suite, workspace_suite,
        algebraic_suite, options_suite, messages_suite, cameras_suite,
#ifndef TFT_MINIMAL
        covariance_suite, covariance_api_suite, covariance_mc_suite,
        covariance_sum_suite,
#endif
        linalg_suite, files_suite, minimal_suite,
#ifndef TFT_MINIMAL
        first_order_suite, sprt_suite,
#endif
    };
    size_t i, n = sizeof suites / sizeof suites[0];
    SRunner *sr;
    int failed;
    tf_resolve_vectors_dir();
    sr = srunner_create(suites[0]());
    for (i = 1; i < n; i++)
        srunner_add_suite(sr, suites[i]());
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
