/*
 * check_invariance.c - with 9 equations per point the linear algorithm
 * commutes with similarities of the images (the isotropic normalisation
 * absorbs them up to a rotation, and the 9 equations of a point rotate
 * into each other; eq. 11's 4 happen to as well, their two lines through
 * a point having orthonormal normals): the new linear tensor is the
 * eq. (12) transform of the old one. The epipoles of Proposition 2 (null vectors of T_1, T_2, T_3),
 * hence the valid tensor, F and the cameras, depend on the basis of image
 * 1 when the data is noisy, so image 1 gets no rotation when those are
 * compared; images 2 and 3 may rotate. A common scale s of all images
 * scales every residual by s.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "suites.h"
#include "tgeom.h"
#include "tscene.h"

#define TOL 1e-9
/* The valid tensor and its F's come out of the iterative minimisation over
 * the epipoles, which stops on a relative decrease of 1e-12 of |A t|^2:
 * two equivalent scenes agree to that stopping point, not to rounding
 * (under valgrind's floating point, 1.8e-9 was seen). */
#define TOL_VALID 1e-8

/* Copy of s with view v's points and endpoints mapped by H[v]. */
static void map_scene(const tfs_scene *s, const double H[3][9],
                      tfs_scene *out)
{
    size_t i;
    int v, e;
    ts_scene_copy(s, out);
    for (i = 0; i < s->n_points; i++)
        for (v = 0; v < 3; v++)
            tg_map_point(H[v], s->pts + 6 * i + 2 * v,
                         out->pts + 6 * i + 2 * v);
    for (i = 0; i < s->n_lines; i++)
        for (v = 0; v < 3; v++)
            for (e = 0; e < 2; e++)
                tg_map_point(H[v], s->segs + 12 * i + 4 * v + 2 * e,
                             out->segs + 12 * i + 4 * v + 2 * e);
}

static tft_problem *solve_scene(const tfs_scene *s)
{
    tft_problem *p = ts_problem(s);
    ts_option(p, TFT_OPT_EQUATIONS_PER_POINT, 9);
    ts_solve(p);
    return p;
}

static void noisy_scene(tfs_scene *s, unsigned long seed)
{
    ts_scene(s, 20, 10, seed);
    tfs_scene_add_noise(s, 1.0, seed + 99u);
}

static void assert_linear_equivariant(const tft_problem *a,
                                      const tft_problem *b,
                                      const double H[3][9])
{
    double Ta[27], Tb[27], Tt[27];
    ck_assert_int_eq(tft_get_tensor_linear(a, Ta), TFT_OK);
    ck_assert_int_eq(tft_get_tensor_linear(b, Tb), TFT_OK);
    ck_assert(tg_tensor_transform(Ta, H[0], H[1], H[2], Tt));
    ck_assert_msg(tg_max_abs_diff(Tt, Tb, 27) <= TOL, "tensor_linear: %g",
                  tg_max_abs_diff(Tt, Tb, 27));
}

/* F' = H_v^-T F H_1^-1 for F21 (v = 2) and F31 (v = 3). */
static void assert_fundamental_equivariant(const tft_problem *a,
                                           const tft_problem *b,
                                           const double H[3][9])
{
    double Fa[2][9], Fb[2][9], Hi[3][9], HiT[9], G[9], Ft[9];
    int v, r, c;
    ck_assert_int_eq(tft_get_fundamental(a, Fa[0], Fa[1]), TFT_OK);
    ck_assert_int_eq(tft_get_fundamental(b, Fb[0], Fb[1]), TFT_OK);
    for (v = 0; v < 3; v++)
        ck_assert(tg_inv3(H[v], Hi[v]));
    for (v = 0; v < 2; v++) {
        for (r = 0; r < 3; r++)
            for (c = 0; c < 3; c++)
                HiT[3 * r + c] = Hi[v + 1][3 * c + r];
        tg_matmul(HiT, Fa[v], 3, 3, 3, G);
        tg_matmul(G, Hi[0], 3, 3, 3, Ft);
        ck_assert_msg(tg_diff_projective(Ft, Fb[v], 9) <= TOL_VALID, "F%d1: %g",
                      v + 2, tg_diff_projective(Ft, Fb[v], 9));
    }
}

/* Valid and linear tensors, F21 and F31 follow eq. 12. */
static void assert_equivariant(const tft_problem *a, const tft_problem *b,
                               const double H[3][9])
{
    double Ta[27], Tb[27], Tt[27];
    ck_assert_int_eq(tft_get_tensor(a, Ta), TFT_OK);
    ck_assert_int_eq(tft_get_tensor(b, Tb), TFT_OK);
    ck_assert(tg_tensor_transform(Ta, H[0], H[1], H[2], Tt));
    ck_assert_msg(tg_max_abs_diff(Tt, Tb, 27) <= TOL_VALID, "tensor: %g",
                  tg_max_abs_diff(Tt, Tb, 27));
    assert_linear_equivariant(a, b, H);
    assert_fundamental_equivariant(a, b, H);
}

/* Loop, case _i % 4: 0 rotates, scales and shifts image 1 (linear tensor
 * only), 1 scales and shifts image 1, 2 and 3 transform image 2 or 3 by a
 * full similarity; seed _i / 4. */
START_TEST(test_one_view_similarity)
{
    const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    int kind = _i % 4, view = kind < 2 ? 0 : kind - 1;
    double H[3][9];
    tfs_scene s, t;
    tft_problem *a, *b;
    int v;
    for (v = 0; v < 3; v++)
        memcpy(H[v], I, sizeof I);
    tg_similarity(1.7, kind == 1 ? 0.0 : 0.6 + 0.3 * _i, 35.0, -20.0 + _i,
                  H[view]);
    noisy_scene(&s, 40u + (unsigned long)_i / 4);
    map_scene(&s, H, &t);
    a = solve_scene(&s);
    b = solve_scene(&t);
    if (kind == 0)
        assert_linear_equivariant(a, b, H);
    else
        assert_equivariant(a, b, H);
    tft_problem_destroy(a);
    tft_problem_destroy(b);
    tfs_scene_free(&s);
    tfs_scene_free(&t);
}
END_TEST

static void assert_scaled(double a, double b, double scale, const char *what)
{
    ck_assert_msg(fabs(b - scale * a) <= TOL * scale * fabs(a),
                  "%s: %.17g scaled by %g is %.17g", what, a, scale, b);
}

/* Every residual (overall and per feature) of b is scale times a's. */
static void assert_residuals_scaled(const tft_problem *a, const tft_problem *b,
                                    const tfs_scene *s, double scale)
{
    double pa, la, pb, lb;
    double *fa = malloc((s->n_points + s->n_lines) * sizeof *fa);
    double *fb = malloc((s->n_points + s->n_lines) * sizeof *fb);
    size_t i;
    ck_assert(fa && fb);
    ck_assert_int_eq(tft_get_residuals(a, TFT_RESIDUALS_LINEAR, &pa, &la),
                     TFT_OK);
    ck_assert_int_eq(tft_get_residuals(b, TFT_RESIDUALS_LINEAR, &pb, &lb),
                     TFT_OK);
    ck_assert(pa > 0.1 && la > 0.1); /* the data is noisy */
    assert_scaled(pa, pb, scale, "points_rms");
    assert_scaled(la, lb, scale, "lines_rms");
    ck_assert_int_eq(tft_get_feature_residuals(a, fa, fa + s->n_points),
                     TFT_OK);
    ck_assert_int_eq(tft_get_feature_residuals(b, fb, fb + s->n_points),
                     TFT_OK);
    for (i = 0; i < s->n_points + s->n_lines; i++)
        assert_scaled(fa[i], fb[i], scale, "feature residual");
    free(fa);
    free(fb);
}

/* Loop over seeds: one scale, a different shift per view, and rotations
 * of images 2 and 3. */
START_TEST(test_all_views_similarity)
{
    const double scale = 2.5;
    double H[3][9];
    tfs_scene s, t;
    tft_problem *a, *b;
    int v;
    for (v = 0; v < 3; v++)
        tg_similarity(scale, v ? 0.4 * v - 0.5 + 0.1 * _i : 0.0,
                      20.0 * v - 30.0, 15.0 - 10.0 * v, H[v]);
    noisy_scene(&s, 60u + (unsigned long)_i);
    map_scene(&s, H, &t);
    a = solve_scene(&s);
    b = solve_scene(&t);
    assert_equivariant(a, b, H);
    assert_residuals_scaled(a, b, &s, scale);
    tft_problem_destroy(a);
    tft_problem_destroy(b);
    tfs_scene_free(&s);
    tfs_scene_free(&t);
}
END_TEST

Suite *invariance_suite(void)
{
    Suite *s = suite_create("invariance");
    TCase *tc = tcase_create("similarity");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_one_view_similarity, 0, 12);
    tcase_add_loop_test(tc, test_all_views_similarity, 0, 4);
    suite_add_tcase(s, tc);
    return s;
}
