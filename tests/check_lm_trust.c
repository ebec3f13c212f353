/*
 * check_lm_trust.c - the trust-region loop (lm/lm.c, lm/trust.c), the
 * structure re-fit (lm/refit.c) and the extra starts (pipeline/starts.c),
 * through the internal LM interface:
 *   - the cost never rises: the run stopped after k iterations ends no
 *     higher than the run stopped after k - 1 (the loop is deterministic,
 *     so these are the costs after each iteration of one run);
 *   - the re-fit never raises the cost of fixed cameras;
 *   - a noisy mid-sized scene converges in few iterations (the bound is
 *     derived from the measured counts, below);
 *   - tft_refine, which may descend from other starts, never ends higher
 *     than the single descent from its start.
 */
#include <math.h>
#include <stdio.h>
#include "suites.h"
#include "tlm.h"
#include "trefine.h"
#include "tscene.h"

/* Iterations of the default refinement on the scenes of
 * test_iteration_bound (40 points + 20 lines, 1 px, 5 seeds per start):
 * measured at most 4 with the trust region and the re-fit, from either
 * start; bench_refine's Ceres takes 4 to 6 on its noisy scenes. The
 * bound leaves 50 %. */
#define ITER_BOUND 6

static tft_problem *noisy(size_t n, size_t m, double sigma,
                          unsigned long seed, int paper)
{
    tfs_scene s;
    ts_scene(&s, n, m, seed);
    tfs_scene_add_noise(&s, sigma, seed * 31u + 7u);
    tft_problem *p = ts_problem(&s);
    if (paper) {
        ck_assert_int_eq(tft_set_option(p, TFT_OPT_EQUATIONS_PER_POINT, 9),
                         TFT_OK);
        ck_assert_int_eq(tft_set_option(p, TFT_OPT_EPIPOLES,
                                        TFT_EPIPOLES_PAPER), TFT_OK);
    }
    ts_solve(p);
    tfs_scene_free(&s);
    return p;
}

/* One descent from p's linear solution, at most iters iterations. */
static double descend(tft_problem *p, int iters, int refit,
                      tfti_lm_summary *sum)
{
    tlm_setup t;
    tlm_init(&t, p, TFT_LOSS_NONE, 1.0);
    t.lp.opt.max_iterations = iters;
    t.lp.refit = refit;
    ck_assert_int_eq(tfti_lm_run(&t.lp, &t.s, sum), TFT_OK);
    tlm_free(&t);
    return sum->final_cost;
}

START_TEST(test_cost_never_rises)
{
    static const size_t nm[3][2] = {{20, 0}, {10, 10}, {3, 7}};
    tft_problem *p = noisy(nm[_i][0], nm[_i][1], 2.0, 1500u + (unsigned)_i,
                           1);
    for (int refit = 0; refit <= TFTI_LM_REFIT; refit += TFTI_LM_REFIT) {
        tfti_lm_summary sum;
        double prev = descend(p, 0, refit, &sum);
        ck_assert_double_eq(prev, sum.initial_cost);
        for (int k = 1; k <= 40; k++) {
            double c = descend(p, k, refit, &sum);
            ck_assert_msg(c <= prev, "refit %d: cost %.17g after %d "
                          "iterations, %.17g after %d", refit, c, k, prev,
                          k - 1);
            ck_assert_int_eq(sum.successful + sum.unsuccessful,
                             sum.iterations);
            prev = c;
        }
    }
    tft_problem_destroy(p);
}
END_TEST

/* Re-fitting the structure to fixed cameras lowers every feature's cost
 * or keeps it. */
START_TEST(test_refit_lowers)
{
    tft_problem *p = noisy(10, 10, 2.0, 1600u + (unsigned)_i, _i & 1);
    tlm_setup t;
    tlm_init(&t, p, TFT_LOSS_NONE, 1.0);
    double c0 = tfti_lm_evaluate(&t.lp, &t.s, NULL);
    double c1 = tfti_lm_refit(&t.lp, &t.s, TFTI_LM_REFIT);
    double c2 = tfti_lm_evaluate(&t.lp, &t.s, NULL);
    ck_assert_double_le(c1, c0);
    ck_assert_double_lt(fabs(c2 - c1), 1e-12 * c0); /* the cost it says */
    ck_assert_double_le(tfti_lm_refit(&t.lp, &t.s, TFTI_LM_REFIT), c1);
    tlm_free(&t);
    tft_problem_destroy(p);
}
END_TEST

START_TEST(test_iteration_bound)
{
    int worst = 0;
    for (int k = 0; k < 5; k++) {
        tft_problem *p = noisy(40, 20, 1.0, 1700u + (unsigned)(10 * _i + k),
                               _i);
        tfti_lm_summary sum;
        descend(p, 100, TFTI_LM_REFIT, &sum);
        ck_assert_int_eq(sum.termination, TFT_TERM_CONVERGENCE);
        worst = sum.iterations > worst ? sum.iterations : worst;
        tft_problem_destroy(p);
    }
    printf("lm_trust: 40 points + 20 lines, 1 px, %s start: at most %d "
           "iterations (bound %d)\n", _i ? "paper" : "default", worst,
           ITER_BOUND);
    fflush(stdout);
    ck_assert_int_le(worst, ITER_BOUND);
}
END_TEST

/* Few features and lines dominating: where the extra starts may run. */
START_TEST(test_starts_never_higher)
{
    static const size_t nm[2][2] = {{3, 7}, {0, 13}};
    int restarted = 0;
    for (int k = 0; k < 6; k++) {
        tft_problem *p = noisy(nm[_i][0], nm[_i][1], 2.0,
                               1800u + (unsigned)(10 * _i + k), k & 1);
        tfti_lm_summary sum;
        double single = descend(p, 500, TFTI_LM_REFIT, &sum);
        tr_refine(p);
        double best = tr_info(p, TFT_INFO_FINAL_COST);
        ck_assert_msg(best <= single * (1.0 + 1e-12), "case %d: refine "
                      "%.17g above the single descent's %.17g", k, best,
                      single);
        restarted += tr_info(p, TFT_INFO_ITERATIONS) > sum.iterations;
        tft_problem_destroy(p);
    }
#ifdef TFT_MINIMAL /* one descent: the minimal core has no other starts */
    ck_assert_int_eq(restarted, 0);
#else
    ck_assert_int_gt(restarted, 0); /* the extra starts were exercised */
#endif
}
END_TEST

Suite *lm_trust_suite(void)
{
    Suite *s = suite_create("lm_trust");
    TCase *tc = tcase_create("trust region");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_cost_never_rises, 0, 3);
    tcase_add_loop_test(tc, test_refit_lowers, 0, 2);
    tcase_add_loop_test(tc, test_iteration_bound, 0, 2);
    tcase_add_loop_test(tc, test_starts_never_higher, 0, 2);
    suite_add_tcase(s, tc);
    return s;
}
