/*
 * check_refine_jac.c - the refinement's analytic derivatives against
 * central finite differences, through the internal LM interface: the
 * gradient 2 [gc; g] of the cost along every step coordinate (noisy scene,
 * with and without robust loss), and columns of the Gauss-Newton matrix
 * [U W; W^T V] as differences of the gradient on exact data (where the
 * Hessian of the sum of squares is 2 J^T J).
 */
#include <math.h>
#include <stdio.h>
#include "suites.h"
#include "tlm.h"
#include "tscene.h"

#define FD_TOL 1e-6
#define H_STEP 1e-5

/* d cost / d step_k by Richardson-extrapolated central differences. */
static double fd_gradient(tlm_setup *t, size_t k)
{
    double d1 = (tlm_cost_along(t, k, H_STEP, NULL) -
                 tlm_cost_along(t, k, -H_STEP, NULL)) / (2 * H_STEP);
    double d2 = (tlm_cost_along(t, k, H_STEP / 2, NULL) -
                 tlm_cost_along(t, k, -H_STEP / 2, NULL)) / H_STEP;
    return (4 * d2 - d1) / 3;
}

static tft_problem *noisy_problem(size_t n, size_t m, double sigma,
                                  unsigned long seed)
{
    tfs_scene s;
    tft_problem *p;
    ts_scene(&s, n, m, seed);
    if (sigma > 0)
        tfs_scene_add_noise(&s, sigma, seed + 1);
    p = ts_problem(&s);
    ts_solve(p);
    tfs_scene_free(&s);
    return p;
}

/* Largest |fd - analytic| relative to the largest gradient entry, and
 * entrywise relative to max(|entry|, 1e-3 of the largest). */
static double gradient_error(tlm_setup *t, double *entrywise)
{
    double err = 0, big = 0, ew = 0;
    size_t k;
    for (k = 0; k < t->nstep; k++)
        big = fmax(big, fabs(2 * tlm_gradient(&t->nrm, k)));
    for (k = 0; k < t->nstep; k++) {
        double an = 2 * tlm_gradient(&t->nrm, k);
        double d = fabs(fd_gradient(t, k) - an);
        err = fmax(err, d);
        ew = fmax(ew, d / fmax(fabs(an), 1e-3 * big));
    }
    *entrywise = ew;
    return err / big;
}

/* Loop index: no loss, Huber, Cauchy (scale 2 px, below the residuals of
 * some features, so both branches of Huber are taken). */
START_TEST(test_gradient)
{
    tft_problem *p = noisy_problem(8, 6, 2.0, 601);
    tlm_setup t;
    double ew, err;
    tlm_init(&t, p, _i, 2.0);
    err = gradient_error(&t, &ew);
    printf("refine_jac: loss %d: gradient vs FD over %zu coordinates: max "
           "error %.2e relative to |grad|, %.2e entrywise\n", _i, t.nstep,
           err, ew);
    fflush(stdout);
    ck_assert_double_lt(err, FD_TOL);
    ck_assert_double_lt(ew, FD_TOL);
    tlm_free(&t);
    tft_problem_destroy(p);
}
END_TEST

/* Column k of d g / d step by central differences of the gradient. */
static void fd_gn_column(tlm_setup *t, size_t k, double *col)
{
    tfti_lm_normal a, b;
    size_t r;
    ck_assert_int_eq(tfti_lm_normal_alloc(t->lp.c, t->lp.in, &a), TFT_OK);
    ck_assert_int_eq(tfti_lm_normal_alloc(t->lp.c, t->lp.in, &b), TFT_OK);
    tlm_cost_along(t, k, H_STEP, &a);
    tlm_cost_along(t, k, -H_STEP, &b);
    for (r = 0; r < t->nstep; r++)
        col[r] = (tlm_gradient(&a, r) - tlm_gradient(&b, r)) /
                 (2 * H_STEP);
    tfti_lm_normal_free(t->lp.c, t->lp.in, &a);
    tfti_lm_normal_free(t->lp.c, t->lp.in, &b);
}

/* Columns: every camera coordinate, then one coordinate of a point and
 * one of a line (their W, V blocks and the zeros between features). */
START_TEST(test_gauss_newton_columns)
{
    tft_problem *p = noisy_problem(8, 6, 0.0, 602);
    tlm_setup t;
    double col[18 + 3 * 8 + 4 * 6], worst = 0;
    size_t cols[20], nc = 0, c, r;
    tlm_init(&t, p, TFT_LOSS_NONE, 1.0);
    for (c = 0; c < 18; c++)
        cols[nc++] = c;
    cols[nc++] = 18 + 3 * 2 + 1;     /* point 2, tangent 1 */
    cols[nc++] = 18 + 3 * 8 + 4 + 2; /* line 1, parameter 2 */
    for (c = 0; c < nc; c++) {
        double big = 0, err = 0;
        fd_gn_column(&t, cols[c], col);
        for (r = 0; r < t.nstep; r++)
            big = fmax(big, fabs(tlm_gn_entry(&t, r, cols[c])));
        for (r = 0; r < t.nstep; r++)
            err = fmax(err, fabs(col[r] - tlm_gn_entry(&t, r, cols[c])));
        worst = fmax(worst, err / big);
    }
    printf("refine_jac: Gauss-Newton matrix vs FD of the gradient, %zu "
           "columns: max relative error %.2e\n", nc, worst);
    fflush(stdout);
    ck_assert_double_lt(worst, FD_TOL);
    tlm_free(&t);
    tft_problem_destroy(p);
}
END_TEST

Suite *refine_jac_suite(void)
{
    Suite *s = suite_create("refine_jac");
    TCase *tc = tcase_create("finite differences");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_gradient, 0, 3);
    tcase_add_test(tc, test_gauss_newton_columns);
    suite_add_tcase(s, tc);
    return s;
}
