/*
 * suites.h - one Suite per check_<module>.c; run_all.c runs them all.
 */
#ifndef TFT_TEST_SUITES_H
#define TFT_TEST_SUITES_H

#include <check.h>

/* Per-test timeout (seconds), generous for sanitizer builds. */
#define TFT_TEST_TIMEOUT 120

/* 1 for the full library, 0 for the minimal core (TFT_MINIMAL,
 * src/minimal.txt), which leaves out robust estimation, the six-point
 * solver, the degeneracy indicators, the text parser, lines given by
 * points, the start from the caller's cameras and structure, the free
 * functions, the camera methods but recomputation and the point and line
 * re-weightings: the tests of those are skipped there
 * (check_minimal.c asserts TFT_ERR_UNSUPPORTED instead). */
#ifdef TFT_MINIMAL
#define TS_FULL 0
#else
#define TS_FULL 1
#endif
/* The code an entry point the minimal core leaves out gives there. */
#define TS_LEFT_OUT(code) (TS_FULL ? (code) : TFT_ERR_UNSUPPORTED)
/* Camera methods the build has: recompute, then closed form and direct. */
#define TS_CAMERA_METHODS (TS_FULL ? 3 : 1)

Suite *synth_suite(void);
Suite *tensor_suite(void);
Suite *solve_suite(void);
Suite *noise_suite(void);
Suite *invariance_suite(void);
Suite *errors_suite(void);
Suite *alloc_suite(void);
Suite *parse_suite(void);
Suite *vectors_suite(void);
Suite *line_points_suite(void);
Suite *refine_suite(void);
Suite *refine_api_suite(void);
Suite *refine_start_suite(void);
Suite *refine_stats_suite(void);
Suite *refine_jac_suite(void);
Suite *lm_trust_suite(void);
Suite *refine_robust_suite(void);
Suite *refine_alloc_suite(void);
Suite *infinity_suite(void);
Suite *robust_suite(void);
Suite *workspace_suite(void);
Suite *six_point_suite(void);
Suite *degeneracy_suite(void);
Suite *algebraic_suite(void);
Suite *options_suite(void);
Suite *messages_suite(void);
Suite *cameras_suite(void);
Suite *minimal_suite(void);
Suite *linalg_suite(void);
Suite *covariance_suite(void);
Suite *covariance_api_suite(void);
Suite *covariance_mc_suite(void);
Suite *covariance_sum_suite(void);
Suite *files_suite(void);
Suite *first_order_suite(void);
Suite *sprt_suite(void);

#endif
