/*
 * gram.c - the normal matrix G = A^T A of the equations, formed directly.
 * The 9 rows of one point (eq. 9) are u1^T (x) [u2]_x (x) [u3]_x, so their
 * contribution is (u1 u1^T) (x) G2 (x) G3 with Gv = |uv|^2 I - uv uv^T:
 * about 450 multiplications instead of the 5832 flops a Householder update
 * of 4 equivalent rows costs; the 4 rows of eq. (11) have the same form. The rounding this adds in the small
 * directions is removed by the refinement passes (tfti_normal_apply).
 */
#include "geom/system.h"

static void skew_gram(const double u[3], double Gv[9])
{
    double n2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            Gv[3 * r + c] = (r == c ? n2 : 0.0) - u[r] * u[c];
}

/* Lower triangle (row a >= column b) of the column-major 27 x 27
 * G += (u1 u1^T) (x) G2 (x) G3. */
static void gram_kron(const double u1[3], const double G2[9],
                      const double G3[9], double *G)
{
    double P[81];
    for (int A = 0; A < 9; A++) /* P = (u1 u1^T) (x) G2, index 3i + j */
        for (int B = 0; B <= A; B++)
            P[9 * A + B] = u1[A / 3] * u1[B / 3] * G2[3 * (A % 3) + B % 3];
    for (int A = 0; A < 9; A++)
        for (int B = 0; B <= A; B++) {
            double c = P[9 * A + B];
            for (int k = 0; k < 3; k++)
                for (int l = 0; l < (A == B ? k + 1 : 3); l++)
                    G[(3 * A + k) + 27 * (3 * B + l)] += c * G3[3 * k + l];
        }
}

void tfti_gram_point9(const double u1[3], const double u2[3],
                      const double u3[3], double *G)
{
    double G2[9], G3[9];
    skew_gram(u2, G2);
    skew_gram(u3, G3);
    gram_kron(u1, G2, G3, G);
}

/* The 4 rows of eq. (11) are u1^T (x) a_i (x) b_l with a_i = e_i - u2^i e_3
 * and b_l = e_l - u3^l e_3 (i, l = 1, 2; u2^3 = u3^3 = 1), so their normal
 * matrix has the same form, with Gv = sum_i a_i a_i^T. */
static void pair_gram(const double u[3], double Gv[9])
{
    Gv[0] = 1.0;   Gv[1] = 0.0;   Gv[2] = -u[0];
    Gv[3] = 0.0;   Gv[4] = 1.0;   Gv[5] = -u[1];
    Gv[6] = -u[0]; Gv[7] = -u[1]; Gv[8] = u[0] * u[0] + u[1] * u[1];
}

void tfti_gram_point4(const double u1[3], const double u2[3],
                      const double u3[3], double *G)
{
    double G2[9], G3[9];
    pair_gram(u2, G2);
    pair_gram(u3, G3);
    gram_kron(u1, G2, G3, G);
}

/* Lower triangle of G += rows^T rows for n row-major rows of 27. */
void tfti_gram_rows(const double *rows, int n, double *G)
{
    for (int e = 0; e < n; e++) {
        const double *r = rows + 27 * e;
        for (int b = 0; b < 27; b++) {
            double rb = r[b];
            for (int a = b; a < 27; a++)
                G[a + 27 * b] += r[a] * rb;
        }
    }
}

/* g += A_i^T (A_i t) for the point's 9 rows; returns |A_i t|^2. With
 * M = sum_i u1_i T_i the residuals of the 9 equations are
 * E = [u2]_x M [u3]_x^T, and A_i^T E = u1 (x) ([u2]_x^T E [u3]_x): formed
 * from the residuals themselves, so |A_i t|^2 >= 0 is accurate to rounding
 * of the rows, not of their products. */
double tfti_normal_point9(const double u1[3], const double u2[3],
                          const double u3[3], const double t[27], double g[27])
{
    double S2[9], S3[9], M[9], SM[9], E[9], ES[9], Q[9], e = 0.0;
    tfti_skew(u2, S2);
    tfti_skew(u3, S3);
    for (int jk = 0; jk < 9; jk++)
        M[jk] = u1[0] * t[jk] + u1[1] * t[9 + jk] + u1[2] * t[18 + jk];
    tfti_mat3_mul(S2, M, SM);
    for (int r = 0; r < 3; r++) /* E = S2 M S3^T */
        for (int c = 0; c < 3; c++)
            E[3 * r + c] = SM[3 * r] * S3[3 * c] + SM[3 * r + 1] * S3[3 * c + 1] +
                           SM[3 * r + 2] * S3[3 * c + 2];
    tfti_mat3_mul(E, S3, ES);
    for (int r = 0; r < 3; r++) /* Q = S2^T (E S3) */
        for (int c = 0; c < 3; c++)
            Q[3 * r + c] = S2[r] * ES[c] + S2[3 + r] * ES[3 + c] +
                           S2[6 + r] * ES[6 + c];
    for (int jk = 0; jk < 9; jk++) {
        e += E[jk] * E[jk];
        for (int i = 0; i < 3; i++)
            g[9 * i + jk] += u1[i] * Q[jk];
    }
    return e;
}

/* a_1, a_2 of eq. (11) (see pair_gram) as the rows of W (2 x 3). */
static void pair_rows(const double u[3], double W[6])
{
    W[0] = 1.0; W[1] = 0.0; W[2] = -u[0];
    W[3] = 0.0; W[4] = 1.0; W[5] = -u[1];
}

/* The same for the 4 rows of eq. (11): E = W2 M W3^T (2 x 2) and
 * A_i^T E = u1 (x) (W2^T E W3). */
double tfti_normal_point4(const double u1[3], const double u2[3],
                          const double u3[3], const double t[27],
                          double g[27])
{
    double W2[6], W3[6], M[9], WM[6], E[4], Q[9], e = 0.0;
    pair_rows(u2, W2);
    pair_rows(u3, W3);
    for (int jk = 0; jk < 9; jk++)
        M[jk] = u1[0] * t[jk] + u1[1] * t[9 + jk] + u1[2] * t[18 + jk];
    for (int i = 0; i < 2; i++)
        for (int m = 0; m < 3; m++)
            WM[3 * i + m] = W2[3 * i] * M[m] + W2[3 * i + 1] * M[3 + m] +
                            W2[3 * i + 2] * M[6 + m];
    for (int i = 0; i < 2; i++)
        for (int l = 0; l < 2; l++) {
            E[2 * i + l] = WM[3 * i] * W3[3 * l] +
                           WM[3 * i + 1] * W3[3 * l + 1] +
                           WM[3 * i + 2] * W3[3 * l + 2];
            e += E[2 * i + l] * E[2 * i + l];
        }
    for (int j = 0; j < 3; j++)
        for (int m = 0; m < 3; m++) {
            double acc = 0.0;
            for (int i = 0; i < 2; i++)
                for (int l = 0; l < 2; l++)
                    acc += W2[3 * i + j] * E[2 * i + l] * W3[3 * l + m];
            Q[3 * j + m] = acc;
        }
    for (int jm = 0; jm < 9; jm++)
        for (int i = 0; i < 3; i++)
            g[9 * i + jm] += u1[i] * Q[jm];
    return e;
}

/* g += rows^T (rows t); returns |rows t|^2. */
double tfti_normal_rows(const double *rows, int n, const double t[27],
                        double g[27])
{
    double e = 0.0;
    for (int k = 0; k < n; k++) {
        const double *r = rows + 27 * k;
        double d = 0.0;
        for (int c = 0; c < 27; c++)
            d += r[c] * t[c];
        for (int c = 0; c < 27; c++)
            g[c] += r[c] * d;
        e += d * d;
    }
    return e;
}
