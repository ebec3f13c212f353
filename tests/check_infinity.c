/*
 * check_infinity.c - points at infinity (vanishing points of directions
 * seen in all three images) must solve, triangulate and refine without
 * NaN: homogeneous throughout, reported by their direction.
 */
#include <math.h>
#include <stdlib.h>
#include "suites.h"
#include "tscene.h"

/* Re-express the scene so that P1 = [I | 0] (P_v <- P_v H with
 * H = [M^-1, -M^-1 m; 0, 1]), then make the first k points points at
 * infinity of that frame (w = 0) and reproject them exactly. */
static void make_infinite(tfs_scene *s, size_t k)
{
    double M[9], Mi[9], m[3], Pn[36];
    for (int r = 0; r < 3; r++) {
        for (int c = 0; c < 3; c++)
            M[3 * r + c] = s->P[4 * r + c];
        m[r] = s->P[4 * r + 3];
    }
    double det = M[0] * (M[4] * M[8] - M[5] * M[7]) -
                 M[1] * (M[3] * M[8] - M[5] * M[6]) +
                 M[2] * (M[3] * M[7] - M[4] * M[6]);
    Mi[0] = (M[4] * M[8] - M[5] * M[7]) / det;
    Mi[1] = (M[2] * M[7] - M[1] * M[8]) / det;
    Mi[2] = (M[1] * M[5] - M[2] * M[4]) / det;
    Mi[3] = (M[5] * M[6] - M[3] * M[8]) / det;
    Mi[4] = (M[0] * M[8] - M[2] * M[6]) / det;
    Mi[5] = (M[2] * M[3] - M[0] * M[5]) / det;
    Mi[6] = (M[3] * M[7] - M[4] * M[6]) / det;
    Mi[7] = (M[1] * M[6] - M[0] * M[7]) / det;
    Mi[8] = (M[0] * M[4] - M[1] * M[3]) / det;
    for (int v = 0; v < 3; v++)
        for (int r = 0; r < 3; r++) {
            const double *row = s->P + 12 * v + 4 * r;
            double t = row[3];
            for (int c = 0; c < 3; c++) {
                Pn[12 * v + 4 * r + c] =
                    row[0] * Mi[c] + row[1] * Mi[3 + c] + row[2] * Mi[6 + c];
                t -= Pn[12 * v + 4 * r + c] * m[c];
            }
            Pn[12 * v + 4 * r + 3] = t;
        }
    for (int i = 0; i < 36; i++)
        s->P[i] = Pn[i];
    for (size_t i = 0; i < k; i++) {
        double d[4] = {0.1 * (double)i - 0.15, 0.05 * (double)i, 1.0, 0.0};
        for (int v = 0; v < 3; v++) {
            const double *P = s->P + 12 * v;
            double x[3];
            for (int r = 0; r < 3; r++)
                x[r] = P[4 * r] * d[0] + P[4 * r + 1] * d[1] +
                       P[4 * r + 2] * d[2];
            s->pts[6 * i + 2 * v] = x[0] / x[2];
            s->pts[6 * i + 2 * v + 1] = x[1] / x[2];
        }
    }
}

static int all_finite(const double *x, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i]))
            return 0;
    return 1;
}

/* Points 0-3 at infinity (w ~ 0, unit direction), the others finite. */
static void assert_four_at_infinity(const tft_problem *p)
{
    double xyz[20 * 3], Xh[20 * 4];
    unsigned char finite[20];
    ck_assert_int_eq(tft_get_points(p, xyz, finite), TFT_OK);
    ck_assert_int_eq(tft_get_points_h(p, Xh), TFT_OK);
    ck_assert(all_finite(xyz, 60) && all_finite(Xh, 80));
    for (int i = 0; i < 4; i++) {
        ck_assert_int_eq(finite[i], 0);
        ck_assert_double_lt(fabs(Xh[4 * i + 3]), 1e-9);
        ck_assert_double_lt(fabs(hypot(hypot(xyz[3 * i], xyz[3 * i + 1]),
                                       xyz[3 * i + 2]) - 1.0), 1e-12);
    }
    for (int i = 4; i < 20; i++)
        ck_assert_int_eq(finite[i], 1);
}

START_TEST(test_points_at_infinity)
{
    tfs_scene s;
    ts_scene(&s, 20, 5, 900 + (unsigned long)_i);
    make_infinite(&s, 4);
    tft_problem *p = ts_problem(&s);
    double xyz[20 * 3], Xh[20 * 4], lines[5 * 6], pr, lr, res[20];
    unsigned char finite[20];
    ts_solve(p); /* the linear pipeline's own frame: no NaN anywhere */
    ck_assert_int_eq(tft_get_points(p, xyz, finite), TFT_OK);
    ck_assert_int_eq(tft_get_points_h(p, Xh), TFT_OK);
    ck_assert_int_eq(tft_get_lines(p, lines), TFT_OK);
    ck_assert_int_eq(tft_get_residuals(p, TFT_RESIDUALS_LINEAR, &pr, &lr),
                     TFT_OK);
    ck_assert_int_eq(tft_get_feature_residuals(p, res, NULL), TFT_OK);
    ck_assert(all_finite(xyz, 60) && all_finite(Xh, 80) &&
              all_finite(lines, 30) && all_finite(res, 20));
    ck_assert_double_lt(pr, 1e-8);
    ck_assert_double_lt(lr, 1e-8);
    /* the true cameras (P1 = [I | 0]): the points triangulate at w = 0
     * (the minimal core takes no cameras from the caller: it refines the
     * linear solution, in its own projective frame) */
    ck_assert_int_eq(tft_set_cameras(p, s.P), TS_LEFT_OUT(TFT_OK));
    if (TS_FULL)
        assert_four_at_infinity(p);
    ck_assert_int_eq(tft_refine(p), TFT_OK);
    ck_assert_int_eq(tft_get_residuals(p, TFT_RESIDUALS_REFINED, &pr, &lr),
                     TFT_OK);
    ck_assert(isfinite(pr) && isfinite(lr));
    ck_assert_double_lt(pr, 1e-8);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
}
END_TEST

Suite *infinity_suite(void)
{
    Suite *s = suite_create("infinity");
    TCase *tc = tcase_create("points at infinity");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_points_at_infinity, 0, 3);
    suite_add_tcase(s, tc);
    return s;
}
