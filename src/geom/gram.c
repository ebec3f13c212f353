/*
 * gram.c - the normal matrix G = A^T A of the equations, formed directly.
 * The 9 rows of one point (eq. 9) are u1^T (x) [u2]_x (x) [u3]_x, so their
 * contribution is (u1 u1^T) (x) G2 (x) G3 with Gv = |uv|^2 I - uv uv^T; the
 * 4 rows of eq. (11) have the same form, and so do the two rows of a line
 * (eq. 5: q (x) l2 (x) l3 for both endpoints q, the sum of q q^T first).
 * Every factor is a symmetric 3 x 3 with 6 distinct entries, so the sum
 * over the data of such products has only 6 x 6 x 6 = 216 distinct
 * entries ("moments"): about 250 multiply-adds per point, against about
 * 1300 for the 378 entries of G's triangle directly and 5832 flops for a
 * Householder update of 4 equivalent rows. The moments are spread into G
 * once (tfti_moments_expand). The rounding this adds in the small
 * directions is removed by the refinement passes (tfti_normal_apply).
 */
#include "geom/system.h"

/* Index of entry (r, c) of a symmetric 3 x 3 among its 6 distinct ones. */
static const int sym3[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};

/* The 6 distinct entries of |u|^2 I - u u^T ([u]_x^T [u]_x, eq. 9). */
static void skew_gram6(const double u[3], double g[6])
{
    double n2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    g[0] = n2 - u[0] * u[0];
    g[1] = -u[0] * u[1];
    g[2] = -u[0] * u[2];
    g[3] = n2 - u[1] * u[1];
    g[4] = -u[1] * u[2];
    g[5] = n2 - u[2] * u[2];
}

static void outer6(const double u[3], double w, double g[6])
{
    g[0] = w * u[0] * u[0];
    g[1] = w * u[0] * u[1];
    g[2] = w * u[0] * u[2];
    g[3] = w * u[1] * u[1];
    g[4] = w * u[1] * u[2];
    g[5] = w * u[2] * u[2];
}

#ifndef TFT_MINIMAL /* for the unstaged forms below only */
/* mom += a (x) b (x) c over the distinct entries. */
static void moments_add(double mom[216], const double a[6], const double b[6],
                        const double c[6])
{
    for (int p = 0; p < 6; p++)
        for (int q = 0; q < 6; q++) {
            double ab = a[p] * b[q], *m = mom + 36 * p + 6 * q;
            for (int r = 0; r < 6; r++)
                m[r] += ab * c[r];
        }
}
#endif

#ifndef TFT_MINIMAL /* the tests' unstaged form: not in the minimal core */
void tfti_gram_point9(const double u1[3], const double u2[3],
                      const double u3[3], double mom[216])
{
    double a[6], b[6], c[6];
    outer6(u1, 1.0, a);
    skew_gram6(u2, b);
    skew_gram6(u3, c);
    moments_add(mom, a, b, c);
}
#endif

#ifndef TFT_MINIMAL /* the tests' unstaged form: not in the minimal core */
/* The 2 rows a_i = e_i - u^i e_3 of eq. (11) have the Gram matrix
 * [1 0 -x; 0 1 -y; -x -y x^2 + y^2] (u = (x, y, 1)): its 6 distinct
 * entries take only the values 1, -x, -y, x^2 + y^2 and 0, so their moments reduce to 6 x 4 x 4 sums of
 * u1u1^T-entries times (1, x2, y2, r2) (x) (1, x3, y3, r3): 96
 * multiply-adds per point instead of 216 (folded in by
 * tfti_moments_fold_pair). */
void tfti_gram_point4(const double u1[3], const double u2[3],
                      const double u3[3], double pm[96])
{
    double a[6], b[4] = {1.0, u2[0], u2[1], u2[0] * u2[0] + u2[1] * u2[1]};
    double c[4] = {1.0, u3[0], u3[1], u3[0] * u3[0] + u3[1] * u3[1]};
    outer6(u1, 1.0, a);
    for (int i = 0; i < 4; i++) /* pm[6 (4 i + j) + p]: vectorises cleanly */
        for (int j = 0; j < 4; j++) {
            double bc = b[i] * c[j], *m = pm + 6 * (4 * i + j);
            for (int p = 0; p < 6; p++)
                m[p] += a[p] * bc;
        }
}
#endif

/* Entry q of that Gram matrix as (index into (1, x, y, r), sign); -1 for 0. */
static const int pair_index[6] = {0, -1, 1, 0, 2, 3};
static const double pair_sign[6] = {1.0, 0.0, -1.0, 1.0, -1.0, 1.0};

void tfti_moments_fold_pair(double pm[96], double mom[216])
{
    for (int p = 0; p < 6; p++)
        for (int q = 0; q < 6; q++)
            for (int r = 0; r < 6; r++)
                if (pair_index[q] >= 0 && pair_index[r] >= 0)
                    mom[36 * p + 6 * q + r] +=
                        pair_sign[q] * pair_sign[r] *
                        pm[6 * (4 * pair_index[q] + pair_index[r]) + p];
    for (int k = 0; k < 96; k++)
        pm[k] = 0.0;
}

/* A line's eq. 14 moments factor as a (x) b (x) c: view 1's two endpoints
 * (weight w^2 each), the lines of views 2 and 3. */
static void line_factors(const double q1[2][3], const double l2[3],
                         const double l3[3], double w, double a[6],
                         double b[6], double c[6])
{
    double a1[6];
    outer6(q1[0], w * w, a);
    outer6(q1[1], w * w, a1);
    for (int k = 0; k < 6; k++)
        a[k] += a1[k];
    outer6(l2, 1.0, b);
    outer6(l3, 1.0, c);
}

#ifndef TFT_MINIMAL /* the tests' unstaged form: not in the minimal core */
void tfti_gram_line(const double q1[2][3], const double l2[3],
                    const double l3[3], double w, double mom[216])
{
    double a[6], b[6], c[6];
    line_factors(q1, l2, l3, w, a, b, c);
    moments_add(mom, a, b, c);
}
#endif

/* ---- staged moments -------------------------------------------------
 * A feature's moments are a (x) b (x) c (216, or 6 x 16 reduced); summed
 * over features they are one matrix product, (a (x) b) c^T of 36 x K by
 * K x 6 (a (x) bc of 6 x K by K x 16), which BLAS runs at several times
 * the speed of the scalar loops: a stage of TFTI_STAGE features' factors,
 * one dgemm per stage. Layout of s->stage (cap features): c (6 x cap),
 * a (x) b (36 x cap), a (6 x cap), bc (16 x cap), column-major. */
size_t tfti_stage_doubles(size_t cap) { return 64 * cap; }

void tfti_stage_flush(tfti_sys *s)
{
    size_t cap = s->stage_cap;
    double *c9 = s->stage, *ab9 = c9 + 6 * cap, *a4 = ab9 + 36 * cap;
    double *bc4 = a4 + 6 * cap;
    /* mom[36 p + 6 q + r]: element (r, 6 p + q) of a 6 x 36 matrix */
    tfti_gemm_nt(6, 36, (int)s->staged9, c9, 6, ab9, 36, s->mom, 6);
    /* pm[6 (4 i + j) + p]: element (p, 4 i + j) of a 6 x 16 matrix */
    tfti_gemm_nt(6, 16, (int)s->staged4, a4, 6, bc4, 16, s->pmom, 6);
    s->staged9 = s->staged4 = 0;
}

static void stage9(tfti_sys *s, const double a[6], const double b[6],
                   const double c[6])
{
    size_t k = s->staged9, cap = s->stage_cap;
    double *c9 = s->stage + 6 * k, *ab = s->stage + 6 * cap + 36 * k;
    for (int r = 0; r < 6; r++)
        c9[r] = c[r];
    for (int p = 0; p < 6; p++)
        for (int q = 0; q < 6; q++)
            ab[6 * p + q] = a[p] * b[q];
    if (++s->staged9 == cap)
        tfti_stage_flush(s);
}

void tfti_stage_point9(tfti_sys *s, const double u1[3], const double u2[3],
                       const double u3[3])
{
    double a[6], b[6], c[6];
    outer6(u1, 1.0, a);
    skew_gram6(u2, b);
    skew_gram6(u3, c);
    stage9(s, a, b, c);
}

void tfti_stage_line(tfti_sys *s, const double q1[2][3], const double l2[3],
                     const double l3[3], double w)
{
    double a[6], b[6], c[6];
    line_factors(q1, l2, l3, w, a, b, c);
    stage9(s, a, b, c);
}

void tfti_stage_point4(tfti_sys *s, const double u1[3], const double u2[3],
                       const double u3[3])
{
    size_t k = s->staged4, cap = s->stage_cap;
    double *a = s->stage + 42 * cap + 6 * k, *bc = s->stage + 48 * cap + 16 * k;
    double b[4] = {1.0, u2[0], u2[1], u2[0] * u2[0] + u2[1] * u2[1]};
    double c[4] = {1.0, u3[0], u3[1], u3[0] * u3[0] + u3[1] * u3[1]};
    outer6(u1, 1.0, a);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            bc[4 * i + j] = b[i] * c[j];
    if (++s->staged4 == cap)
        tfti_stage_flush(s);
}

/* Lower triangle of G += the moments, entry (9i+3j+k, 9i'+3j'+k') being
 * moment (sym(i,i'), sym(j,j'), sym(k,k')); mom is zeroed. */
void tfti_moments_expand(double mom[216], double *G)
{
    for (int c = 0; c < 27; c++)
        for (int r = c; r < 27; r++)
            G[r + 27 * c] += mom[36 * sym3[r / 9][c / 9] +
                                 6 * sym3[r / 3 % 3][c / 3 % 3] +
                                 sym3[r % 3][c % 3]];
    for (int k = 0; k < 216; k++)
        mom[k] = 0.0;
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

/* c = u x v. */
static void cross(const double u[3], const double v[3], double c[3])
{
    c[0] = u[1] * v[2] - u[2] * v[1];
    c[1] = u[2] * v[0] - u[0] * v[2];
    c[2] = u[0] * v[1] - u[1] * v[0];
}

/* B = [u]_x A (row-major 3 x 3): its columns are u x A_c. */
static void skew_mul(const double u[3], const double A[9], double B[9])
{
    for (int c = 0; c < 3; c++) {
        double col[3] = {A[c], A[3 + c], A[6 + c]}, x[3];
        cross(u, col, x);
        B[c] = x[0];
        B[3 + c] = x[1];
        B[6 + c] = x[2];
    }
}

/* g += A_i^T (A_i t) for the point's 9 rows; returns |A_i t|^2. With
 * M = sum_i u1_i T_i the residuals of the 9 equations are
 * E = [u2]_x M [u3]_x^T, and A_i^T E = u1 (x) ([u2]_x^T E [u3]_x): formed
 * from the residuals themselves, so |A_i t|^2 >= 0 is accurate to rounding
 * of the rows, not of their products. Every product with a [u]_x is a
 * cross product: the columns of [u2]_x M are u2 x M_c, the rows of
 * (.) [u3]_x^T are u3 x (.)_r, and with [u]_x^T = -[u]_x the two signs
 * of [u2]_x^T E [u3]_x cancel: it is [u2]_x F, F's rows u3 x E_r. */
double tfti_normal_point9(const double u1[3], const double u2[3],
                          const double u3[3], const double t[27], double g[27])
{
    double M[9], SM[9], E[9], F[9], Q[9], e = 0.0;
    for (int jk = 0; jk < 9; jk++)
        M[jk] = u1[0] * t[jk] + u1[1] * t[9 + jk] + u1[2] * t[18 + jk];
    skew_mul(u2, M, SM);
    for (int r = 0; r < 3; r++) { /* E = SM [u3]_x^T, F = -E [u3]_x */
        cross(u3, SM + 3 * r, E + 3 * r);
        cross(u3, E + 3 * r, F + 3 * r);
    }
    skew_mul(u2, F, Q);
    for (int jk = 0; jk < 9; jk++) {
        e += E[jk] * E[jk];
        for (int i = 0; i < 3; i++)
            g[9 * i + jk] += u1[i] * Q[jk];
    }
    return e;
}

/* The same for the 4 rows of eq. (11): with W = [e_1 - u^1 e_3; e_2 -
 * u^2 e_3] (the rows a_i of tfti_gram_point4), E = W2 M W3^T (2 x 2) and A_i^T E
 * = u1 (x) (W2^T E W3); W's sparsity leaves about 80 multiply-adds. */
double tfti_normal_point4(const double u1[3], const double u2[3],
                          const double u3[3], const double t[27],
                          double g[27])
{
    double M[9], E[2][2], F[2][3], Q[9], e = 0.0;
    for (int jk = 0; jk < 9; jk++)
        M[jk] = u1[0] * t[jk] + u1[1] * t[9 + jk] + u1[2] * t[18 + jk];
    for (int i = 0; i < 2; i++) {
        double row[3]; /* row i of W2 M */
        for (int m = 0; m < 3; m++)
            row[m] = M[3 * i + m] - u2[i] * M[6 + m];
        for (int l = 0; l < 2; l++) {
            E[i][l] = row[l] - u3[l] * row[2];
            e += E[i][l] * E[i][l];
        }
        F[i][0] = E[i][0]; /* E W3 */
        F[i][1] = E[i][1];
        F[i][2] = -(E[i][0] * u3[0] + E[i][1] * u3[1]);
    }
    for (int m = 0; m < 3; m++) { /* W2^T (E W3) */
        Q[m] = F[0][m];
        Q[3 + m] = F[1][m];
        Q[6 + m] = -(u2[0] * F[0][m] + u2[1] * F[1][m]);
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
