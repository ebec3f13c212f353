/*
 * check_refine_start.c - caller-supplied starting points: tft_set_cameras
 * (then refine), tft_set_points_h / tft_set_lines_h with the caller's
 * structure, their codes, and refinement from a perturbed truth reaching
 * the optimum that refinement from the linear solution reaches.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "suites.h"
#include "tgeom.h"
#include "trefine.h"
#include "tscene.h"

/* Each entry times 1 + eps N(0, 1): relative to its own size, since the
 * entries of a pixel camera span three orders of magnitude. */
static void perturb(double *x, size_t n, double eps, tfs_rng *r)
{
    size_t i;
    for (i = 0; i < n; i++)
        x[i] *= 1.0 + eps * tfs_rng_normal(r);
}

static void set_cameras_ok(tft_problem *p, const double P[36])
{
    int rc = tft_set_cameras(p, P);
    ck_assert_msg(rc == TFT_OK, "tft_set_cameras: %d (%s)", rc,
                  tft_errmsg(p));
}

/* Exact data and the true cameras (in their general frame): the getters
 * report P1 = [I | 0] and the true tensor; nothing to refine. */
START_TEST(test_true_cameras_exact)
{
    static const double I34[12] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
    tfs_scene s;
    tft_problem *p;
    double P[36], T[27], Tt[27], pr, lr;
    ts_scene(&s, 12, 6, 900);
    p = ts_problem(&s);
    set_cameras_ok(p, s.P);
    ck_assert_int_eq(tft_get_cameras(p, P), TFT_OK);
    ck_assert_double_lt(tg_max_abs_diff(P, I34, 12), 1e-12);
    ck_assert_int_eq(tft_get_tensor(p, T), TFT_OK);
    ts_true_tensor(&s, Tt);
    ck_assert_double_lt(tg_diff_projective(T, Tt, 27), 1e-9);
    ck_assert_int_eq(tft_get_residuals(p, TFT_RESIDUALS_LINEAR, &pr, &lr),
                     TFT_OK);
    ck_assert_msg(pr < 1e-8 && lr < 1e-8, "start %g %g px", pr, lr);
    tr_refine(p);
    ck_assert_int_eq(tft_get_residuals(p, TFT_RESIDUALS_REFINED, &pr, &lr),
                     TFT_OK);
    ck_assert_msg(pr < 1e-8 && lr < 1e-8, "refined %g %g px", pr, lr);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* Bad cameras: NULL, NaN, infinity, singular P1 are rejected before
 * anything changes (the previous solution survives); a zero P2 is
 * degenerate; without correspondences there is nothing to start. */
START_TEST(test_bad_cameras)
{
    tfs_scene s;
    tft_problem *p, *empty;
    double P[36], T0[27], T1[27];
    ts_scene(&s, 10, 4, 901);
    p = ts_problem(&s);
    ts_solve(p);
    ck_assert_int_eq(tft_get_tensor(p, T0), TFT_OK);
    ck_assert_int_eq(tft_set_cameras(p, NULL), TFT_ERR_INVALID_ARGUMENT);
    memcpy(P, s.P, sizeof P);
    P[17] = NAN;
    ck_assert_int_eq(tft_set_cameras(p, P), TFT_ERR_NONFINITE);
    P[17] = INFINITY;
    ck_assert_int_eq(tft_set_cameras(p, P), TFT_ERR_NONFINITE);
    memcpy(P, s.P, sizeof P);
    memcpy(P + 4, P, 4 * sizeof(double)); /* P1 rows 1, 2 equal */
    ck_assert_int_eq(tft_set_cameras(p, P), TFT_ERR_DEGENERATE);
    ck_assert_int_eq(tft_get_tensor(p, T1), TFT_OK);
    ck_assert_double_eq(tg_max_abs_diff(T0, T1, 27), 0);
    tr_refine(p); /* still the solved handle */
    memcpy(P, s.P, sizeof P);
    memset(P + 12, 0, 12 * sizeof(double));
    ck_assert_int_eq(tft_set_cameras(p, P), TFT_ERR_DEGENERATE);
    ck_assert_int_eq(tft_refine(p), TFT_ERR_NOT_SOLVED);
    ck_assert_int_eq(tft_problem_create(&empty), TFT_OK);
    ck_assert_int_eq(tft_set_cameras(empty, s.P), TFT_ERR_TOO_FEW);
    ck_assert_int_eq(tft_refine(empty), TFT_ERR_NOT_SOLVED);
    tft_problem_destroy(empty);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* Camera 2 at camera 1's centre: no depth, so either the start or the
 * refinement reports it; never a crash or a NaN result. */
START_TEST(test_coincident_centres)
{
    static const double A[9] = {0.9, 0.2, 0.1, -0.3, 1.1, 0.0, 0.1, 0.1, 1.0};
    tfs_scene s;
    tft_problem *p;
    double P[36], T[27];
    int rc;
    ts_scene(&s, 10, 4, 902);
    p = ts_problem(&s);
    memcpy(P, s.P, sizeof P);
    tg_matmul(A, s.P, 3, 3, 4, P + 12); /* P2 = A P1: P1's centre */
    rc = tft_set_cameras(p, P);
    if (rc == TFT_OK) {
        rc = tft_refine(p);
        ck_assert_msg(rc == TFT_ERR_DEGENERATE || rc == TFT_OK,
                      "refine: %d (%s)", rc, tft_errmsg(p));
        if (rc == TFT_OK) {
            ck_assert_int_eq(tft_get_tensor(p, T), TFT_OK);
            ck_assert(isfinite(tg_norm(T, 27)));
        }
    } else {
        ck_assert_int_eq(rc, TFT_ERR_DEGENERATE);
    }
    printf("refine_start: camera 2 at camera 1's centre: %s\n",
           tft_strerror(rc));
    fflush(stdout);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* Current residuals (tft_get_residuals, linear kind: the start). */
static void start_residuals(const tft_problem *p, double *pr, double *lr)
{
    ck_assert_int_eq(tft_get_residuals(p, TFT_RESIDUALS_LINEAR, pr, lr),
                     TFT_OK);
}

/* The caller's structure, in the frame of the cameras given (any scale
 * and sign of the homogeneous vectors), replaces the triangulated one:
 * a shifted copy shows in the residuals, the true one (scaled) has
 * none, and refinement from the shifted one returns to zero. */
START_TEST(test_caller_structure)
{
    tfs_scene s, moved;
    tft_problem *p;
    double pr, lr;
    size_t i;
    ts_scene(&s, 9, 5, 903);
    ts_scene_copy(&s, &moved);
    for (i = 0; i < s.n_points; i++)
        moved.X[4 * i] += 0.05;
    for (i = 0; i < s.n_lines; i++)
        moved.L[8 * i + 5] -= 0.05;
    p = ts_problem(&s);
    ck_assert_int_eq(tft_set_points_h(p, s.X), TFT_ERR_NOT_SOLVED);
    ck_assert_int_eq(tft_set_lines_h(p, s.L), TFT_ERR_NOT_SOLVED);
    set_cameras_ok(p, s.P);
    ck_assert_int_eq(tft_set_points_h(p, moved.X), TFT_OK);
    ck_assert_int_eq(tft_set_lines_h(p, moved.L), TFT_OK);
    start_residuals(p, &pr, &lr);
    ck_assert_msg(pr > 1 && lr > 1, "moved structure %g %g px", pr, lr);
    tr_refine(p);
    ck_assert_double_lt(tr_info(p, TFT_INFO_FINAL_COST), 1e-14);
    for (i = 0; i < 4 * s.n_points; i++)
        s.X[i] *= -3.0;
    for (i = 0; i < 4; i++)
        s.L[i] *= 0.25;
    set_cameras_ok(p, s.P);
    ck_assert_int_eq(tft_set_points_h(p, moved.X), TFT_OK);
    ck_assert_int_eq(tft_set_points_h(p, s.X), TFT_OK);
    ck_assert_int_eq(tft_set_lines_h(p, s.L), TFT_OK);
    start_residuals(p, &pr, &lr);
    ck_assert_msg(pr < 1e-8 && lr < 1e-8, "given structure %g %g", pr, lr);
    ck_assert_double_lt(tr_pixel_cost(p, &s), 1e-14);
    tft_problem_destroy(p);
    tfs_scene_free(&moved);
    tfs_scene_free(&s);
}
END_TEST

/* Bad structure: NULL, NaN, a zero vector, a line of one point; nothing
 * changes. */
START_TEST(test_bad_structure)
{
    tfs_scene s;
    tft_problem *p;
    double c0, X[4 * 9], L[8 * 5];
    ts_scene(&s, 9, 5, 904);
    tfs_scene_add_noise(&s, 1.0, 905);
    p = ts_problem(&s);
    ts_solve(p);
    c0 = tr_rms_cost(p, TFT_RESIDUALS_LINEAR);
    ck_assert_int_eq(tft_set_points_h(p, NULL), TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_set_lines_h(p, NULL), TFT_ERR_INVALID_ARGUMENT);
    memcpy(X, s.X, sizeof X);
    memcpy(L, s.L, sizeof L);
    X[4 * 8 + 2] = NAN;
    L[8 * 4 + 7] = -INFINITY;
    ck_assert_int_eq(tft_set_points_h(p, X), TFT_ERR_NONFINITE);
    ck_assert_int_eq(tft_set_lines_h(p, L), TFT_ERR_NONFINITE);
    memset(X + 4 * 8, 0, 4 * sizeof(double));
    memset(L + 8 * 4 + 4, 0, 4 * sizeof(double));
    ck_assert_int_eq(tft_set_points_h(p, X), TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_set_lines_h(p, L), TFT_ERR_INVALID_ARGUMENT);
    memcpy(L, s.L, sizeof L); /* line 3's second point = -2 x its first */
    for (int k = 0; k < 4; k++)
        L[8 * 3 + 4 + k] = -2.0 * L[8 * 3 + k];
    ck_assert_int_eq(tft_set_lines_h(p, L), TFT_ERR_INVALID_ARGUMENT);
    ck_assert_ptr_nonnull(strstr(tft_errmsg(p), "two points coincide"));
    ck_assert_double_eq(tr_rms_cost(p, TFT_RESIDUALS_LINEAR), c0);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* Final cost of refining from the linear solution. */
static double refine_from_linear(const tfs_scene *s, double T[27])
{
    tft_problem *p = ts_problem(s);
    double c;
    ts_solve(p);
    tr_refine(p);
    c = tr_info(p, TFT_INFO_FINAL_COST);
    ck_assert_int_eq(tft_get_tensor(p, T), TFT_OK);
    tft_problem_destroy(p);
    return c;
}

/* The same from perturbed true cameras (structure triangulated from them,
 * kind 0) or perturbed true cameras and structure (kind 1). */
static double refine_from_truth(const tfs_scene *s, int kind, tfs_rng *r,
                                double T[27])
{
    tfs_scene c;
    tft_problem *p = ts_problem(s);
    double cost;
    int v;
    ts_scene_copy(s, &c);
    for (v = 0; v < 3; v++)
        perturb(c.P + 12 * v, 12, 1e-3, r);
    set_cameras_ok(p, c.P);
    if (kind == 1) {
        perturb(c.X, 4 * c.n_points, 1e-3, r);
        perturb(c.L, 8 * c.n_lines, 1e-3, r);
        ck_assert_int_eq(tft_set_points_h(p, c.X), TFT_OK);
        if (c.n_lines)
            ck_assert_int_eq(tft_set_lines_h(p, c.L), TFT_OK);
    }
    tr_refine(p);
    cost = tr_info(p, TFT_INFO_FINAL_COST);
    ck_assert_double_le(cost, tr_info(p, TFT_INFO_INITIAL_COST));
    ck_assert_int_eq(tft_get_tensor(p, T), TFT_OK);
    tft_problem_destroy(p);
    tfs_scene_free(&c);
    return cost;
}

/* Loop index: scene (50 points; 20 points + 20 lines) x start kind. */
START_TEST(test_perturbed_truth_same_optimum)
{
    tfs_rng r;
    double worst = 0, tworst = 0;
    int t;
    tfs_rng_seed(&r, 906 + (uint64_t)_i);
    for (t = 0; t < 5; t++) {
        tfs_scene s;
        double Ta[27], Tb[27], a, b;
        unsigned long seed = 910 + 10 * (unsigned long)_i + (unsigned long)t;
        ts_scene(&s, _i / 2 ? 20 : 50, _i / 2 ? 20 : 0, seed);
        tfs_scene_add_noise(&s, 1.0 + t, seed + 1);
        a = refine_from_linear(&s, Ta);
        b = refine_from_truth(&s, _i % 2, &r, Tb);
        worst = fmax(worst, tr_rel(a, b));
        tworst = fmax(tworst, tg_diff_projective(Ta, Tb, 27));
        tfs_scene_free(&s);
    }
    printf("refine_start: %s, start %s: final costs differ by %.2e "
           "(relative), tensors by %.2e\n", _i / 2 ? "20 points + 20 lines"
           : "50 points", _i % 2 ? "perturbed cameras + structure"
           : "perturbed cameras", worst, tworst);
    fflush(stdout);
    ck_assert_double_lt(worst, 1e-8);
    ck_assert_double_lt(tworst, 1e-5);
}
END_TEST

Suite *refine_start_suite(void)
{
    Suite *s = suite_create("refine_start");
    TCase *tc = tcase_create("caller-supplied start");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_test(tc, test_true_cameras_exact);
    tcase_add_test(tc, test_bad_cameras);
    tcase_add_test(tc, test_coincident_centres);
    tcase_add_test(tc, test_caller_structure);
    tcase_add_test(tc, test_bad_structure);
    tcase_add_loop_test(tc, test_perturbed_truth_same_optimum, 0, 4);
    suite_add_tcase(s, tc);
    return s;
}
