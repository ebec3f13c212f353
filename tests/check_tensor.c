/*
 * check_tensor.c - the free functions on raw arrays: tensor from cameras
 * (eq. 3), line transfer (eq. 4), point transfer (eq. 7), change of image
 * coordinates (eq. 12), epipoles (Proposition 2), fundamental matrices
 * (eq. 15), and their argument checks.
 */
#include <math.h>
#include <string.h>
#include "suites.h"
#include "tgeom.h"
#include "tscene.h"

/* Loop index i: even = the generator's 35 mm cameras, odd = cameras with
 * N(0, 1) entries (nothing special about their form). */
static void cameras_for(int i, double P[36])
{
    tfs_scene s;
    tfs_rng r;
    int k;
    if (i % 2 == 0) {
        ts_scene(&s, 0, 0, (unsigned long)i);
        memcpy(P, s.P, sizeof s.P);
        tfs_scene_free(&s);
        return;
    }
    tfs_rng_seed(&r, (uint64_t)i);
    for (k = 0; k < 36; k++)
        P[k] = tfs_rng_normal(&r);
}

static void assert_unit_sign(const double *T, size_t n)
{
    double big = 0.0;
    size_t k;
    for (k = 0; k < n; k++)
        if (fabs(T[k]) > fabs(big))
            big = T[k];
    ck_assert_double_le(fabs(tg_norm(T, n) - 1.0), 1e-12);
    ck_assert_double_gt(big, 0.0);
}

START_TEST(test_from_cameras_eq3)
{
    double P[36], Q[36], T[27], T3[27];
    cameras_for(_i, P);
    ck_assert_int_eq(tft_tensor_from_cameras(P, P + 12, P + 24, T), TFT_OK);
    assert_unit_sign(T, 27);
    ck_assert(tg_canonical(P, Q));
    tg_tensor_eq3(Q + 12, Q + 24, T3);
    tg_unit_sign(T3, 27);
    ck_assert_double_le(tg_max_abs_diff(T, T3, 27), 1e-10);
}
END_TEST

/* With P1 = [I | 0] already, the result is eq. 3 itself. */
START_TEST(test_from_cameras_identity)
{
    double P[36], T[27], T3[27];
    cameras_for(_i, P);
    memset(P, 0, 12 * sizeof *P);
    P[0] = P[5] = P[10] = 1.0;
    ck_assert_int_eq(tft_tensor_from_cameras(P, P + 12, P + 24, T), TFT_OK);
    tg_tensor_eq3(P + 12, P + 24, T3);
    tg_unit_sign(T3, 27);
    ck_assert_double_le(tg_max_abs_diff(T, T3, 27), 1e-13);
}
END_TEST

/* Eq. 4: the true images of a 3D line in views 2 and 3 give its image in
 * view 1. */
START_TEST(test_line_transfer)
{
    tfs_scene s;
    double T[27];
    size_t j;
    ts_scene(&s, 0, 20, (unsigned long)_i);
    ts_true_tensor(&s, T);
    for (j = 0; j < s.n_lines; j++) {
        double l1[3], l2[3], l3[3], t1[3];
        ts_true_line(&s, j, 0, l1);
        ts_true_line(&s, j, 1, l2);
        ts_true_line(&s, j, 2, l3);
        ck_assert_int_eq(tft_transfer_line(T, l2, l3, t1), TFT_OK);
        ck_assert_double_le(fabs(tg_norm(t1, 3) - 1.0), 1e-12);
        ck_assert_double_le(tg_diff_projective(t1, l1, 3), 1e-9);
    }
    tfs_scene_free(&s);
}
END_TEST

/* Eq. 7: x1, x2 give x3 to 1e-9 px. */
START_TEST(test_point_transfer)
{
    tfs_scene s;
    double T[27];
    size_t i;
    ts_scene(&s, 50, 0, (unsigned long)_i);
    ts_true_tensor(&s, T);
    for (i = 0; i < s.n_points; i++) {
        const double *x = s.pts + 6 * i;
        double x3[2];
        ck_assert_int_eq(tft_transfer_point(T, x, x + 2, x3), TFT_OK);
        ck_assert_msg(tg_dist2d(x3, x + 4) <= 1e-9,
                      "point %zu transferred %g px off", i,
                      tg_dist2d(x3, x + 4));
    }
    tfs_scene_free(&s);
}
END_TEST

/* A projective H: image-like for even i (moderate perspective in pixel
 * units), N(0, 1) entries for odd i. */
static void random_homography(tfs_rng *r, int i, double H[9])
{
    int k;
    do {
        for (k = 0; k < 9; k++)
            H[k] = tfs_rng_normal(r);
        if (i % 2 == 0) {
            for (k = 0; k < 9; k++)
                H[k] *= k == 2 || k == 5 ? 50.0 : k >= 6 ? 1e-4 : 0.3;
            H[0] += 1.0;
            H[4] += 1.0;
            H[8] = 1.0;
        }
    } while (fabs(tg_det3(H)) < 0.1);
}

/* Eq. 12: the tensor of H_v P_v is the transform of the tensor of P_v. */
START_TEST(test_transform)
{
    double P[36], HP[36], H[3][9], T[27], Tc[27], Tt[27];
    tfs_rng r;
    int v;
    cameras_for(_i, P);
    tfs_rng_seed(&r, 1000u + (uint64_t)_i);
    for (v = 0; v < 3; v++) {
        random_homography(&r, _i, H[v]);
        tg_matmul(H[v], P + 12 * v, 3, 3, 4, HP + 12 * v);
    }
    ck_assert_int_eq(tft_tensor_from_cameras(P, P + 12, P + 24, T), TFT_OK);
    ck_assert_int_eq(tft_tensor_from_cameras(HP, HP + 12, HP + 24, Tc),
                     TFT_OK);
    ck_assert_int_eq(tft_tensor_transform(T, H[0], H[1], H[2], Tt), TFT_OK);
    assert_unit_sign(Tt, 27);
    ck_assert_msg(tg_max_abs_diff(Tt, Tc, 27) <= 1e-9,
                  "transform differs by %g", tg_max_abs_diff(Tt, Tc, 27));
}
END_TEST

START_TEST(test_transform_identity_and_singular)
{
    const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    const double S[9] = {1, 2, 3, 2, 4, 6, 0, 0, 1}; /* rank 2 */
    double P[36], T[27], Tt[27];
    cameras_for(0, P);
    ck_assert_int_eq(tft_tensor_from_cameras(P, P + 12, P + 24, T), TFT_OK);
    ck_assert_int_eq(tft_tensor_transform(T, I, I, I, Tt), TFT_OK);
    ck_assert_double_le(tg_max_abs_diff(T, Tt, 27), 1e-14);
    ck_assert_int_eq(tft_tensor_transform(T, S, I, I, Tt), TFT_ERR_DEGENERATE);
}
END_TEST

/* Proposition 2: e21 = P2 C1, e31 = P3 C1 (C1 the centre of camera 1). */
START_TEST(test_epipoles)
{
    double P[36], T[27], C1[4], e[2][3], t[2][3];
    int v;
    cameras_for(_i, P);
    ck_assert_int_eq(tft_tensor_from_cameras(P, P + 12, P + 24, T), TFT_OK);
    ck_assert_int_eq(tft_epipoles_from_tensor(T, t[0], t[1]), TFT_OK);
    tg_camera_centre(P, C1);
    for (v = 0; v < 2; v++) {
        tg_project_h(P + 12 * (v + 1), C1, e[v]);
        ck_assert_double_le(fabs(t[v][2] - 1.0), 1e-15);
        ck_assert_msg(tg_diff_projective(t[v], e[v], 3) <= 1e-9,
                      "e%d1 differs by %g", v + 2,
                      tg_diff_projective(t[v], e[v], 3));
    }
}
END_TEST

/* Distance (px) of x' from the epipolar line F x. */
static double epipolar_distance(const double F[9], const double x[2],
                                const double xp[2])
{
    double h[3] = {x[0], x[1], 1.0}, l[3];
    tg_matmul(F, h, 3, 3, 1, l);
    return tg_point_line_dist(l, xp);
}

static void assert_fundamental(const double F[9], const double e[3])
{
    double Ft[9], z[3];
    int r, c;
    assert_unit_sign(F, 9);
    ck_assert_double_le(fabs(tg_det3(F)), 1e-12); /* rank 2 */
    for (r = 0; r < 3; r++)
        for (c = 0; c < 3; c++)
            Ft[3 * r + c] = F[3 * c + r];
    tg_matmul(Ft, e, 3, 3, 1, z); /* e' is F's left null vector */
    ck_assert_double_le(tg_norm(z, 3) / tg_norm(e, 3), 1e-9);
}

/* Eq. 15: x2^T F21 x1 = 0 and x3^T F31 x1 = 0 on exact points. */
START_TEST(test_fundamental)
{
    tfs_scene s;
    double T[27], F21[9], F31[9], C1[4], e21[3], e31[3];
    size_t i;
    ts_scene(&s, 30, 0, (unsigned long)_i);
    ts_true_tensor(&s, T);
    ck_assert_int_eq(tft_fundamental_from_tensor(T, F21, F31), TFT_OK);
    tg_camera_centre(s.P, C1);
    tg_project_h(s.P + 12, C1, e21);
    tg_project_h(s.P + 24, C1, e31);
    assert_fundamental(F21, e21);
    assert_fundamental(F31, e31);
    for (i = 0; i < s.n_points; i++) {
        const double *x = s.pts + 6 * i;
        ck_assert_double_le(epipolar_distance(F21, x, x + 2), 1e-8);
        ck_assert_double_le(epipolar_distance(F31, x, x + 4), 1e-8);
    }
    tfs_scene_free(&s);
}
END_TEST

START_TEST(test_free_null)
{
    double P[36], T[27], o[27], x[2] = {1, 2}, l[3] = {1, 0, -1};
    const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    const int E = TFT_ERR_INVALID_ARGUMENT;
    cameras_for(0, P);
    ck_assert_int_eq(tft_tensor_from_cameras(P, P + 12, P + 24, T), TFT_OK);
    ck_assert_int_eq(tft_tensor_from_cameras(NULL, P + 12, P + 24, o), E);
    ck_assert_int_eq(tft_tensor_from_cameras(P, NULL, P + 24, o), E);
    ck_assert_int_eq(tft_tensor_from_cameras(P, P + 12, NULL, o), E);
    ck_assert_int_eq(tft_tensor_from_cameras(P, P + 12, P + 24, NULL), E);
    ck_assert_int_eq(tft_transfer_point(NULL, x, x, o), E);
    ck_assert_int_eq(tft_transfer_point(T, NULL, x, o), E);
    ck_assert_int_eq(tft_transfer_point(T, x, NULL, o), E);
    ck_assert_int_eq(tft_transfer_point(T, x, x, NULL), E);
    ck_assert_int_eq(tft_transfer_line(NULL, l, l, o), E);
    ck_assert_int_eq(tft_transfer_line(T, NULL, l, o), E);
    ck_assert_int_eq(tft_transfer_line(T, l, NULL, o), E);
    ck_assert_int_eq(tft_transfer_line(T, l, l, NULL), E);
    ck_assert_int_eq(tft_tensor_transform(NULL, I, I, I, o), E);
    ck_assert_int_eq(tft_tensor_transform(T, NULL, I, I, o), E);
    ck_assert_int_eq(tft_tensor_transform(T, I, NULL, I, o), E);
    ck_assert_int_eq(tft_tensor_transform(T, I, I, NULL, o), E);
    ck_assert_int_eq(tft_tensor_transform(T, I, I, I, NULL), E);
    ck_assert_int_eq(tft_epipoles_from_tensor(NULL, o, o + 3), E);
    ck_assert_int_eq(tft_epipoles_from_tensor(T, NULL, o + 3), E);
    ck_assert_int_eq(tft_epipoles_from_tensor(T, o, NULL), E);
    ck_assert_int_eq(tft_fundamental_from_tensor(NULL, o, o + 9), E);
    ck_assert_int_eq(tft_fundamental_from_tensor(T, NULL, o + 9), E);
    ck_assert_int_eq(tft_fundamental_from_tensor(T, o, NULL), E);
}
END_TEST

/* Poisoned entry k of each input: even k NaN, odd k +-Inf. */
static void check_free_nonfinite(int k)
{
    double P[36], T[27], Tb[27], Pb[36], o[27], H[9], x[2], l[3];
    const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    const double bad = k % 2 ? (k % 4 == 1 ? INFINITY : -INFINITY) : NAN;
    const int E = TFT_ERR_NONFINITE;
    cameras_for(0, P);
    ck_assert_int_eq(tft_tensor_from_cameras(P, P + 12, P + 24, T), TFT_OK);
    memcpy(Tb, T, sizeof T);
    Tb[k % 27] = bad;
    memcpy(Pb, P, sizeof P);
    Pb[k % 36] = bad;
    memcpy(H, I, sizeof H);
    H[k % 9] = bad;
    x[0] = 100.0, x[1] = 200.0, x[k % 2] = bad;
    l[0] = 0.6, l[1] = 0.8, l[2] = -300.0, l[k % 3] = bad;
    ck_assert_int_eq(tft_tensor_from_cameras(Pb, Pb + 12, Pb + 24, o), E);
    ck_assert_int_eq(tft_transfer_point(Tb, P, P + 2, o), E);
    ck_assert_int_eq(tft_transfer_point(T, x, P + 2, o), E);
    ck_assert_int_eq(tft_transfer_point(T, P, x, o), E);
    ck_assert_int_eq(tft_transfer_line(Tb, I, I + 3, o), E);
    ck_assert_int_eq(tft_transfer_line(T, l, I + 3, o), E);
    ck_assert_int_eq(tft_transfer_line(T, I, l, o), E);
    ck_assert_int_eq(tft_tensor_transform(Tb, I, I, I, o), E);
    ck_assert_int_eq(tft_tensor_transform(T, H, I, I, o), E);
    ck_assert_int_eq(tft_tensor_transform(T, I, H, I, o), E);
    ck_assert_int_eq(tft_tensor_transform(T, I, I, H, o), E);
    ck_assert_int_eq(tft_epipoles_from_tensor(Tb, o, o + 3), E);
    ck_assert_int_eq(tft_fundamental_from_tensor(Tb, o, o + 9), E);
}

/* Loop: six poisoned positions per iteration. */
START_TEST(test_free_nonfinite)
{
    int k;
    for (k = 6 * _i; k < 6 * _i + 6; k++)
        check_free_nonfinite(k);
}
END_TEST

/* Vanishing results: equal cameras (tensor 0), zero lines, and a point on
 * the baseline of cameras 1 and 2 (x1 = e12, x2 = e21: x3 undefined). */
START_TEST(test_free_degenerate)
{
    double P[36], Z[36] = {0}, T[27], o[27], C[4], e12[2], e21[2];
    const double zero[3] = {0, 0, 0}, l[3] = {0.6, 0.8, -300.0};
    int v;
    cameras_for(0, P);
    for (v = 0; v < 3; v++)
        Z[12 * v] = Z[12 * v + 5] = Z[12 * v + 10] = 1.0;
    ck_assert_int_eq(tft_tensor_from_cameras(Z, Z + 12, Z + 24, o),
                     TFT_ERR_DEGENERATE);
    ck_assert_int_eq(tft_tensor_from_cameras(P, P + 12, P + 24, T), TFT_OK);
    ck_assert_int_eq(tft_transfer_line(T, zero, l, o), TFT_ERR_DEGENERATE);
    tg_camera_centre(P + 12, C);
    tg_project(P, C, e12);
    tg_camera_centre(P, C);
    tg_project(P + 12, C, e21);
    ck_assert_int_eq(tft_transfer_point(T, e12, e21, o), TFT_ERR_DEGENERATE);
}
END_TEST

Suite *tensor_suite(void)
{
    Suite *s = suite_create("tensor");
    TCase *tc = tcase_create("free functions");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    if (!TS_FULL) { /* left out of the minimal core: check_minimal.c */
        suite_add_tcase(s, tc);
        return s;
    }
    tcase_add_loop_test(tc, test_from_cameras_eq3, 0, 12);
    tcase_add_loop_test(tc, test_from_cameras_identity, 0, 6);
    tcase_add_loop_test(tc, test_line_transfer, 0, 6);
    tcase_add_loop_test(tc, test_point_transfer, 0, 6);
    tcase_add_loop_test(tc, test_transform, 0, 12);
    tcase_add_test(tc, test_transform_identity_and_singular);
    tcase_add_loop_test(tc, test_epipoles, 0, 12);
    tcase_add_loop_test(tc, test_fundamental, 0, 6);
    tcase_add_test(tc, test_free_null);
    tcase_add_loop_test(tc, test_free_nonfinite, 0, 6);
    tcase_add_test(tc, test_free_degenerate);
    suite_add_tcase(s, tc);
    return s;
}
