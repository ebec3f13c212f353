/*
 * check_covariance_sum.c - the covariance's reduced camera system (lm/cov.h:
 * each feature's share Jc^T M Jc over the 24 camera entries, formed from
 * its residual rows, then projected on the 18 gauge-free coordinates) is
 * the LM's undamped Schur complement S = U - sum W V^-1 W^T at the same
 * state (lm/schur.c, from the summed normal equations) to rounding, and
 * its cost is the LM's. Noisy scenes (2 px, so that Huber's loss takes
 * both branches at scale 2 px), points and lines, each loss; then lines
 * alone and points alone.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "lm/cov.h"
#include "suites.h"
#include "tlm.h"
#include "tscene.h"

#define SUM_TOL 1e-12 /* relative to U's largest entry */

typedef struct sum_case {
    size_t n, m;
    int loss;
} sum_case;

static const sum_case cases[] = {{20, 10, TFT_LOSS_NONE},
                                 {20, 10, TFT_LOSS_HUBER},
                                 {20, 10, TFT_LOSS_CAUCHY},
                                 {0, 16, TFT_LOSS_NONE},
                                 {12, 0, TFT_LOSS_HUBER}};

static tft_problem *noisy_problem(const sum_case *c, unsigned long seed)
{
    tfs_scene s;
    ts_scene(&s, c->n, c->m, seed);
    tfs_scene_add_noise(&s, 2.0, seed + 1);
    tft_problem *p = ts_problem(&s);
    ts_solve(p);
    tfs_scene_free(&s);
    return p;
}

/* max |S - R| / max |U|, R from schur.c's lower triangle (column-major):
 * relative to U, the scale of the sums (S = U - sum W V^-1 W^T cancels
 * most of U where each feature leaves few residuals over: a line 2 of 6,
 * a point 3). */
static double system_error(const double S[18 * 18], const double *R,
                           const double U[18 * 18])
{
    double err = 0.0, big = 0.0;
    for (int r = 0; r < 18; r++)
        for (int c = 0; c < 18; c++) {
            double ref = r >= c ? R[r + 18 * c] : R[c + 18 * r];
            err = fmax(err, fabs(S[18 * r + c] - ref));
            big = fmax(big, fabs(U[18 * r + c]));
        }
    return err / big;
}

START_TEST(test_reduced_system)
{
    const sum_case *c = &cases[_i];
    tft_problem *p = noisy_problem(c, 1500u + (unsigned long)_i);
    tlm_setup t;
    double S[18 * 18], R[18 * 18], b[18];
    tfti_lm_cov_sum *sum = malloc(sizeof *sum);
    ck_assert_ptr_nonnull(sum);
    tlm_init(&t, p, c->loss, 2.0);
    tfti_lm_cov_begin(sum);
    for (size_t i = 0; i < c->n + c->m; i++)
        tfti_lm_cov_add(&t.lp, &t.s, i, sum);
    double cost = tfti_lm_evaluate(&t.lp, &t.s, NULL);
    double cost_rel = fabs(sum->cost - cost) / cost;
    tfti_lm_cov_reduced(sum, t.nrm.Bc, S);
    ck_assert_int_eq(tfti_lm_reduce(&t.lp, &t.nrm, 0.0, R, b), TFT_OK);
    double err = system_error(S, R, t.nrm.U);
    printf("covariance_sum: %zu points + %zu lines, loss %d: reduced "
           "system %.1e, cost %.1e relative\n", c->n, c->m, c->loss, err,
           cost_rel);
    fflush(stdout);
    ck_assert_double_lt(err, SUM_TOL);
    ck_assert_double_lt(cost_rel, 1e-12);
    free(sum);
    tlm_free(&t);
    tft_problem_destroy(p);
}
END_TEST

Suite *covariance_sum_suite(void)
{
    Suite *s = suite_create("covariance_sum");
    TCase *tc = tcase_create("reduced camera system");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_reduced_system, 0,
                        (int)(sizeof cases / sizeof cases[0]));
    suite_add_tcase(s, tc);
    return s;
}
