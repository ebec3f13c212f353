/*
 * check_linalg.c - the small dense kernels against LAPACK: tfti_svd3
 * (one-sided Jacobi) gives dgesvd's singular values and right singular
 * vectors on random, rank-deficient, badly scaled and graded 3 x 3
 * matrices, to rounding relative to the largest singular value; NaN and
 * Inf are refused. tfti_null34 gives dgesvd's two last right singular
 * vectors of 3 x 4 matrices of unit rows (a line's three planes: random,
 * through one line with and without noise, two of them nearly equal, all
 * three equal), orthonormal, to rounding over their gaps; NaN for NaN.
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

/* Case k of three unit planes: random; through one line; through one
 * line up to 1e-3; two of them nearly equal (the power iteration's
 * fallback); all three equal, exactly or to rounding. */
static void make_planes(int k, unsigned long seed, double M[12])
{
    double a[4], b[4], jitter = seed % 2 ? 1e-15 : 0.0;
    for (int i = 0; i < 4; i++) {
        a[i] = lcg(&seed);
        b[i] = lcg(&seed);
    }
    for (int v = 0; v < 3; v++) {
        double x = lcg(&seed), y = lcg(&seed), n = 0.0;
        for (int i = 0; i < 4; i++) {
            double e = k == 2 ? 1e-3 * lcg(&seed) : 0.0;
            M[4 * v + i] = k == 0 ? lcg(&seed) : x * a[i] + y * b[i] + e;
            if (k == 3 && v == 2)
                M[8 + i] = M[4 + i] + 1e-4 * lcg(&seed);
            if (k == 4 && v > 0) /* and up to rounding (seed odd) */
                M[4 * v + i] = M[i] + jitter * lcg(&seed);
            n += M[4 * v + i] * M[4 * v + i];
        }
        for (int i = 0; i < 4; i++)
            M[4 * v + i] /= sqrt(n);
    }
}

static double dot4(const double *x, int sx, const double *y, int sy)
{
    double d = 0.0;
    for (int i = 0; i < 4; i++)
        d += x[sx * i] * y[sy * i];
    return d;
}

START_TEST(test_null34_matches_lapack)
{
    for (int t = 0; t < 50; t++) {
        double M[12], C[12], s[3], Vt[16], A[4], B[4], P = 0.0;
        make_planes(_i, 1000u * (unsigned long)_i + (unsigned long)t, M);
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 4; c++)
                C[r + 3 * c] = M[4 * r + c];
        ck_assert_int_eq(tfti_svd_small(3, 4, C, s, NULL, Vt), TFT_OK);
        tfti_null34(M, A, B);
        ck_assert_double_le(fabs(dot4(A, 1, A, 1) - 1.0), 4e-15);
        ck_assert_double_le(fabs(dot4(B, 1, B, 1) - 1.0), 4e-15);
        ck_assert_double_le(fabs(dot4(A, 1, B, 1)), 4e-15);
        /* A in M's null space, B no further from it than s[2] */
        for (int r = 0; r < 3; r++)
            ck_assert_double_le(fabs(dot4(M + 4 * r, 1, A, 1)), 1e-14 * s[0]);
        double mb = 0.0;
        for (int r = 0; r < 3; r++)
            mb += dot4(M + 4 * r, 1, B, 1) * dot4(M + 4 * r, 1, B, 1);
        ck_assert_double_le(sqrt(mb), s[2] + 1e-14 * s[0]);
        /* the span, to rounding over the gap below s[1] */
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) {
                double p = A[i] * A[j] + B[i] * B[j] -
                           Vt[2 + 4 * i] * Vt[2 + 4 * j] -
                           Vt[3 + 4 * i] * Vt[3 + 4 * j];
                P += p * p;
            }
        if (s[1] - s[2] > 1e-6 * s[0])
            ck_assert_double_le(sqrt(P), 1e-13 * s[0] / (s[1] - s[2]));
        /* each vector, up to sign, where s[2] is apart from s[1] and 0 */
        double gap = fmin(s[2], s[1] - s[2]);
        if (!(gap > 1e-6 * s[0]))
            continue;
        ck_assert_double_le(1.0 - fabs(dot4(A, 1, Vt + 3, 4)),
                            1e-13 * s[0] / gap);
        ck_assert_double_le(1.0 - fabs(dot4(B, 1, Vt + 2, 4)),
                            1e-13 * s[0] / gap);
    }
}
END_TEST

START_TEST(test_null34_nonfinite)
{
    double M[12] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0}, A[4], B[4];
    M[5] = NAN;
    tfti_null34(M, A, B);
    ck_assert(isnan(B[0]) || isnan(B[1]) || isnan(B[2]) || isnan(B[3]));
}
END_TEST

Suite *linalg_suite(void)
{
    Suite *s = suite_create("linalg");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_svd3_matches_lapack, 0, 6);
    tcase_add_loop_test(tc, test_svd3_refuses_nonfinite, 0, 2);
    tcase_add_loop_test(tc, test_null34_matches_lapack, 0, 5);
    tcase_add_test(tc, test_null34_nonfinite);
    suite_add_tcase(s, tc);
    return s;
}
