/*
 * lapack.c - the only user of lapacke.h and cblas.h. Column-major _work
 * entry points only: the high-level LAPACKE wrappers and the row-major
 * path allocate behind our back. Arguments are validated by the callers, so xerbla never
 * prints; any info != 0 becomes TFT_ERR_LAPACK.
 */
#include <cblas.h>
#include <lapacke.h>
#include "linalg/linalg.h"

/* Stack work of the small calls (1.25 KiB, inside the 4 KiB frame bound
 * of .ci/footprint.sh): above LAPACK's minimum lwork for every size the
 * core uses (dgesvd: max(3 min(m,n) + max(m,n), 5 min(m,n)), 75 at 15 x
 * 15, 42 at 24 x 6; dgels 27 x 15: 16). Below the optimal (blocked) lwork,
 * which at these sizes buys nothing: the instruction count of a 7-point
 * solve is the same with 896. */
#define SMALL_WORK 160
#define QR_COMPLEMENT_N 16 /* most columns of tfti_qr_complement */

/* dgesvd's dbdsqr can loop for ever on a NaN or Inf (found by
 * tests/fuzz), so the SVDs refuse such input. */
static int finite_matrix(int m, int n, const double *A)
{
    return m >= 0 && n >= 0 && tfti_all_finite(A, (size_t)m * (size_t)n);
}

/* jobu = 'N' (U is never formed, Section 4 / Table 1), jobvt = 'A'. The
 * work is LAPACK's minimum (tfti_svd_vt_lwork): at 27 x 27 and 27 x 15
 * the optimal (blocked) size buys nothing (measured: the same instruction
 * count of a solve within 0.03 %) and costs 13 KB of a 7-point workspace. */
int tfti_svd_vt(const tfti_ctx *c, int m, int n, double *A, double *s,
                double *Vt)
{
    double dummy = 0.0;
    if (!finite_matrix(m, n, A))
        return TFT_ERR_LAPACK;
    size_t lwork = tfti_svd_vt_lwork(m, n);
    double *work = tfti_alloc(c, lwork * sizeof(double));
    if (!work)
        return TFT_ERR_NOMEM;
    lapack_int info = LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'N', 'A', m, n,
                                          A, m, s, &dummy, 1, Vt, n, work,
                                          (lapack_int)lwork);
    tfti_free(c, work, lwork * sizeof(double));
    return info == 0 ? TFT_OK : TFT_ERR_LAPACK;
}

/* Small SVD on stack workspace; U and/or Vt may be NULL (not formed). */
int tfti_svd_small(int m, int n, double *A, double *s, double *U,
                   double *Vt)
{
    double work[SMALL_WORK], dummy = 0.0;
    char ju = U ? 'A' : 'N', jv = Vt ? 'A' : 'N';
    if (!finite_matrix(m, n, A))
        return TFT_ERR_LAPACK;
    lapack_int info = LAPACKE_dgesvd_work(
        LAPACK_COL_MAJOR, ju, jv, m, n, A, m, s, U ? U : &dummy, m,
        Vt ? Vt : &dummy, n, work, SMALL_WORK);
    return info == 0 ? TFT_OK : TFT_ERR_LAPACK;
}

/* A = Q R (dgeqrf), then Q applied to [0; I] (dormqr): the last m - n
 * columns of Q. They are the columns dgesvd's full U (jobu = 'A') carries
 * after the first n, since dgesvd forms that U from the same QR, without
 * the m x m array. */
int tfti_qr_complement(int m, int n, double *A, double *Q)
{
    double tau[QR_COMPLEMENT_N], work[SMALL_WORK];
    int k = m - n;
    if (n < 1 || n > QR_COMPLEMENT_N || k < 1 || k > SMALL_WORK ||
        !finite_matrix(m, n, A))
        return TFT_ERR_LAPACK;
    lapack_int info = LAPACKE_dgeqrf_work(LAPACK_COL_MAJOR, m, n, A, m, tau,
                                          work, SMALL_WORK);
    if (info != 0)
        return TFT_ERR_LAPACK;
    for (int c = 0; c < k; c++)
        for (int r = 0; r < m; r++)
            Q[r + m * c] = r == n + c ? 1.0 : 0.0;
    info = LAPACKE_dormqr_work(LAPACK_COL_MAJOR, 'L', 'N', m, k, n, A, m, tau,
                               Q, m, work, SMALL_WORK);
    return info == 0 ? TFT_OK : TFT_ERR_LAPACK;
}

/* Block size of the triangular-pentagonal QR update. */
static int qr_nb(int n) { return n < 4 ? n : 4; }

size_t tfti_qr_work_size(int n, int b)
{
    (void)b;
    return (size_t)qr_nb(n) * (size_t)n * 2;
}

/* [R; B] = Q [R'; 0] with dtpqrt: only the new rows are touched, so the
 * compression costs 2 b n^2 flops per block (Section 4's m-linear cost). */
int tfti_qr_update(int n, int b, int ldb, double *R, double *B,
                   double *work)
{
    int nb = qr_nb(n);
    double *T = work, *w = work + (size_t)nb * n;
    lapack_int info = LAPACKE_dtpqrt_work(LAPACK_COL_MAJOR, b, n, 0, nb, R,
                                          n, B, ldb, T, nb, w);
    return info == 0 ? TFT_OK : TFT_ERR_LAPACK;
}

/* Solve the n x n SPD system A x = b (A destroyed, b <- x) by Cholesky;
 * TFT_ERR_DEGENERATE if A is not positive definite. */
int tfti_spd_solve(int n, double *A, double *b)
{
    if (n <= 32)
        return tfti_chol_solve_small(n, A, b);
    lapack_int info = LAPACKE_dposv_work(LAPACK_COL_MAJOR, 'L', n, 1, A, n,
                                         b, n);
    if (info > 0)
        return TFT_ERR_DEGENERATE;
    return info == 0 ? TFT_OK : TFT_ERR_LAPACK;
}

/* Upper Cholesky factor in place (dpotrf, column-major n x n; the strict
 * lower triangle is left as it was). TFT_ERR_DEGENERATE if not PD. */
int tfti_cholesky_upper(int n, double *A)
{
    lapack_int info = LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'U', n, A, n);
    if (info > 0)
        return TFT_ERR_DEGENERATE;
    return info == 0 ? TFT_OK : TFT_ERR_LAPACK;
}

/* dgesvd's minimum lwork, max(3 min(m,n) + max(m,n), 5 min(m,n)). */
size_t tfti_svd_vt_lwork(int m, int n)
{
    int mn = m < n ? m : n, mx = m < n ? n : m;
    int a = 3 * mn + mx, b = 5 * mn;
    return (size_t)(a > b ? a : b);
}

/* C = A^T A (column-major; A k x n, C n x n, both triangles): dsyrk. */
void tfti_gram_tn(int n, int k, const double *A, int lda, double *C, int ldc)
{
    if (n <= 0)
        return;
    cblas_dsyrk(CblasColMajor, CblasLower, CblasTrans, n, k, 1.0, A, lda,
                0.0, C, ldc);
    for (int c = 1; c < n; c++)
        for (int r = 0; r < c; r++)
            C[r + (size_t)ldc * c] = C[c + (size_t)ldc * r];
}

/* C += A B^T (column-major; A m x k, B n x k): one BLAS-3 call. */
void tfti_gemm_nt(int m, int n, int k, const double *A, int lda,
                  const double *B, int ldb, double *C, int ldc)
{
    if (m > 0 && n > 0 && k > 0)
        cblas_dgemm(CblasColMajor, CblasNoTrans, CblasTrans, m, n, k, 1.0, A,
                    lda, B, ldb, 1.0, C, ldc);
}
