/*
 * check_covariance_api.c - the exact codes of tft_covariance_size,
 * tft_get_covariance and tft_transfer_point_cov: bad arguments, dead
 * handles, no refinement (before one, after the solution changed, a
 * robust solve without refinement), quantities at infinity, no
 * redundancy to estimate sigma, degenerate transfers.
 */
#include <math.h>
#include <string.h>
#include "suites.h"
#include "api/handle.h"
#include "tcov.h"
#include "tgeom.h"
#include "trefine.h"
#include "tscene.h"

static const size_t expected_sizes[8] = {0, 729, 4, 4, 576, 9, 1, 1};

START_TEST(test_sizes)
{
    size_t c = 99;
    for (int k = TFT_COV_TENSOR; k <= TFT_COV_SIGMA_ESTIMATED; k++) {
        ck_assert_int_eq(tft_covariance_size(k, &c), TFT_OK);
        ck_assert_uint_eq(c, expected_sizes[k]);
    }
    ck_assert_int_eq(tft_covariance_size(TFT_COV_TENSOR, NULL),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_covariance_size(0, &c), TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_covariance_size(8, &c), TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_covariance_size(-1, &c), TFT_ERR_INVALID_ARGUMENT);
}
END_TEST

/* Loop index: a zeroed and a destroyed-looking handle. */
START_TEST(test_bad_handles)
{
    struct tft_problem fake;
    double out[4], x[2] = {1, 2};
    memset(&fake, 0, sizeof fake);
    fake.magic = _i ? TFTI_DEAD : 0u;
    ck_assert_int_eq(tft_get_covariance(&fake, TFT_COV_E21, 0, out),
                     TFT_ERR_MISUSE);
    ck_assert_int_eq(tft_transfer_point_cov(&fake, x, x, NULL, x, out),
                     TFT_ERR_MISUSE);
    ck_assert_int_eq(tft_get_covariance(NULL, TFT_COV_E21, 0, out),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_transfer_point_cov(NULL, x, x, NULL, x, out),
                     TFT_ERR_INVALID_ARGUMENT);
}
END_TEST

static void expect(tft_problem *p, int kind, size_t index, int code)
{
    double out[729];
    int rc = tft_get_covariance(p, kind, index, out);
    ck_assert_msg(rc == code, "kind %d index %zu: %d (%s), expected %d",
                  kind, index, rc, tft_errmsg(p), code);
    if (code != TFT_OK)
        ck_assert(tft_errmsg(p)[0] != '\0');
}

/* Arguments first, then the state: no refinement of this solution. */
START_TEST(test_arguments_and_state)
{
    tfs_scene s;
    double X[4 * 30];
    ts_scene(&s, 30, 3, 1500);
    tfs_scene_add_noise(&s, 1.0, 1501);
    tft_problem *p = ts_problem(&s);
    ck_assert_int_eq(tft_get_covariance(p, TFT_COV_TENSOR, 0, NULL),
                     TFT_ERR_INVALID_ARGUMENT);
    expect(p, 0, 0, TFT_ERR_INVALID_ARGUMENT);
    expect(p, TFT_COV_SIGMA_ESTIMATED + 1, 0, TFT_ERR_INVALID_ARGUMENT);
    expect(p, TFT_COV_POINT, 30, TFT_ERR_INVALID_ARGUMENT);
    expect(p, TFT_COV_TENSOR, 1, TFT_ERR_INVALID_ARGUMENT);
    expect(p, TFT_COV_TENSOR, 0, TFT_ERR_NOT_SOLVED);
    ts_solve(p);
    expect(p, TFT_COV_TENSOR, 0, TFT_ERR_NOT_SOLVED);
    expect(p, TFT_COV_POINT, 29, TFT_ERR_NOT_SOLVED);
    tr_refine(p);
    for (int k = TFT_COV_TENSOR; k <= TFT_COV_SIGMA_ESTIMATED; k++)
        expect(p, k, k == TFT_COV_POINT ? 29 : 0, TFT_OK);
    expect(p, TFT_COV_POINT, 30, TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_get_points_h(p, X), TFT_OK);
    ck_assert_int_eq(tft_set_points_h(p, X), TFT_OK);
    expect(p, TFT_COV_TENSOR, 0, TFT_ERR_NOT_SOLVED);
    tr_refine(p);
    expect(p, TFT_COV_TENSOR, 0, TFT_OK);
    ck_assert_int_eq(tft_refine(p), TFT_OK); /* a new solution: still OK */
    expect(p, TFT_COV_CAMERAS, 0, TFT_OK);
    ck_assert_int_eq(tft_add_point(p, s.pts), TFT_OK);
    expect(p, TFT_COV_TENSOR, 0, TFT_ERR_NOT_SOLVED);
    ts_option(p, TFT_OPT_MAX_ITERATIONS, 0); /* a robust solve, no refine */
    int rc = tft_solve_robust(p, 3.0, 0.99, 1502);
    ck_assert_msg(rc == TFT_OK, "robust: %d %s", rc, tft_errmsg(p));
    expect(p, TFT_COV_TENSOR, 0, TFT_ERR_NOT_SOLVED);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* A noise-free scene refined from its truth (cameras centres c). */
static tft_problem *at_truth(tfs_scene *s, size_t n, size_t m,
                             const double c[3][3])
{
    tc_rig_scene(s, n, m, 1510, c);
    tft_problem *p = ts_problem(s);
    ck_assert_int_eq(tft_set_cameras(p, s->P), TFT_OK);
    ck_assert_int_eq(tft_set_points_h(p, s->X), TFT_OK);
    ck_assert_int_eq(tft_set_lines_h(p, s->L), TFT_OK);
    tr_refine(p);
    return p;
}

/* e21 at infinity: camera 2 moved parallel to camera 1's image plane. A
 * point at infinity. Both have TFT_ERR_AT_INFINITY; e31 is finite. */
START_TEST(test_at_infinity)
{
    static const double c[3][3] = {{0, 0, 0}, {0.5, 0, 0}, {0.2, 0.3, 1}};
    tfs_scene s;
    double e21[3], e31[3], X[4 * 12];
    tft_problem *p = at_truth(&s, 12, 2, c);
    ts_option(p, TFT_OPT_NOISE_SIGMA, 1.0);
    ck_assert_int_eq(tft_get_epipoles(p, e21, e31), TFT_OK);
    ck_assert_double_lt(fabs(e21[2]), 1e-12); /* the rule of infinity */
    expect(p, TFT_COV_E21, 0, TFT_ERR_AT_INFINITY);
    expect(p, TFT_COV_E31, 0, TFT_OK);
    ck_assert_int_eq(tft_status_base(TFT_ERR_AT_INFINITY),
                     TFT_ERR_AT_INFINITY);
    ck_assert_str_eq(tft_strerror(TFT_ERR_AT_INFINITY),
                     "at infinity: no covariance in pixels or coordinates");
    ck_assert_int_eq(tft_get_points_h(p, X), TFT_OK);
    double d[4] = {0.1, 0.05, 1.0, 0.0}; /* a direction, seen exactly */
    memcpy(X, d, sizeof d);
    ck_assert_int_eq(tft_get_cameras(p, s.P), TFT_OK);
    for (int v = 0; v < 3; v++)
        tg_project(s.P + 12 * v, d, s.pts + 2 * v);
    tft_problem *q = ts_problem(&s);
    ts_option(q, TFT_OPT_NOISE_SIGMA, 1.0);
    ck_assert_int_eq(tft_set_cameras(q, s.P), TFT_OK);
    ck_assert_int_eq(tft_set_points_h(q, X), TFT_OK);
    tr_refine(q);
    unsigned char finite[12];
    ck_assert_int_eq(tft_get_points(q, X, finite), TFT_OK);
    ck_assert_int_eq(finite[0], 0);
    expect(q, TFT_COV_POINT, 0, TFT_ERR_AT_INFINITY);
    expect(q, TFT_COV_POINT, 1, TFT_OK);
    tft_problem_destroy(p);
    tft_problem_destroy(q);
    tfs_scene_free(&s);
}
END_TEST

/* 3 points from given cameras: N - d = 9 - 27 < 0, sigma cannot be
 * estimated (a given one still works: the pseudo-inverse). */
START_TEST(test_no_redundancy)
{
    static const double c[3][3] = {{0, 0, 0}, {0.3, 0, 0.5}, {0, 0.3, 1}};
    tfs_scene s;
    tft_problem *p = at_truth(&s, 3, 0, c);
    expect(p, TFT_COV_SIGMA_ESTIMATED, 0, TFT_ERR_TOO_FEW);
    expect(p, TFT_COV_TENSOR, 0, TFT_ERR_TOO_FEW);
    ts_option(p, TFT_OPT_NOISE_SIGMA, 1.0);
    expect(p, TFT_COV_TENSOR, 0, TFT_OK);
    expect(p, TFT_COV_SIGMA_ESTIMATED, 0, TFT_ERR_TOO_FEW);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

START_TEST(test_transfer_codes)
{
    static const double c[3][3] = {{0, 0, 0}, {0.3, 0, 0.5}, {0, 0.3, 1}};
    tfs_scene s;
    double x1[2] = {300, 280}, x2[2] = {310, 270}, x3[2], c3[4], T[27];
    double cov[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    double nan_x[2] = {NAN, 1}, P[36], C2[4], e12[3], e21[3], e31[3];
    tc_rig_scene(&s, 12, 0, 1520, c);
    tfs_scene_add_noise(&s, 1.0, 1521);
    tft_problem *p = ts_problem(&s);
    ck_assert_int_eq(tft_transfer_point_cov(p, NULL, x2, NULL, x3, c3),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_transfer_point_cov(p, x1, x2, NULL, x3, NULL),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_transfer_point_cov(p, nan_x, x2, NULL, x3, c3),
                     TFT_ERR_NONFINITE);
    cov[5] = NAN;
    ck_assert_int_eq(tft_transfer_point_cov(p, x1, x2, cov, x3, c3),
                     TFT_ERR_NONFINITE);
    cov[5] = -1;
    ck_assert_int_eq(tft_transfer_point_cov(p, x1, x2, cov, x3, c3),
                     TFT_ERR_INVALID_ARGUMENT);
    cov[5] = 1, cov[1] = 0.5;
    ck_assert_int_eq(tft_transfer_point_cov(p, x1, x2, cov, x3, c3),
                     TFT_ERR_INVALID_ARGUMENT);
    cov[4] = 0.5;
    ck_assert_int_eq(tft_transfer_point_cov(p, x1, x2, cov, x3, c3),
                     TFT_ERR_NOT_SOLVED);
    ts_solve(p);
    tr_refine(p);
    ck_assert_int_eq(tft_transfer_point_cov(p, x1, x2, cov, x3, c3),
                     TFT_OK);
    /* x1, x2 the epipoles e12, e21: the transfer is undefined */
    ck_assert_int_eq(tft_get_cameras(p, P), TFT_OK);
    ck_assert_int_eq(tft_get_tensor(p, T), TFT_OK);
    ck_assert_int_eq(tft_get_epipoles(p, e21, e31), TFT_OK);
    tg_camera_centre(P + 12, C2);
    tg_project(P, C2, e12);
    ck_assert_int_eq(tft_transfer_point(T, e12, e21, x3),
                     TFT_ERR_DEGENERATE);
    ck_assert_int_eq(tft_transfer_point_cov(p, e12, e21, NULL, x3, c3),
                     TFT_ERR_DEGENERATE);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

Suite *covariance_api_suite(void)
{
    Suite *s = suite_create("covariance_api");
    TCase *tc = tcase_create("codes");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_test(tc, test_sizes);
    tcase_add_loop_test(tc, test_bad_handles, 0, 2);
    tcase_add_test(tc, test_arguments_and_state);
    tcase_add_test(tc, test_at_infinity);
    tcase_add_test(tc, test_no_redundancy);
    tcase_add_test(tc, test_transfer_codes);
    suite_add_tcase(s, tc);
    return s;
}
