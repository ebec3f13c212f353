/*
 * check_solve.c - tft_solve end to end on exact data: every output must be
 * exact (tensors to 1e-9 on the unit sphere, residuals below 1e-8 px) for
 * minimal and large mixes of points and lines, every equation mode and
 * every camera method.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "suites.h"
#include "tgeom.h"
#include "tscene.h"

#define TENSOR_TOL 1e-9
#define PIXEL_TOL 1e-8

static const size_t mixes[][2] = {{7, 0}, {0, 13}, {3, 7}, {100, 50}};
#define N_MIXES 4
#define N_SEEDS 3

static void assert_tensor_exact(const double *T, const double *Ttrue,
                                const char *what)
{
    double d = tg_max_abs_diff(T, Ttrue, 27), big = 0.0;
    int k;
    for (k = 0; k < 27; k++)
        if (fabs(T[k]) > fabs(big))
            big = T[k];
    ck_assert_double_le(fabs(tg_norm(T, 27) - 1.0), 1e-12);
    ck_assert_double_gt(big, 0.0);
    ck_assert_msg(d <= TENSOR_TOL, "%s differs from the true tensor by %g",
                  what, d);
}

static void assert_residuals(const tft_problem *p, const tfs_scene *s)
{
    double pr, lr, *fp = malloc((s->n_points + 1) * sizeof *fp);
    double *fl = malloc((s->n_lines + 1) * sizeof *fl);
    size_t i;
    ck_assert(fp && fl);
    ck_assert_int_eq(tft_get_residuals(p, TFT_RESIDUALS_LINEAR, &pr, &lr),
                     TFT_OK);
    ck_assert_double_le(pr, PIXEL_TOL);
    ck_assert_double_le(lr, PIXEL_TOL);
    ck_assert(pr >= 0.0 && lr >= 0.0);
    ck_assert_int_eq(tft_get_feature_residuals(p, fp, fl), TFT_OK);
    for (i = 0; i < s->n_points; i++)
        ck_assert(fp[i] >= 0.0 && fp[i] <= PIXEL_TOL);
    for (i = 0; i < s->n_lines; i++)
        ck_assert(fl[i] >= 0.0 && fl[i] <= PIXEL_TOL);
    free(fp);
    free(fl);
}

/* P1 = [I | 0], unit P2 and P3, whose tensor is the returned tensor. */
static void assert_cameras(const tft_problem *p, double P[36])
{
    const double I[12] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
    double T[27], Tc[27];
    ck_assert_int_eq(tft_get_cameras(p, P), TFT_OK);
    ck_assert_double_le(tg_max_abs_diff(P, I, 12), 1e-12);
    ck_assert_double_le(fabs(tg_norm(P + 12, 12) - 1.0), 1e-12);
    ck_assert_double_le(fabs(tg_norm(P + 24, 12) - 1.0), 1e-12);
    ck_assert_int_eq(tft_get_tensor(p, T), TFT_OK);
    ck_assert(tg_tensor_of_cameras(P, Tc));
    ck_assert_double_le(tg_max_abs_diff(T, Tc, 27), TENSOR_TOL);
}

/* Reconstructed points reproject onto the measurements; the Euclidean
 * getter agrees with the homogeneous one. */
static void assert_points(const tft_problem *p, const tfs_scene *s,
                          const double P[36])
{
    size_t n = s->n_points, i;
    double *X = malloc((4 * n + 1) * sizeof *X);
    double *E = malloc((3 * n + 1) * sizeof *E);
    unsigned char *fin = malloc(n + 1);
    int v, k;
    ck_assert(X && E && fin);
    ck_assert_int_eq(tft_get_points_h(p, X), TFT_OK);
    ck_assert_int_eq(tft_get_points(p, E, fin), TFT_OK);
    for (i = 0; i < n; i++) {
        ck_assert_double_le(fabs(tg_norm(X + 4 * i, 4) - 1.0), 1e-12);
        ck_assert_double_ge(X[4 * i + 3], 0.0);
        ck_assert_int_eq(fin[i], 1);
        for (k = 0; k < 3; k++)
            ck_assert_double_le(fabs(E[3 * i + k] - X[4 * i + k] / X[4 * i + 3]),
                                1e-9 * (1.0 + fabs(E[3 * i + k])));
        for (v = 0; v < 3; v++) {
            double xy[2];
            tg_project(P + 12 * v, X + 4 * i, xy);
            ck_assert_double_le(tg_dist2d(xy, s->pts + 6 * i + 2 * v),
                                PIXEL_TOL);
        }
    }
    free(X);
    free(E);
    free(fin);
}

/* Reconstructed lines reproject through every measured endpoint, and
 * their two points project onto view 1's endpoints. */
static void assert_line_geometry(const double *L, const tfs_scene *s,
                                 const double P[36], size_t j)
{
    const double *seg = s->segs + 12 * j;
    double l[3], xy[2];
    int v, e;
    for (v = 0; v < 3; v++) {
        tg_project_line(P + 12 * v, L, L + 4, l);
        for (e = 0; e < 2; e++)
            ck_assert_double_le(tg_point_line_dist(l, seg + 4 * v + 2 * e),
                                PIXEL_TOL);
    }
    for (e = 0; e < 2; e++) {
        tg_project(P, L + 4 * e, xy);
        ck_assert_double_le(tg_dist2d(xy, seg + 2 * e), PIXEL_TOL);
    }
}

static void assert_lines(const tft_problem *p, const tfs_scene *s,
                         const double P[36])
{
    size_t m = s->n_lines, j;
    double *L = malloc((8 * m + 1) * sizeof *L);
    double *E = malloc((6 * m + 1) * sizeof *E);
    int e, k;
    ck_assert(L && E);
    ck_assert_int_eq(tft_get_lines_h(p, L), TFT_OK);
    ck_assert_int_eq(tft_get_lines(p, E), TFT_OK);
    for (j = 0; j < m; j++) {
        for (e = 0; e < 2; e++) {
            const double *X = L + 8 * j + 4 * e;
            ck_assert_double_le(fabs(tg_norm(X, 4) - 1.0), 1e-12);
            for (k = 0; k < 3; k++)
                ck_assert_double_le(fabs(E[6 * j + 3 * e + k] - X[k] / X[3]),
                                    1e-9 * (1.0 + fabs(X[k] / X[3])));
        }
        assert_line_geometry(L + 8 * j, s, P, j);
    }
    free(L);
    free(E);
}

/* Transfer with the returned tensor (eqs. 7 and 4, independent of the
 * core: tgeom.c) reproduces the measurements. */
static void assert_transfer(const double T[27], const tfs_scene *s)
{
    size_t i;
    for (i = 0; i < s->n_points; i++) {
        const double *x = s->pts + 6 * i;
        double x3[2];
        ck_assert(tg_transfer_point(T, x, x + 2, x3));
        ck_assert_double_le(tg_dist2d(x3, x + 4), PIXEL_TOL);
    }
    for (i = 0; i < s->n_lines; i++) {
        const double *g = s->segs + 12 * i;
        double l1[3], l2[3], l3[3];
        tg_line_through(g + 4, g + 6, l2);
        tg_line_through(g + 8, g + 10, l3);
        tg_transfer_line(T, l2, l3, l1);
        ck_assert_double_le(tg_point_line_dist(l1, g), PIXEL_TOL);
        ck_assert_double_le(tg_point_line_dist(l1, g + 2), PIXEL_TOL);
    }
}

static double epi_dist(const double F[9], const double *x, const double *xp)
{
    double h[3] = {x[0], x[1], 1.0}, l[3];
    tg_matmul(F, h, 3, 3, 1, l);
    return tg_point_line_dist(l, xp);
}

/* Epipoles are the images of camera 1's true centre; F21, F31 hold on
 * every point correspondence. */
static void assert_two_view(const tft_problem *p, const tfs_scene *s)
{
    double e[2][3], F[2][9], C1[4], te[3];
    size_t i;
    int v;
    ck_assert_int_eq(tft_get_epipoles(p, e[0], e[1]), TFT_OK);
    ck_assert_int_eq(tft_get_fundamental(p, F[0], F[1]), TFT_OK);
    tg_camera_centre(s->P, C1);
    for (v = 0; v < 2; v++) {
        tg_project_h(s->P + 12 * (v + 1), C1, te);
        ck_assert_msg(tg_diff_projective(e[v], te, 3) <= TENSOR_TOL,
                      "e%d1 off by %g", v + 2,
                      tg_diff_projective(e[v], te, 3));
        ck_assert_double_le(fabs(tg_norm(F[v], 9) - 1.0), 1e-12);
        for (i = 0; i < s->n_points; i++)
            ck_assert_double_le(epi_dist(F[v], s->pts + 6 * i,
                                         s->pts + 6 * i + 2 * (v + 1)),
                                PIXEL_TOL);
    }
}

static void assert_singular_values(const tft_problem *p)
{
    double sv[27];
    int k;
    ck_assert_int_eq(tft_get_singular_values(p, sv), TFT_OK);
    for (k = 1; k < 27; k++)
        ck_assert_double_ge(sv[k - 1], sv[k]);
    ck_assert_double_ge(sv[26], 0.0);
    ck_assert_double_le(sv[26], 1e-10 * sv[0]); /* exact: a null vector */
    ck_assert_double_gt(sv[25], 1e-8 * sv[0]);  /* and only one */
}

/* Everything the handle returns, checked against the scene. */
static void assert_exact_solution(const tft_problem *p, const tfs_scene *s)
{
    double T[27], Tl[27], Tt[27], P[36];
    ts_true_tensor(s, Tt);
    ck_assert_int_eq(tft_get_tensor(p, T), TFT_OK);
    ck_assert_int_eq(tft_get_tensor_linear(p, Tl), TFT_OK);
    assert_tensor_exact(T, Tt, "tensor");
    assert_tensor_exact(Tl, Tt, "tensor_linear");
    assert_singular_values(p);
    assert_residuals(p, s);
    assert_cameras(p, P);
    if (s->n_points)
        assert_points(p, s, P);
    if (s->n_lines)
        assert_lines(p, s, P);
    assert_transfer(T, s);
    assert_two_view(p, s);
}

/* Loop: mixes 7 p, 13 l, 3 p + 7 l, 100 p + 50 l, N_SEEDS seeds each. */
START_TEST(test_exact_mixes)
{
    const size_t *mix = mixes[_i % N_MIXES];
    tfs_scene s;
    tft_problem *p;
    ts_scene(&s, mix[0], mix[1], 100u + (unsigned long)_i);
    p = ts_problem(&s);
    ts_solve(p);
    assert_exact_solution(p, &s);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* Loop: camera methods {recompute, closed form, direct} (the build's:
 * TS_CAMERA_METHODS) x equations {9, 4} x 2 scenes. */
START_TEST(test_exact_modes)
{
    const int methods[3] = {TFT_CAMERAS_RECOMPUTE, TFT_CAMERAS_CLOSED_FORM,
                            TFT_CAMERAS_DIRECT};
    int method = methods[_i / 4], eq = _i % 2 ? 4 : 9;
    tfs_scene s;
    tft_problem *p;
    if ((_i / 2) % 2)
        ts_scene(&s, 7, 0, 300u + (unsigned long)_i);
    else
        ts_scene(&s, 10, 10, 300u + (unsigned long)_i);
    p = ts_problem(&s);
    ts_option(p, TFT_OPT_EQUATIONS_PER_POINT, eq);
    ts_option(p, TFT_OPT_CAMERA_METHOD, method);
    ts_solve(p);
    assert_exact_solution(p, &s);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* Section 4's re-weighting of line equations leaves exact data exact. */
START_TEST(test_exact_reweight)
{
    tfs_scene s;
    tft_problem *p;
    ts_scene(&s, _i % 2 ? 3 : 0, _i % 2 ? 7 : 20, 500u + (unsigned long)_i);
    p = ts_problem(&s);
    ts_option(p, TFT_OPT_LINE_REWEIGHT, 3);
    ts_solve(p);
    assert_exact_solution(p, &s);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* The house scene (points and lines sharing corners) is exact too. */
START_TEST(test_exact_house)
{
    tfs_scene s;
    tft_problem *p;
    ck_assert_int_eq(tfs_scene_house(&s, (uint64_t)_i), 0);
    p = ts_problem(&s);
    ts_solve(p);
    assert_exact_solution(p, &s);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

/* Solving twice gives the same answer bit for bit, and a solve after more
 * input reflects the new input (results are not stale). */
START_TEST(test_resolve)
{
    tfs_scene s;
    tft_problem *p;
    double T1[27], T2[27];
    size_t n;
    ts_scene(&s, 12, 0, 77);
    p = ts_problem(&s);
    ts_solve(p);
    ck_assert_int_eq(tft_get_tensor(p, T1), TFT_OK);
    ts_solve(p);
    ck_assert_int_eq(tft_get_tensor(p, T2), TFT_OK);
    ck_assert(memcmp(T1, T2, sizeof T1) == 0);
    ck_assert_int_eq(tft_problem_clear(p), TFT_OK);
    ck_assert_int_eq(tft_point_count(p, &n), TFT_OK);
    ck_assert_uint_eq(n, 0);
    ck_assert_int_eq(tft_get_tensor(p, T2), TFT_ERR_NOT_SOLVED);
    ck_assert_int_eq(tft_add_points(p, s.pts, 8), TFT_OK);
    ts_solve(p);
    ck_assert_int_eq(tft_get_tensor(p, T2), TFT_OK);
    ck_assert_double_le(tg_max_abs_diff(T1, T2, 27), TENSOR_TOL);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

Suite *solve_suite(void)
{
    Suite *s = suite_create("solve");
    TCase *tc = tcase_create("exact");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_exact_mixes, 0, N_MIXES * N_SEEDS);
    tcase_add_loop_test(tc, test_exact_modes, 0, 4 * TS_CAMERA_METHODS);
    if (TS_FULL) /* no re-weighting in the minimal core */
        tcase_add_loop_test(tc, test_exact_reweight, 0, 4);
    tcase_add_loop_test(tc, test_exact_house, 0, 3);
    tcase_add_test(tc, test_resolve);
    suite_add_tcase(s, tc);
    return s;
}
