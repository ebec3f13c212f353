/*
 * check_refine.c - tft_refine on its own terms: exact data stays put, the
 * reported costs agree with the residual getters and with an independent
 * recomputation in pixels, the refined results are consistent with each
 * other, and the summary's counters add up.
 */
#include <math.h>
#include <stdio.h>
#include "suites.h"
#include "tgeom.h"
#include "trefine.h"
#include "tscene.h"

#define COST_TOL 1e-9 /* relative agreement of two computations of a cost */

/* Scenes by loop index: points only, a mix, the paper's 7 + 10, lines
 * only (13, the minimum), the houses. */
static void make_scene(tfs_scene *s, int which, unsigned long seed)
{
    static const size_t nm[4][2] = {{20, 0}, {10, 10}, {7, 10}, {0, 15}};
    if (which < 4)
        ts_scene(s, nm[which][0], nm[which][1], seed);
    else
        ck_assert_int_eq(tfs_scene_house(s, seed), 0);
}

/* Noise-free data: the linear solution is already optimal; refinement
 * must keep the residuals below 1e-8 px, leave the tensor in place and
 * say it converged (four seeds of each scene: at the rounding floor of
 * the cost that used to depend on the rounding). */
START_TEST(test_noise_free_stays)
{
    tfs_scene s;
    tft_problem *p;
    double T0[27], T1[27], pr, lr;
    make_scene(&s, _i % 5, 700 + (unsigned long)_i);
    p = ts_problem(&s);
    ts_solve(p);
    ck_assert_int_eq(tft_get_tensor(p, T0), TFT_OK);
    tr_refine(p);
    ck_assert_int_eq(tft_get_tensor(p, T1), TFT_OK);
    ck_assert_int_eq(tft_get_residuals(p, TFT_RESIDUALS_REFINED, &pr, &lr),
                     TFT_OK);
    ck_assert_msg(pr < 1e-8 && lr < 1e-8, "refined %g %g px", pr, lr);
    ck_assert_double_lt(tg_diff_projective(T0, T1, 27), 1e-8);
    ck_assert_double_le(tr_info(p, TFT_INFO_FINAL_COST),
                        tr_info(p, TFT_INFO_INITIAL_COST));
    ck_assert_double_lt(tr_pixel_cost(p, &s), 1e-14);
    ck_assert_int_eq((int)tr_info(p, TFT_INFO_TERMINATION),
                     TFT_TERM_CONVERGENCE);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

static double max_iterations(const tft_problem *p)
{
    double v = -1;
    ck_assert_int_eq(tft_get_option(p, TFT_OPT_MAX_ITERATIONS, &v), TFT_OK);
    return v;
}

/* The summary: costs match the residual getters (linear before, refined
 * after) and the pixel-frame recomputation; the counters add up. */
static void check_summary(const tft_problem *p, const tfs_scene *s,
                          double linear_pixel_cost)
{
    double ic = tr_info(p, TFT_INFO_INITIAL_COST);
    double fc = tr_info(p, TFT_INFO_FINAL_COST);
    double it = tr_info(p, TFT_INFO_ITERATIONS);
    double ok = tr_info(p, TFT_INFO_SUCCESSFUL_STEPS);
    double bad = tr_info(p, TFT_INFO_UNSUCCESSFUL_STEPS);
    ck_assert_double_lt(tr_rel(ic, tr_rms_cost(p, TFT_RESIDUALS_LINEAR)),
                        COST_TOL);
    ck_assert_double_lt(tr_rel(ic, linear_pixel_cost), COST_TOL);
    ck_assert_double_lt(tr_rel(fc, tr_rms_cost(p, TFT_RESIDUALS_REFINED)),
                        COST_TOL);
    ck_assert_double_lt(tr_rel(fc, tr_pixel_cost(p, s)), COST_TOL);
    ck_assert_double_le(fc, ic);
    ck_assert_double_eq(it, ok + bad);
    ck_assert_double_le(it, max_iterations(p));
    ck_assert_double_ge(tr_info(p, TFT_INFO_JACOBIAN_EVALUATIONS), ok);
    ck_assert_double_ge(tr_info(p, TFT_INFO_COST_EVALUATIONS), it + 1);
}

/* Per-feature residuals of the refined solution add up to its cost. */
static void check_feature_residuals(const tft_problem *p,
                                    const tfs_scene *s)
{
    double pr[64], lr[64], sum = 0;
    size_t i;
    ck_assert(s->n_points <= 64 && s->n_lines <= 64);
    ck_assert_int_eq(tft_get_feature_residuals(p, pr, lr), TFT_OK);
    for (i = 0; i < s->n_points; i++)
        sum += 3 * pr[i] * pr[i];
    for (i = 0; i < s->n_lines; i++)
        sum += 6 * lr[i] * lr[i];
    ck_assert_double_lt(tr_rel(sum, tr_info(p, TFT_INFO_FINAL_COST)),
                        COST_TOL);
}

/* The refined cameras give the refined tensor; the linear tensor and the
 * linear residuals are those of the solve. */
static void check_consistency(const tft_problem *p, const double Tlin[27],
                              double lin_cost)
{
    double P[36], T[27], Tc[27], Tl[27];
    ck_assert_int_eq(tft_get_cameras(p, P), TFT_OK);
    ck_assert_int_eq(tft_get_tensor(p, T), TFT_OK);
    ck_assert_int_eq(tft_get_tensor_linear(p, Tl), TFT_OK);
    tg_tensor_eq3(P + 12, P + 24, Tc);
    ck_assert_double_lt(tg_diff_projective(T, Tc, 27), 1e-12);
    ck_assert_double_lt(fabs(tg_norm(T, 27) - 1), 1e-12);
    ck_assert_double_eq(tg_max_abs_diff(Tl, Tlin, 27), 0);
    ck_assert_double_eq(tr_rms_cost(p, TFT_RESIDUALS_LINEAR), lin_cost);
}

START_TEST(test_costs_agree)
{
    tfs_scene s;
    tft_problem *p;
    double Tlin[27], lin_pixel, lin_rms;
    make_scene(&s, _i, 710 + (unsigned long)_i);
    tfs_scene_add_noise(&s, 1.5, 711 + (unsigned long)_i);
    p = ts_problem(&s);
    ts_solve(p);
    ck_assert_int_eq(tft_get_tensor_linear(p, Tlin), TFT_OK);
    lin_pixel = tr_pixel_cost(p, &s);
    lin_rms = tr_rms_cost(p, TFT_RESIDUALS_LINEAR);
    tr_refine(p);
    check_summary(p, &s, lin_pixel);
    check_feature_residuals(p, &s);
    check_consistency(p, Tlin, lin_rms);
    ck_assert_double_lt(tr_info(p, TFT_INFO_FINAL_COST), lin_pixel);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* A second refinement starts at the optimum: it may not raise the cost
 * (beyond the rounding of the state's round trip through the pixel frame,
 * 1e-13 relative) and ends where the first did. */
START_TEST(test_refine_twice)
{
    tfs_scene s;
    tft_problem *p;
    double first;
    ts_scene(&s, 15, 8, 720);
    tfs_scene_add_noise(&s, 1.0, 721);
    p = ts_problem(&s);
    ts_solve(p);
    tr_refine(p);
    first = tr_info(p, TFT_INFO_FINAL_COST);
    tr_refine(p);
    ck_assert_double_lt(tr_rel(tr_info(p, TFT_INFO_INITIAL_COST), first),
                        1e-9);
    ck_assert_double_le(tr_info(p, TFT_INFO_FINAL_COST), first * (1 + 1e-13));
    ck_assert_double_le(tr_info(p, TFT_INFO_FINAL_COST),
                        tr_info(p, TFT_INFO_INITIAL_COST));
    ck_assert_double_lt(tr_rel(tr_info(p, TFT_INFO_FINAL_COST), first),
                        1e-9);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* Each camera method gives a start the refinement improves on, and all
 * three reach the same optimum. */
START_TEST(test_camera_methods_agree)
{
    tfs_scene s;
    double cost[3];
    int m;
    ts_scene(&s, 12, 6, 730);
    tfs_scene_add_noise(&s, 1.0, 731);
    for (m = 0; m < 3; m++) {
        tft_problem *p = ts_problem(&s);
        ts_option(p, TFT_OPT_CAMERA_METHOD, m);
        ts_solve(p);
        tr_refine(p);
        cost[m] = tr_info(p, TFT_INFO_FINAL_COST);
        ck_assert_double_le(cost[m], tr_info(p, TFT_INFO_INITIAL_COST));
        tft_problem_destroy(p);
    }
    ck_assert_double_lt(tr_rel(cost[0], cost[1]), 1e-7);
    ck_assert_double_lt(tr_rel(cost[0], cost[2]), 1e-7);
    tfs_scene_free(&s);
}
END_TEST

Suite *refine_suite(void)
{
    Suite *s = suite_create("refine");
    TCase *tc = tcase_create("behaviour");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_noise_free_stays, 0, 20);
    tcase_add_loop_test(tc, test_costs_agree, 0, 5);
    tcase_add_test(tc, test_refine_twice);
    if (TS_FULL) /* one camera method in the minimal core */
        tcase_add_test(tc, test_camera_methods_agree);
    suite_add_tcase(s, tc);
    return s;
}
