/*
 * linalg.h - small dense kernels (small.c) and the LAPACK wrappers
 * (lapack.c, the only user of lapacke.h). Matrices given to LAPACK are
 * column-major; the small helpers work on row-major 3x3.
 */
#ifndef TFT_LINALG_H
#define TFT_LINALG_H

#include "mem/mem.h"

/* ---- small dense helpers (small.c) ---- */
void tfti_cross(const double a[3], const double b[3], double c[3]);
double tfti_dot3(const double a[3], const double b[3]);
double tfti_norm(const double *x, size_t n);
void tfti_scale(double *x, size_t n, double s);
/* Scale to unit norm and make the entry of largest magnitude positive;
 * returns 0 if x vanishes (left unchanged). */
int tfti_unit_sign(double *x, size_t n);
void tfti_mat3_mul(const double A[9], const double B[9], double C[9]);
void tfti_mat3_vec(const double A[9], const double x[3], double y[3]);
void tfti_mat3_tvec(const double A[9], const double x[3], double y[3]);
double tfti_det3(const double A[9]);
int tfti_inv3(const double A[9], double Ainv[9]); /* 0 if singular */
void tfti_skew(const double v[3], double S[9]);
/* Orthonormal U[0], U[1] orthogonal to the non-zero u. */
void tfti_perp_basis(const double u[3], double U[2][3]);
/* SVD of the row-major 3x3 A (svd3.c, one-sided Jacobi): singular values
 * s descending, right singular vectors the columns of the row-major V.
 * TFT_ERR_LAPACK for NaN/Inf input. */
int tfti_svd3(const double A[9], double s[3], double V[9]);
/* Symmetric 4x4 (row-major, destroyed): w ascending, V columns. */
void tfti_sym4_eigen(double A[16], double V[16], double w[4]);
/* The right singular vectors A (smallest singular value) and B (the next)
 * of the row-major 3 x 4 M (null34.c); NaN for a non-finite M. */
void tfti_null34(const double M[12], double A[4], double B[4]);
/* A x = b for SPD n x n A (column-major, lower triangle; destroyed),
 * b <- x, by a plain Cholesky; TFT_ERR_DEGENERATE if not PD,
 * TFT_ERR_INVALID_ARGUMENT for n > 32. */
int tfti_chol_solve_small(int n, double *A, double *b);

/* ---- LAPACK (lapack.c) ----
 * Small calls use stack workspace; tfti_svd_vt allocates through c. */
/* Singular values s (desc.) and right singular vectors Vt (n x n, rows are
 * v^T) of an m x n matrix A (lda = m), destroyed. U is never formed
 * (jobu = 'N'). */
int tfti_svd_vt(const tfti_ctx *c, int m, int n, double *A, double *s,
                double *Vt);
/* Doubles of work tfti_svd_vt allocates for m x n (LAPACK's minimum; the
 * workspace bounds use it). */
size_t tfti_svd_vt_lwork(int m, int n);
/* Small version (m, n <= 18, m * n <= 512) with stack workspace. */
int tfti_svd_small(int m, int n, double *A, double *s, double *U,
                   double *Vt);
/* Orthonormal basis Q (m x (m - n), ld m) of the orthogonal complement of
 * the columns of A (m x n, lda m, n <= 16, m - n <= 160; destroyed: R in
 * its upper triangle), from A's Householder QR. */
int tfti_qr_complement(int m, int n, double *A, double *Q);
/* Upper Cholesky factor of the SPD n x n A in place (dpotrf). */
int tfti_cholesky_upper(int n, double *A);
/* C += A B^T for column-major A (m x k), B (n x k), C (m x n): BLAS dgemm. */
void tfti_gemm_nt(int m, int n, int k, const double *A, int lda,
                  const double *B, int ldb, double *C, int ldc);
/* C = A^T A for column-major A (k x n), C (n x n, both triangles set):
 * BLAS dsyrk. */
void tfti_gram_tn(int n, int k, const double *A, int lda, double *C, int ldc);
/* A x = b for n x n SPD A by Cholesky (dposv; n <= 32 by
 * tfti_chol_solve_small); A destroyed, b <- x. */
int tfti_spd_solve(int n, double *A, double *b);
/* QR update: R (n x n upper, ld n) and B (b x n, ld ldb) -> new R of
 * [R; B]; B is destroyed. work holds tfti_qr_work_size(n, b) doubles. */
size_t tfti_qr_work_size(int n, int b);
int tfti_qr_update(int n, int b, int ldb, double *R, double *B,
                   double *work);

#endif
