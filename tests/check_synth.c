/*
 * check_synth.c - the scene generator: what the other tests rely on.
 */
#include <math.h>
#include <string.h>
#include "suites.h"
#include "scene.h"
#include "tgeom.h"
#include "tscene.h"

#define FOCAL (50.0 / 36.0 * 600.0)

static void assert_inside(const double *xy, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        ck_assert_msg(xy[i] >= 0.0 && xy[i] <= 600.0,
                      "coordinate %zu = %g outside the 600 x 600 image", i,
                      xy[i]);
}

static void make_scene(tfs_scene *s, int i)
{
    if (i % 4 == 3)
        ck_assert_int_eq(tfs_scene_house(s, (uint64_t)i), 0);
    else
        ts_scene(s, 40, 20, (unsigned long)i);
}

static void check_inside_image(int scene)
{
    tfs_scene s;
    make_scene(&s, scene);
    assert_inside(s.pts, 6 * s.n_points);
    assert_inside(s.segs, 12 * s.n_lines);
    tfs_scene_free(&s);
}

static void check_points_project(int scene)
{
    tfs_scene s;
    size_t i;
    int v;
    make_scene(&s, scene);
    for (i = 0; i < s.n_points; i++) {
        ck_assert(s.X[4 * i + 3] == 1.0);
        for (v = 0; v < 3; v++) {
            double xy[2];
            tg_project(s.P + 12 * v, s.X + 4 * i, xy);
            ck_assert_double_le(tg_dist2d(xy, s.pts + 6 * i + 2 * v), 1e-9);
        }
    }
    tfs_scene_free(&s);
}

/* Parameter t of the image point e on the image of A + t (B - A). */
static double segment_param(const double P[12], const double A[4],
                            const double B[4], const double e[2])
{
    double a[3], D[4], db[3];
    int i, c;
    for (i = 0; i < 4; i++)
        D[i] = B[i] - A[i];
    tg_project_h(P, A, a);
    tg_project_h(P, D, db);
    /* e_c (a3 + t d3) = a_c + t d_c, on the better conditioned axis */
    c = fabs(e[0] * db[2] - db[0]) > fabs(e[1] * db[2] - db[1]) ? 0 : 1;
    return (a[c] - e[c] * a[2]) / (e[c] * db[2] - db[c]);
}

/* Every view's endpoints lie on the image of the 3D segment, cover 50-90 %
 * of it, and differ between views (they need not correspond). */
static void check_segments_are_subsegments(int scene)
{
    tfs_scene s;
    size_t j, differing = 0;
    int v, e;
    make_scene(&s, scene);
    for (j = 0; j < s.n_lines; j++) {
        double t[3][2];
        for (v = 0; v < 3; v++) {
            double l[3];
            const double *seg = s.segs + 12 * j + 4 * v;
            ts_true_line(&s, j, v, l);
            for (e = 0; e < 2; e++) {
                ck_assert_double_le(tg_point_line_dist(l, seg + 2 * e), 1e-9);
                t[v][e] = segment_param(s.P + 12 * v, s.L + 8 * j,
                                        s.L + 8 * j + 4, seg + 2 * e);
                ck_assert(t[v][e] >= -1e-9 && t[v][e] <= 1.0 + 1e-9);
            }
            ck_assert_double_ge(t[v][1] - t[v][0], 0.5 - 1e-9);
            ck_assert_double_le(t[v][1] - t[v][0], 0.9 + 1e-9);
        }
        differing += fabs(t[0][0] - t[1][0]) > 1e-3 &&
                     fabs(t[1][0] - t[2][0]) > 1e-3;
    }
    ck_assert_uint_ge(differing, s.n_lines / 2);
    tfs_scene_free(&s);
}

/* P = K [R | t]: M M^T = K K^T with f = 50/36 * 600 and centre (300, 300);
 * scene points 3-7 units in front; camera centres 0.8-3 units apart. */
static void check_camera_model(int scene)
{
    const double c = 300.0, f2 = FOCAL * FOCAL;
    const double KKt[9] = {f2 + c * c, c * c, c, c * c, f2 + c * c, c,
                           c, c, 1.0};
    double C[3][4];
    tfs_scene s;
    int v, w, r, k;
    make_scene(&s, scene);
    for (v = 0; v < 3; v++) {
        const double *P = s.P + 12 * v;
        for (r = 0; r < 3; r++)
            for (k = 0; k < 3; k++) {
                double m = tg_dot(P + 4 * r, P + 4 * k, 3);
                ck_assert_double_le(fabs(m - KKt[3 * r + k]), 1e-9 * f2);
            }
        tg_camera_centre(P, C[v]);
        for (r = 0; r < 3; r++)
            C[v][r] /= C[v][3];
        for (k = 0; k < (int)s.n_points; k++) {
            double x[3];
            tg_project_h(P, s.X + 4 * k, x);
            ck_assert(x[2] > 3.0 && x[2] < 7.0); /* depth: |row 3| = 1 */
        }
    }
    for (v = 0; v < 3; v++)
        for (w = v + 1; w < 3; w++) {
            double d = sqrt(pow(C[v][0] - C[w][0], 2) +
                            pow(C[v][1] - C[w][1], 2) +
                            pow(C[v][2] - C[w][2], 2));
            ck_assert(d > 0.8 && d < 3.0);
        }
    tfs_scene_free(&s);
}

START_TEST(test_deterministic)
{
    tfs_scene a, b, c;
    ts_scene(&a, 30, 15, 5);
    ts_scene(&b, 30, 15, 5);
    ts_scene(&c, 30, 15, 6);
    ck_assert(memcmp(a.P, b.P, sizeof a.P) == 0);
    ck_assert(memcmp(a.pts, b.pts, 180 * sizeof(double)) == 0);
    ck_assert(memcmp(a.segs, b.segs, 180 * sizeof(double)) == 0);
    ck_assert(memcmp(a.X, b.X, 120 * sizeof(double)) == 0);
    ck_assert(memcmp(a.pts, c.pts, 180 * sizeof(double)) != 0);
    tfs_scene_add_noise(&a, 1.0, 9);
    tfs_scene_add_noise(&b, 1.0, 9);
    ck_assert(memcmp(a.pts, b.pts, 180 * sizeof(double)) == 0);
    ck_assert(memcmp(a.segs, b.segs, 180 * sizeof(double)) == 0);
    tfs_scene_free(&a);
    tfs_scene_free(&b);
    tfs_scene_free(&c);
}
END_TEST

/* The injected noise has mean 0 and standard deviation sigma. */
START_TEST(test_noise_statistics)
{
    tfs_scene s, e;
    double sum = 0.0, sq = 0.0, mean, sd;
    size_t i, n;
    ts_scene(&s, 500, 250, 11);
    ts_scene(&e, 500, 250, 11);
    tfs_scene_add_noise(&s, 2.0, 3);
    for (i = 0; i < 3000; i++) {
        double d = s.pts[i] - e.pts[i];
        double g = s.segs[i] - e.segs[i];
        sum += d + g;
        sq += d * d + g * g;
    }
    n = 6000;
    mean = sum / (double)n;
    sd = sqrt(sq / (double)n - mean * mean);
    ck_assert_double_le(fabs(mean), 0.1);
    ck_assert_double_le(fabs(sd - 2.0), 0.1);
    tfs_scene_free(&s);
    tfs_scene_free(&e);
}
END_TEST

START_TEST(test_rng)
{
    tfs_rng r;
    double sum = 0.0, sq = 0.0, usum = 0.0;
    int i, n = 200000;
    tfs_rng_seed(&r, 42);
    for (i = 0; i < n; i++) {
        double u = tfs_rng_uniform(&r), g = tfs_rng_normal(&r);
        double x = tfs_rng_range(&r, -3.0, 5.0);
        ck_assert(u >= 0.0 && u < 1.0);
        ck_assert(x >= -3.0 && x < 5.0);
        usum += u;
        sum += g;
        sq += g * g;
    }
    ck_assert_double_le(fabs(usum / n - 0.5), 0.005);
    ck_assert_double_le(fabs(sum / n), 0.01);
    ck_assert_double_le(fabs(sq / n - 1.0), 0.02);
}
END_TEST

START_TEST(test_house_shape)
{
    tfs_scene s;
    ck_assert_int_eq(tfs_scene_house(&s, 1), 0);
    ck_assert_uint_eq(s.n_points, 20);
    ck_assert_uint_eq(s.n_lines, 34);
    /* every edge joins two corners of its house */
    {
        size_t j, i;
        for (j = 0; j < s.n_lines; j++) {
            int ends = 0;
            for (i = 0; i < s.n_points; i++)
                ends += tg_max_abs_diff(s.L + 8 * j, s.X + 4 * i, 4) == 0.0 ||
                        tg_max_abs_diff(s.L + 8 * j + 4, s.X + 4 * i, 4) == 0.0;
            ck_assert_int_eq(ends, 2);
        }
    }
    tfs_scene_free(&s);
}
END_TEST

/* Loop over scenes: random ones and every fourth a house. */
START_TEST(test_scene_properties)
{
    check_inside_image(_i);
    check_points_project(_i);
    check_segments_are_subsegments(_i);
    check_camera_model(_i);
}
END_TEST

Suite *synth_suite(void)
{
    Suite *s = suite_create("synth");
    TCase *tc = tcase_create("scene");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_scene_properties, 0, 8);
    tcase_add_test(tc, test_deterministic);
    tcase_add_test(tc, test_noise_statistics);
    tcase_add_test(tc, test_rng);
    tcase_add_test(tc, test_house_shape);
    suite_add_tcase(s, tc);
    return s;
}
