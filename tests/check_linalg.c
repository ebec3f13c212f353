/*
 * check_linalg.c - the small dense kernels against LAPACK: tfti_svd3
 * (one-sided Jacobi) gives dgesvd's singular values and right singular
 * vectors on random, rank-deficient, badly scaled and graded 3 x 3
 * matrices, to rounding relative to the largest singular value; NaN and
 * Inf are refused.
 */
#include <math.h>
#include "suites.h"
#include "linalg/linalg.h"

static double lcg(unsigned long *s)
{
    *s = *s * 6364136223846793005UL + 1442695040888963407UL;
    return (double)(*s >> 11) / 9007199254740992.0 * 2.0 - 1.0;
}

/* Case k: random; rank 2; rank 1; scaled by 1e-150 / 1e150; graded. */
static void make(int k, unsigned long seed, double A[9])
{
    double u[3], v[3], w[3], x[3], scale = k == 3 ? 1e-150 : k == 4 ? 1e150 : 1;
    for (int i = 0; i < 3; i++) {
        u[i] = lcg(&seed);
        v[i] = lcg(&seed);
        w[i] = lcg(&seed);
        x[i] = lcg(&seed);
    }
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) {
            double a = u[r] * v[c], b = w[r] * x[c], z = lcg(&seed);
            A[3 * r + c] = k == 1 ? a + b : k == 2 ? a : z;
            if (k == 5)
                A[3 * r + c] *= pow(1e-6, r);
            A[3 * r + c] *= scale;
        }
}

START_TEST(test_svd3_matches_lapack)
{
    for (int t = 0; t < 50; t++) {
        double A[9], s[3], V[9], C[9], sl[3], Vt[9];
        make(_i, 100u * (unsigned long)_i + (unsigned long)t, A);
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++)
                C[r + 3 * c] = A[3 * r + c];
        ck_assert_int_eq(tfti_svd3(A, s, V), TFT_OK);
        ck_assert_int_eq(tfti_svd_small(3, 3, C, sl, NULL, Vt), TFT_OK);
        for (int i = 0; i < 3; i++)
            ck_assert_double_le(fabs(s[i] - sl[i]), 1e-14 * sl[0]);
        /* each vector whose singular value is apart from the others,
         * up to sign, to rounding over the gap */
        for (int c = 0; c < 3; c++) {
            double gap = HUGE_VAL, dot = 0.0;
            for (int o = 0; o < 3; o++)
                if (o != c)
                    gap = fmin(gap, fabs(sl[c] - sl[o]));
            if (!(gap > 1e-6 * sl[0]))
                continue;
            for (int r = 0; r < 3; r++)
                dot += V[3 * r + c] * Vt[c + 3 * r];
            ck_assert_double_le(fabs(fabs(dot) - 1.0), 1e-13 * sl[0] / gap);
        }
        for (int a = 0; a < 3; a++) /* V orthonormal */
            for (int b = 0; b < 3; b++) {
                double d = 0.0;
                for (int r = 0; r < 3; r++)
                    d += V[3 * r + a] * V[3 * r + b];
                ck_assert_double_le(fabs(d - (a == b)), 4e-15);
            }
    }
}
END_TEST

START_TEST(test_svd3_refuses_nonfinite)
{
    double A[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9}, s[3], V[9];
    A[4] = _i ? INFINITY : NAN;
    ck_assert_int_eq(tfti_svd3(A, s, V), TFT_ERR_LAPACK);
}
END_TEST

Suite *linalg_suite(void)
{
    Suite *s = suite_create("linalg");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_svd3_matches_lapack, 0, 6);
    tcase_add_loop_test(tc, test_svd3_refuses_nonfinite, 0, 2);
    suite_add_tcase(s, tc);
    return s;
}
