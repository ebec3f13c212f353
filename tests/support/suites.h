/*
 * suites.h - one Suite per check_<module>.c; run_all.c runs them all.
 */
#ifndef TFT_TEST_SUITES_H
#define TFT_TEST_SUITES_H

#include <check.h>

/* Per-test timeout (seconds), generous for sanitizer builds. */
#define TFT_TEST_TIMEOUT 120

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
Suite *linalg_suite(void);
Suite *covariance_suite(void);
Suite *covariance_api_suite(void);
Suite *covariance_mc_suite(void);
Suite *files_suite(void);
Suite *first_order_suite(void);
Suite *sprt_suite(void);

#endif
