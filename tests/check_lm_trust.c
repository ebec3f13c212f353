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
 *     than the single descent from its start;
 *   - the translation start's cameras (geom/translation.c) are exact for
 *     views that translate only, and refused when undetermined;
 *   - on minimal scenes of the study whose linear solution leads into
 *     another basin, the refinement reaches the minimum of the scene's own
 *     basin (the one reached from the true cameras).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "geom/cameras.h"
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

#ifndef TFT_MINIMAL /* no other starts in the minimal core */
/* x = [I | t] X, homogeneous with x[2] = 1. */
static void project_t(const double t[3], const double X[4], double x[3])
{
    double z = X[2] + t[2] * X[3];
    x[0] = (X[0] + t[0] * X[3]) / z;
    x[1] = (X[1] + t[1] * X[3]) / z;
    x[2] = 1.0;
}

static void random_point(tfs_rng *r, double X[4])
{
    X[0] = tfs_rng_range(r, -1.0, 1.0);
    X[1] = tfs_rng_range(r, -1.0, 1.0);
    X[2] = tfs_rng_range(r, 3.0, 6.0);
    X[3] = 1.0;
}

/* Noise-free images by P1 = [I | 0], P2 = [I | t2], P3 = [I | t3] of n
 * points and m lines, with identity normalisations (so the normalised
 * frames are the images' own): the cameras are found exactly, up to the
 * common scale and sign of (t2, t3). */
START_TEST(test_translation_exact)
{
    static const size_t nm[3][2] = {{7, 0}, {0, 13}, {3, 7}};
    static const double t[3][3] = {{0.0, 0.0, 0.0},
                                   {0.31, -0.12, 0.05},
                                   {-0.22, 0.27, -0.08}};
    size_t n = nm[_i][0], m = nm[_i][1];
    double pts[7 * 6], P2[12], P3[12], x[3];
    tfti_line ln[13];
    tfti_frames f;
    tfs_rng r;
    tfs_rng_seed(&r, 2100u + (unsigned)_i);
    memset(&f, 0, sizeof f);
    memset(ln, 0, sizeof ln);
    for (int v = 0; v < 3; v++)
        f.N[v][0] = f.N[v][4] = f.N[v][8] = f.Ninv[v][0] = f.Ninv[v][4] =
            f.Ninv[v][8] = 1.0;
    for (size_t i = 0; i < n; i++) {
        double X[4];
        random_point(&r, X);
        for (int v = 0; v < 3; v++) {
            project_t(t[v], X, x);
            pts[6 * i + 2 * v] = x[0];
            pts[6 * i + 2 * v + 1] = x[1];
        }
    }
    for (size_t i = 0; i < m; i++)
        for (int e = 0; e < 2; e++) {
            double X[4];
            random_point(&r, X);
            for (int v = 0; v < 3; v++)
                project_t(t[v], X, ln[i].q[v][e]);
        }
    tfti_input in = {pts, n, ln, m};
    ck_assert_int_eq(tfti_cameras_translation(&in, &f, P2, P3), TFT_OK);
    double got[6], want[6], dot = 0.0, ng = 0.0, nw = 0.0;
    for (int k = 0; k < 3; k++) {
        got[k] = P2[4 * k + 3];
        got[3 + k] = P3[4 * k + 3];
        want[k] = t[1][k];
        want[3 + k] = t[2][k];
        for (int c = 0; c < 3; c++) { /* the left blocks: I */
            ck_assert_double_eq(P2[4 * k + c], k == c ? 1.0 : 0.0);
            ck_assert_double_eq(P3[4 * k + c], k == c ? 1.0 : 0.0);
        }
    }
    for (int k = 0; k < 6; k++) {
        dot += got[k] * want[k];
        ng += got[k] * got[k];
        nw += want[k] * want[k];
    }
    ck_assert_double_lt(1.0 - fabs(dot) / sqrt(ng * nw), 1e-12);
    /* one point gives four independent equations, one line two: t is not
     * determined */
    in.n = n > 0;
    in.m = n > 0 ? 0 : 1;
    ck_assert_int_eq(tfti_cameras_translation(&in, &f, P2, P3),
                     TFT_ERR_DEGENERATE);
}
END_TEST

/* Minimal scenes of examples/experiments/minima (tft demo's: seed and
 * noise as there) where every descent from the linear solutions ended in
 * another basin than the scene's own (cost 44 % to 12x higher, TRF and
 * Ceres alike or worse): the refinement reaches the minimum that the
 * refinement from the true cameras reaches. */
START_TEST(test_starts_reach_scene_minimum)
{
    static const struct {
        size_t n, m;
        double sigma;
        unsigned seed;
    } sc[3] = {{0, 13, 0.5, 60013u}, {0, 13, 2.0, 52013u},
               {3, 7, 1.0, 54037u}};
    tfs_scene s;
    ts_scene(&s, sc[_i].n, sc[_i].m, sc[_i].seed);
    tfs_scene_add_noise(&s, sc[_i].sigma, sc[_i].seed);
    tft_problem *p = ts_problem(&s), *q = ts_problem(&s);
    ts_solve(p);
    tr_refine(p);
    ck_assert_int_eq(tft_set_cameras(q, s.P), TFT_OK);
    tr_refine(q);
    double c = tr_info(p, TFT_INFO_FINAL_COST);
    double own = tr_info(q, TFT_INFO_FINAL_COST);
    ck_assert_msg(c <= own * (1.0 + 1e-6), "scene %d: refined %.10g, from "
                  "the true cameras %.10g", _i, c, own);
    tft_problem_destroy(p);
    tft_problem_destroy(q);
    tfs_scene_free(&s);
}
END_TEST
#endif

Suite *lm_trust_suite(void)
{
    Suite *s = suite_create("lm_trust");
    TCase *tc = tcase_create("trust region");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_cost_never_rises, 0, 3);
    tcase_add_loop_test(tc, test_refit_lowers, 0, 2);
    tcase_add_loop_test(tc, test_iteration_bound, 0, 2);
    tcase_add_loop_test(tc, test_starts_never_higher, 0, 2);
#ifndef TFT_MINIMAL
    tcase_add_loop_test(tc, test_translation_exact, 0, 3);
    tcase_add_loop_test(tc, test_starts_reach_scene_minimum, 0, 3);
#endif
    suite_add_tcase(s, tc);
    return s;
}
