/*
 * check_refine_api.c - the refinement's status codes, asserted exactly:
 * refining without a solution or after a failed solve, refine info and
 * refined residuals before a refinement, bad keys, bad handles, and the
 * refinement options (defaults, ranges, effect).
 */
#include <math.h>
#include <string.h>
#include "suites.h"
#include "api/handle.h"
#include "trefine.h"
#include "tscene.h"

#define EINV TFT_ERR_INVALID_ARGUMENT

static tft_problem *noisy_problem(size_t n, size_t m, unsigned long seed)
{
    tfs_scene s;
    tft_problem *p;
    ts_scene(&s, n, m, seed);
    tfs_scene_add_noise(&s, 1.0, seed + 1);
    p = ts_problem(&s);
    tfs_scene_free(&s);
    return p;
}

/* Every refinement result on p answers code. */
static void assert_not_refined(const tft_problem *p, int code)
{
    double v = 0, a, b;
    int key, n = 0;
    for (key = TFT_INFO_ITERATIONS; key <= TFT_INFO_JACOBIAN_EVALUATIONS;
         key++)
        if (key == TFT_INFO_INITIAL_COST || key == TFT_INFO_FINAL_COST)
            ck_assert_int_eq(tft_get_refine_info(p, key, &v), code);
        else
            ck_assert_int_eq(tft_get_refine_count(p, key, &n), code);
    ck_assert_int_eq(tft_get_residuals(p, TFT_RESIDUALS_REFINED, &a, &b),
                     code);
}

START_TEST(test_before_solve)
{
    tft_problem *p = noisy_problem(10, 0, 800), *empty;
    ck_assert_int_eq(tft_refine(p), TFT_ERR_NOT_SOLVED);
    ck_assert(tft_errmsg(p)[0] != '\0');
    assert_not_refined(p, TFT_ERR_NOT_SOLVED);
    ts_solve(p);
    assert_not_refined(p, TFT_ERR_NOT_SOLVED); /* solved, not refined */
    ck_assert_int_eq(tft_problem_create(&empty), TFT_OK);
    ck_assert_int_eq(tft_refine(empty), TFT_ERR_NOT_SOLVED);
    tft_problem_destroy(empty);
    tft_problem_destroy(p);
}
END_TEST

/* Whatever discards the solution discards the refinement too. */
START_TEST(test_refinement_discarded)
{
    static const double xy[6] = {100, 110, 120, 130, 140, 150};
    tft_problem *p = noisy_problem(10, 4, 801);
    ts_solve(p);
    tr_refine(p);
    if (_i == 0) {
        ck_assert_int_eq(tft_add_point(p, xy), TFT_OK);
    } else if (_i == 1) {
        ts_solve(p); /* a new linear solution, not refined yet */
    } else {
        ck_assert_int_eq(tft_problem_clear(p), TFT_OK);
    }
    assert_not_refined(p, TFT_ERR_NOT_SOLVED);
    if (_i != 1)
        ck_assert_int_eq(tft_refine(p), TFT_ERR_NOT_SOLVED);
    tft_problem_destroy(p);
}
END_TEST

/* Nine points, generic in views 2 and 3; view 1 generic (kind 0),
 * all at one place (1) or all on the line y = 40 (2). */
static void failing_points(int kind, double xy[6 * 9])
{
    int i, k;
    for (i = 0; i < 9; i++) {
        for (k = 2; k < 6; k++)
            xy[6 * i + k] = 37.0 * ((i * (k + 3) + k) % 11) + 5.0 * i;
        xy[6 * i] = kind == 1 ? 5.0 : 30.0 * i + 7.0;
        xy[6 * i + 1] = kind == 0 ? 41.0 * ((3 * i) % 7) : 40.0;
    }
}

/* A handle whose solve failed has nothing to refine: too few
 * correspondences, coincident and collinear images. */
START_TEST(test_after_failed_solve)
{
    static const int want[3] = {TFT_ERR_TOO_FEW, TFT_ERR_COINCIDENT,
                                TS_FULL ? TFT_ERR_COLLINEAR /* no cause in */
                                        : TFT_ERR_DEGENERATE}; /* minimal */
    tft_problem *p;
    double xy[6 * 9];
    failing_points(_i, xy);
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    ck_assert_int_eq(tft_add_points(p, xy, _i == 0 ? 6 : 9), TFT_OK);
    ck_assert_int_eq(tft_solve(p), want[_i]);
    ck_assert_int_eq(tft_refine(p), TFT_ERR_NOT_SOLVED);
    assert_not_refined(p, TFT_ERR_NOT_SOLVED);
    tft_problem_destroy(p);
}
END_TEST

START_TEST(test_info_keys)
{
    static const int bad[] = {0, -1, 9, 1000, TFT_OPT_LOSS_SCALE + 100};
    tft_problem *p = noisy_problem(10, 3, 802);
    double v = 7, t;
    int n = 7;
    size_t k;
    ts_solve(p);
    tr_refine(p);
    for (k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        ck_assert_int_eq(tft_get_refine_info(p, bad[k], &v), EINV);
        ck_assert_int_eq(tft_get_refine_count(p, bad[k], &n), EINV);
        ck_assert_double_eq(v, 7);
        ck_assert_int_eq(n, 7);
    }
    /* each getter takes its own kind of figure */
    ck_assert_int_eq(tft_get_refine_info(p, TFT_INFO_ITERATIONS, &v), EINV);
    ck_assert_int_eq(tft_get_refine_count(p, TFT_INFO_FINAL_COST, &n), EINV);
    ck_assert_int_eq(tft_get_refine_info(p, TFT_INFO_FINAL_COST, NULL), EINV);
    ck_assert_int_eq(tft_get_refine_count(p, TFT_INFO_ITERATIONS, NULL),
                     EINV);
    t = tr_info(p, TFT_INFO_TERMINATION);
    ck_assert(t == TFT_TERM_CONVERGENCE || t == TFT_TERM_NO_CONVERGENCE ||
              t == TFT_TERM_FAILURE);
    ck_assert_double_ge(tr_info(p, TFT_INFO_ITERATIONS), 1);
    ck_assert_int_eq(tft_get_residuals(p, 2, &v, &t), EINV);
    ck_assert_int_eq(tft_get_residuals(p, TFT_RESIDUALS_REFINED, NULL, &t),
                     EINV);
    tft_problem_destroy(p);
}
END_TEST

/* NULL and non-live handles: the entries added with the refinement. */
START_TEST(test_bad_handles)
{
    struct tft_problem fake;
    double v, P[36] = {0};
    int n;
    memset(&fake, 0, sizeof fake);
    fake.magic = _i ? TFTI_DEAD : 0u;
    ck_assert_int_eq(tft_refine(&fake), TFT_ERR_MISUSE);
    ck_assert_int_eq(tft_get_refine_info(&fake, TFT_INFO_FINAL_COST, &v),
                     TFT_ERR_MISUSE);
    ck_assert_int_eq(tft_get_refine_count(&fake, TFT_INFO_ITERATIONS, &n),
                     TFT_ERR_MISUSE);
    ck_assert_int_eq(tft_set_cameras(&fake, P), TFT_ERR_MISUSE);
    ck_assert_int_eq(tft_set_points_h(&fake, P), TFT_ERR_MISUSE);
    ck_assert_int_eq(tft_set_lines_h(&fake, P), TFT_ERR_MISUSE);
    ck_assert_int_eq(tft_refine(NULL), EINV);
    ck_assert_int_eq(tft_get_refine_info(NULL, TFT_INFO_FINAL_COST, &v),
                     EINV);
    ck_assert_int_eq(tft_get_refine_count(NULL, TFT_INFO_ITERATIONS, &n),
                     EINV);
    ck_assert_int_eq(tft_set_cameras(NULL, P), EINV);
    ck_assert_int_eq(tft_set_points_h(NULL, P), EINV);
    ck_assert_int_eq(tft_set_lines_h(NULL, P), EINV);
}
END_TEST

typedef struct opt_case {
    int key;
    double def;
} opt_case;

static const opt_case lm_opts[] = {
    {TFT_OPT_MAX_ITERATIONS, 500},     {TFT_OPT_FUNCTION_TOLERANCE, 1e-12},
    {TFT_OPT_PARAMETER_TOLERANCE, 1e-12}, {TFT_OPT_GRADIENT_TOLERANCE, 1e-14},
    {TFT_OPT_INITIAL_DAMPING, 1e-4},   {TFT_OPT_LOSS, TFT_LOSS_NONE},
    {TFT_OPT_LOSS_SCALE, 1}};

static double get_opt(const tft_problem *p, int key)
{
    double v = -99;
    ck_assert_int_eq(tft_get_option(p, key, &v), TFT_OK);
    return v;
}

/* Set to value must fail with code and leave the option unchanged. */
static void reject(tft_problem *p, int key, double value, int code)
{
    double before = get_opt(p, key);
    ck_assert_msg(tft_set_option(p, key, value) == code,
                  "key %d value %g: want %d", key, value, code);
    ck_assert_double_eq(get_opt(p, key), before);
}

START_TEST(test_option_defaults_and_ranges)
{
    tft_problem *p;
    size_t k;
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    for (k = 0; k < sizeof lm_opts / sizeof lm_opts[0]; k++) {
        ck_assert_double_eq(get_opt(p, lm_opts[k].key), lm_opts[k].def);
        reject(p, lm_opts[k].key, NAN, TFT_ERR_NONFINITE);
        reject(p, lm_opts[k].key, INFINITY, TFT_ERR_NONFINITE);
        reject(p, lm_opts[k].key, -1, EINV);
    }
    reject(p, TFT_OPT_MAX_ITERATIONS, 2.5, EINV);
    reject(p, TFT_OPT_MAX_ITERATIONS, 1e7, EINV);
    reject(p, TFT_OPT_LOSS, 3, EINV);
    reject(p, TFT_OPT_LOSS, 0.5, EINV);
    reject(p, TFT_OPT_LOSS_SCALE, 0, EINV);
    reject(p, TFT_OPT_INITIAL_DAMPING, 0, EINV);
    ck_assert_int_eq(tft_set_option(p, tft_option_count() + 1, 1),
                     EINV); /* after the last */
    ts_option(p, TFT_OPT_MAX_ITERATIONS, 0);
    ts_option(p, TFT_OPT_FUNCTION_TOLERANCE, 0);
    ts_option(p, TFT_OPT_PARAMETER_TOLERANCE, 0);
    ts_option(p, TFT_OPT_GRADIENT_TOLERANCE, 0);
    ts_option(p, TFT_OPT_LOSS, TFT_LOSS_CAUCHY);
    ts_option(p, TFT_OPT_LOSS_SCALE, 2.5);
    ts_option(p, TFT_OPT_INITIAL_DAMPING, 1e-3);
    ck_assert_int_eq(tft_problem_clear(p), TFT_OK); /* options are kept */
    ck_assert_double_eq(get_opt(p, TFT_OPT_LOSS), TFT_LOSS_CAUCHY);
    ck_assert_double_eq(get_opt(p, TFT_OPT_LOSS_SCALE), 2.5);
    ck_assert_double_eq(get_opt(p, TFT_OPT_INITIAL_DAMPING), 1e-3);
    ck_assert_double_eq(get_opt(p, TFT_OPT_MAX_ITERATIONS), 0);
    tft_problem_destroy(p);
}
END_TEST

/* No iteration allowed: the linear solution comes back unchanged and the
 * limit was reached. */
START_TEST(test_zero_iterations)
{
    tft_problem *p = noisy_problem(12, 5, 803);
    double T0[27], T1[27];
    ts_option(p, TFT_OPT_MAX_ITERATIONS, 0);
    ts_solve(p);
    ck_assert_int_eq(tft_get_tensor(p, T0), TFT_OK);
    tr_refine(p);
    ck_assert_int_eq(tft_get_tensor(p, T1), TFT_OK);
    ck_assert_double_eq(tr_info(p, TFT_INFO_ITERATIONS), 0);
    ck_assert_int_eq((int)tr_info(p, TFT_INFO_TERMINATION),
                     TFT_TERM_NO_CONVERGENCE);
    ck_assert_double_eq(tr_info(p, TFT_INFO_FINAL_COST),
                        tr_info(p, TFT_INFO_INITIAL_COST));
    ck_assert_double_lt(tr_rel(tr_rms_cost(p, TFT_RESIDUALS_REFINED),
                               tr_rms_cost(p, TFT_RESIDUALS_LINEAR)), 1e-9);
    ck_assert_double_lt(fabs(T0[0] - T1[0]) + fabs(T0[13] - T1[13]), 1e-9);
    tft_problem_destroy(p);
}
END_TEST

/* The iteration limit and the tolerances are obeyed. */
START_TEST(test_limits_obeyed)
{
    tft_problem *p = noisy_problem(12, 5, 804);
    ts_option(p, TFT_OPT_MAX_ITERATIONS, 2);
    ts_solve(p);
    tr_refine(p);
    ck_assert_double_le(tr_info(p, TFT_INFO_ITERATIONS), 2);
    ts_option(p, TFT_OPT_MAX_ITERATIONS, 100);
    ts_option(p, TFT_OPT_GRADIENT_TOLERANCE, 1e300); /* met at the start */
    ts_solve(p);
    tr_refine(p);
    ck_assert_double_eq(tr_info(p, TFT_INFO_ITERATIONS), 0);
    ck_assert_int_eq((int)tr_info(p, TFT_INFO_TERMINATION),
                     TFT_TERM_CONVERGENCE);
    ts_option(p, TFT_OPT_GRADIENT_TOLERANCE, 1e-14);
    ts_option(p, TFT_OPT_FUNCTION_TOLERANCE, 0.5); /* met by any step */
    ts_solve(p);
    tr_refine(p);
    ck_assert_double_le(tr_info(p, TFT_INFO_SUCCESSFUL_STEPS), 1);
    tft_problem_destroy(p);
}
END_TEST

Suite *refine_api_suite(void)
{
    Suite *s = suite_create("refine_api");
    TCase *tc = tcase_create("codes and options");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_test(tc, test_before_solve);
    tcase_add_loop_test(tc, test_refinement_discarded, 0, 3);
    tcase_add_loop_test(tc, test_after_failed_solve, 0, 3);
    tcase_add_test(tc, test_info_keys);
    tcase_add_loop_test(tc, test_bad_handles, 0, 2);
    tcase_add_test(tc, test_option_defaults_and_ranges);
    tcase_add_test(tc, test_zero_iterations);
    tcase_add_test(tc, test_limits_obeyed);
    suite_add_tcase(s, tc);
    return s;
}
