/*
 * check_line_points.c - lines given by many points (Appendix C): the
 * reduction to two weighted points preserves the sum of squared distances
 * to every line, exact collinear points give the tensor of the segment
 * through them, and a line's residual is the RMS distance of its points.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "suites.h"
#include "api/handle.h"
#include "tgeom.h"
#include "tscene.h"

#define MAXPTS 16

/* Points of one line correspondence: view v has n[v] points in xy[v]. */
typedef struct line_pts {
    double xy[3][2 * MAXPTS];
    size_t n[3];
} line_pts;

/* n points along segment g (xa ya xb yb): the two ends first, then
 * random interior ones, each moved by N(0, sigma^2) per coordinate. */
static void sample_segment(tfs_rng *r, const double g[4], size_t n,
                           double sigma, double *xy)
{
    size_t k;
    for (k = 0; k < n; k++) {
        double t = k < 2 ? (double)k : tfs_rng_uniform(r);
        xy[2 * k] = g[0] + t * (g[2] - g[0]) + sigma * tfs_rng_normal(r);
        xy[2 * k + 1] = g[1] + t * (g[3] - g[1]) + sigma * tfs_rng_normal(r);
    }
}

static void sample_line(tfs_rng *r, const double seg[12], double sigma,
                        line_pts *lp)
{
    int v;
    for (v = 0; v < 3; v++) {
        lp->n[v] = 3 + tfs_rng_next(r) % (MAXPTS - 2);
        sample_segment(r, seg + 4 * v, lp->n[v], sigma, lp->xy[v]);
    }
}

static void add_line_pts(tft_problem *p, const line_pts *lp)
{
    const double *pts[3] = {lp->xy[0], lp->xy[1], lp->xy[2]};
    ck_assert_int_eq(ts_add_line_points(p, pts, lp->n), TFT_OK);
}

/* Appendix C identity, directly on the internal reduction: for random
 * lines with l1^2 + l2^2 = 1, sum (u.l)^2 = xi0 + (q0.l)^2 + (q1.l)^2. */
static void check_reduction_identity(int set)
{
    tfs_rng r;
    double xy[2 * MAXPTS], q[2][3], xi0, ends[4], seg[4];
    size_t n, k;
    int t;
    tfs_rng_seed(&r, 600u + (uint64_t)set);
    n = 2 + (size_t)set % (MAXPTS - 1);
    for (k = 0; k < 4; k++)
        seg[k] = tfs_rng_range(&r, 50.0, 550.0);
    sample_segment(&r, seg, n, set % 3 ? 2.0 : 0.0, xy);
    ck_assert_int_eq(tfti_line_view_from_points(xy, n, q, &xi0, ends), TFT_OK);
    ck_assert_double_ge(xi0, -1e-9);
    for (t = 0; t < 50; t++) {
        double a = tfs_rng_range(&r, 0.0, 6.283185307179586), sum = 0.0;
        double l[3] = {cos(a), sin(a), -tfs_rng_range(&r, -100.0, 700.0)};
        double red = xi0 + pow(tg_dot(q[0], l, 3), 2) +
                     pow(tg_dot(q[1], l, 3), 2);
        for (k = 0; k < n; k++) {
            double u[3] = {xy[2 * k], xy[2 * k + 1], 1.0};
            sum += pow(tg_dot(u, l, 3), 2);
        }
        ck_assert_msg(fabs(red - sum) <= 1e-9 * (sum + 1.0),
                      "n = %zu: reduced %.17g, direct %.17g", n, red, sum);
    }
}

/* Loop: five point sets per iteration, of 2 to 16 points. */
START_TEST(test_reduction_identity)
{
    int k;
    for (k = 5 * _i; k < 5 * _i + 5; k++)
        check_reduction_identity(k);
}
END_TEST

/* The reconstructed lines of p project, in view 1, onto the ends of the
 * scene's view-1 segments (in either order: the order of the extreme
 * points along a fitted line is not specified), and through the
 * endpoints of views 2 and 3. */
static void assert_lines_on_segments(const tft_problem *p, const tfs_scene *s)
{
    double P[36], *L = malloc(8 * s->n_lines * sizeof *L);
    size_t j;
    ck_assert_ptr_nonnull(L);
    ck_assert_int_eq(tft_get_cameras(p, P), TFT_OK);
    ck_assert_int_eq(tft_get_lines_h(p, L), TFT_OK);
    for (j = 0; j < s->n_lines; j++) {
        const double *g = s->segs + 12 * j;
        double a[2], b[2], l[3], d;
        int v;
        tg_project(P, L + 8 * j, a);
        tg_project(P, L + 8 * j + 4, b);
        d = fmax(tg_dist2d(a, g), tg_dist2d(b, g + 2));
        d = fmin(d, fmax(tg_dist2d(a, g + 2), tg_dist2d(b, g)));
        ck_assert_msg(d <= 1e-8, "line %zu: ends %g px off", j, d);
        for (v = 1; v < 3; v++) {
            tg_project_line(P + 12 * v, L + 8 * j, L + 8 * j + 4, l);
            ck_assert_double_le(tg_point_line_dist(l, g + 4 * v), 1e-8);
            ck_assert_double_le(tg_point_line_dist(l, g + 4 * v + 2), 1e-8);
        }
    }
    free(L);
}

/* Exact collinear points per view give the tensor of the segment through
 * the extreme ones (and of the true cameras), and the same 3D lines. */
START_TEST(test_exact_points_equal_segment)
{
    tfs_scene s;
    tft_problem *a, *b;
    tfs_rng r;
    double Ta[27], Tb[27], Tt[27];
    size_t j;
    ts_scene(&s, 4, 10, 700u + (unsigned long)_i);
    tfs_rng_seed(&r, 701u + (uint64_t)_i);
    ck_assert_int_eq(tft_problem_create(&a), TFT_OK);
    ck_assert_int_eq(tft_add_points(a, s.pts, s.n_points), TFT_OK);
    for (j = 0; j < s.n_lines; j++) {
        line_pts lp;
        sample_line(&r, s.segs + 12 * j, 0.0, &lp);
        add_line_pts(a, &lp);
    }
    b = ts_problem(&s);
    ts_solve(a);
    ts_solve(b);
    ts_true_tensor(&s, Tt);
    ck_assert_int_eq(tft_get_tensor(a, Ta), TFT_OK);
    ck_assert_int_eq(tft_get_tensor(b, Tb), TFT_OK);
    ck_assert_double_le(tg_max_abs_diff(Ta, Tb, 27), 1e-9);
    ck_assert_double_le(tg_max_abs_diff(Ta, Tt, 27), 1e-9);
    assert_lines_on_segments(a, &s);
    assert_lines_on_segments(b, &s);
    tft_problem_destroy(a);
    tft_problem_destroy(b);
    tfs_scene_free(&s);
}
END_TEST

/* Two points per view: the reduction is exact, so even on noisy data the
 * least-squares problem, hence the linear tensor, is the segment's. */
START_TEST(test_two_points_equal_segment)
{
    tfs_scene s;
    tft_problem *a, *b;
    double Ta[27], Tb[27];
    size_t j;
    ts_scene(&s, 5, 12, 750u + (unsigned long)_i);
    tfs_scene_add_noise(&s, 1.0, 751u + (unsigned long)_i);
    ck_assert_int_eq(tft_problem_create(&a), TFT_OK);
    ck_assert_int_eq(tft_add_points(a, s.pts, s.n_points), TFT_OK);
    for (j = 0; j < s.n_lines; j++) {
        const double *g = s.segs + 12 * j;
        const double *pts[3] = {g, g + 4, g + 8};
        const size_t n[3] = {2, 2, 2};
        ck_assert_int_eq(ts_add_line_points(a, pts, n), TFT_OK);
    }
    b = ts_problem(&s);
    ts_solve(a);
    ts_solve(b);
    ck_assert_int_eq(tft_get_tensor_linear(a, Ta), TFT_OK);
    ck_assert_int_eq(tft_get_tensor_linear(b, Tb), TFT_OK);
    ck_assert_msg(tg_max_abs_diff(Ta, Tb, 27) <= 1e-9, "differ by %g",
                  tg_max_abs_diff(Ta, Tb, 27));
    tft_problem_destroy(a);
    tft_problem_destroy(b);
    tfs_scene_free(&s);
}
END_TEST

/* Sum of squared distances of lp's points to the reprojection of the 3D
 * line L (two homogeneous points) by the cameras P; *count the points. */
static double line_sq_dist(const double P[36], const double L[8],
                           const line_pts *lp, size_t *count)
{
    double sum = 0.0, l[3];
    size_t k;
    int v;
    *count = 0;
    for (v = 0; v < 3; v++) {
        tg_project_line(P + 12 * v, L, L + 4, l);
        for (k = 0; k < lp->n[v]; k++)
            sum += pow(tg_point_line_dist(l, lp->xy[v] + 2 * k), 2);
        *count += lp->n[v];
    }
    return sum;
}

/* Noisy points: each line's residual is the RMS distance of its points to
 * the reprojected line, computed here from the cameras and 3D lines. */
START_TEST(test_noisy_line_residuals)
{
    tfs_scene s;
    tft_problem *p;
    tfs_rng r;
    line_pts lp[12];
    double P[36], L[8 * 12], res[12], pr, lr, all = 0.0;
    size_t j, total = 0;
    ts_scene(&s, 8, 12, 800u + (unsigned long)_i);
    tfs_scene_add_noise(&s, 0.5, 801u + (unsigned long)_i);
    tfs_rng_seed(&r, 802u + (uint64_t)_i);
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    ck_assert_int_eq(tft_add_points(p, s.pts, s.n_points), TFT_OK);
    for (j = 0; j < s.n_lines; j++) {
        sample_line(&r, s.segs + 12 * j, 0.7, &lp[j]);
        add_line_pts(p, &lp[j]);
    }
    ts_solve(p);
    ck_assert_int_eq(tft_get_cameras(p, P), TFT_OK);
    ck_assert_int_eq(tft_get_lines_h(p, L), TFT_OK);
    ck_assert_int_eq(tft_get_feature_residuals(p, NULL, res), TFT_OK);
    ck_assert_int_eq(tft_get_residuals(p, TFT_RESIDUALS_LINEAR, &pr, &lr),
                     TFT_OK);
    for (j = 0; j < s.n_lines; j++) {
        size_t c;
        double sq = line_sq_dist(P, L + 8 * j, &lp[j], &c);
        double want = sqrt(sq / (double)c);
        ck_assert_msg(fabs(res[j] - want) <= 1e-9 * want,
                      "line %zu: residual %.15g, points' RMS %.15g", j,
                      res[j], want);
        all += sq;
        total += c;
    }
    ck_assert_double_gt(lr, 0.1);
    ck_assert_msg(fabs(lr - sqrt(all / (double)total)) <= 1e-9 * lr,
                  "lines_rms %.15g, RMS over all points %.15g", lr,
                  sqrt(all / (double)total));
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

Suite *line_points_suite(void)
{
    Suite *s = suite_create("line_points");
    TCase *tc = tcase_create("appendix C");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_reduction_identity, 0, 6);
    tcase_add_loop_test(tc, test_exact_points_equal_segment, 0, 4);
    tcase_add_loop_test(tc, test_two_points_equal_segment, 0, 4);
    tcase_add_loop_test(tc, test_noisy_line_residuals, 0, 4);
    suite_add_tcase(s, tc);
    return s;
}
