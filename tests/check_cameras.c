/*
 * check_cameras.c - Section 5.1's direct method on tensors that are not
 * valid (noise): the cameras' tensor t' = H y is the least-squares
 * projection of t onto the valid tensors with these epipoles, so t - t'
 * is orthogonal to every column of H V', y satisfies the gauge C y = 0,
 * and the epipoles come back as unit vectors whatever their input scale.
 */
#include <math.h>
#include "suites.h"
#include "geom/cameras.h"

#ifndef TFT_MINIMAL /* the direct method and V' are not in the minimal core */
static double lcg(unsigned long *s)
{
    *s = *s * 6364136223846793005UL + 1442695040888963407UL;
    return (double)(*s >> 11) / 9007199254740992.0 * 2.0 - 1.0;
}

START_TEST(test_direct_least_squares)
{
    unsigned long seed = 1000u + (unsigned long)_i;
    double t[27], a4[3], b4[3], P2[12], P3[12], y[18], tp[27], Vp[18 * 15];
    for (int k = 0; k < 27; k++)
        t[k] = lcg(&seed);
    for (int k = 0; k < 3; k++) {
        a4[k] = (1.0 + 3.0 * _i) * lcg(&seed); /* scales other than 1 */
        b4[k] = 0.2 * lcg(&seed);
    }
    ck_assert_int_eq(tfti_cameras_direct(t, a4, b4, P2, P3), TFT_OK);
    double na = tfti_norm(a4, 3), nb = tfti_norm(b4, 3), a[3], b[3];
    for (int r = 0; r < 3; r++) {
        a[r] = P2[4 * r + 3];
        b[r] = P3[4 * r + 3];
        ck_assert_double_le(fabs(a[r] - a4[r] / na), 1e-15);
        ck_assert_double_le(fabs(b[r] - b4[r] / nb), 1e-15);
        for (int i = 0; i < 3; i++) {
            y[3 * i + r] = P2[4 * r + i];
            y[9 + 3 * i + r] = P3[4 * r + i];
        }
    }
    for (int i = 0; i < 3; i++) /* the gauge: a_i . a4 = 0 */
        ck_assert_double_le(fabs(tfti_dot3(y + 3 * i, a)), 1e-14);
    tfti_h_apply(a, b, y, tp);
    ck_assert_int_eq(tfti_constraint_basis(a, Vp), TFT_OK);
    for (int c = 0; c < 15; c++) { /* normal equations of the fit */
        double tc[27], d = 0.0;
        tfti_h_apply(a, b, Vp + 18 * c, tc);
        for (int k = 0; k < 27; k++)
            d += (t[k] - tp[k]) * tc[k];
        ck_assert_double_le(fabs(d), 1e-14 * tfti_norm(t, 27));
    }
    double zero[3] = {0.0, 0.0, 0.0};
    ck_assert_int_eq(tfti_cameras_direct(t, zero, b4, P2, P3),
                     TFT_ERR_DEGENERATE);
}
END_TEST
#endif

Suite *cameras_suite(void)
{
    Suite *s = suite_create("cameras");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
#ifndef TFT_MINIMAL
    tcase_add_loop_test(tc, test_direct_least_squares, 0, 8);
#endif
    suite_add_tcase(s, tc);
    return s;
}
