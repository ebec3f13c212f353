/* whole_a.c - see whole_a.h. Built from the library's own lower layers
 * (equation rows, epipoles, camera parameters, the finishing steps), so
 * that only the storage of A and the SVD calls differ. */
#include <lapacke.h>
#include <stdlib.h>
#include <string.h>
#include "geom/cameras.h"
#include "whole_a.h"

/* A (rows x 27, column-major): 9 rows per point (eq. 9), 2 per line. */
static double *build_a(const tfti_input *in, const tfti_frames *f,
                       size_t *rows)
{
    size_t h = 9 * in->n + 2 * in->m, r = 0;
    double *A = malloc(h * 27 * sizeof *A), rw[9 * 27];
    for (size_t i = 0; A && i < in->n; i++) {
        double u[3][3];
        for (int v = 0; v < 3; v++)
            tfti_norm_point(in, f, i, v, u[v]);
        tfti_point_rows9(u[0], u[1], u[2], rw);
        for (int e = 0; e < 9; e++, r++)
            for (int c = 0; c < 27; c++)
                A[r + h * (size_t)c] = rw[27 * e + c];
    }
    for (size_t i = 0; A && i < in->m; i++) {
        double q[3][2][3], l[3][3], w[2] = {1.0, 1.0};
        for (int v = 0; v < 3; v++)
            tfti_norm_line(in, f, i, v, q[v], l[v]);
        tfti_line_rows(q[0], l[1], l[2], w, rw);
        for (int e = 0; e < 2; e++, r++)
            for (int c = 0; c < 27; c++)
                A[r + h * (size_t)c] = rw[27 * e + c];
    }
    *rows = h;
    return A;
}

/* Right singular vectors of the m x n M (destroyed), jobu 'N' or 'A'. */
static int svd(int m, int n, double *M, double *s, double *Vt, int jobu_all)
{
    double *U = jobu_all ? malloc((size_t)m * (size_t)m * sizeof *U) : NULL;
    double dummy = 0.0, *sup = malloc((size_t)n * sizeof *sup);
    lapack_int info = -1;
    if (sup && (!jobu_all || U))
        info = LAPACKE_dgesvd(LAPACK_COL_MAJOR, jobu_all ? 'A' : 'N', 'A', m,
                              n, M, m, s, U ? U : &dummy, U ? m : 1, Vt, n,
                              sup);
    free(U);
    free(sup);
    return info == 0 ? TFT_OK : TFT_ERR_LAPACK;
}

/* Section 5.2 on the whole A: min |A H V' y'|, y' the last right singular
 * vector of the h x 15 matrix A H V'. */
static int recompute(const double *A, size_t h, const double a4[3],
                     const double b4[3], double P2[12], double P3[12],
                     int jobu_all)
{
    double Vp[18 * 15], Ht[18 * 27], s[15], Wt[225], yp[15], y[18];
    double *B = malloc(h * 15 * sizeof *B);
    int rc = B ? tfti_constraint_basis(a4, Vp) : TFT_ERR_NOMEM;
    for (int k = 0; !rc && k < 18; k++) { /* columns H e_k */
        double e[18] = {0.0};
        e[k] = 1.0;
        tfti_h_apply(a4, b4, e, Ht + 27 * k);
    }
    for (int c = 0; !rc && c < 15; c++) /* column c of A H V' */
        for (size_t r = 0; r < h; r++) {
            double acc = 0.0;
            for (int k = 0; k < 18; k++) {
                double ah = 0.0;
                for (int q = 0; q < 27; q++)
                    ah += A[r + h * (size_t)q] * Ht[27 * k + q];
                acc += ah * Vp[k + 18 * c];
            }
            B[r + h * (size_t)c] = acc;
        }
    if (!rc)
        rc = svd((int)h, 15, B, s, Wt, jobu_all);
    free(B);
    for (int c = 0; !rc && c < 15; c++)
        yp[c] = Wt[14 + 15 * c];
    for (int r = 0; !rc && r < 18; r++) {
        y[r] = 0.0;
        for (int c = 0; c < 15; c++)
            y[r] += Vp[r + 18 * c] * yp[c];
    }
    if (!rc)
        tfti_cameras_from_y(a4, b4, y, P2, P3);
    return rc;
}

int wa_solve(tft_problem *p, int jobu_all)
{
    tfti_job *j = &p->job;
    tfti_frames f;
    double t[27], Vt[27 * 27], a4[3], b4[3], Pn[3][12];
    size_t h = 0;
    tfti_results_free(j);
    int rc = tfti_job_frames(j, &f);
    double *A = rc ? NULL : build_a(&j->in, &f, &h);
    double *A2 = A ? malloc(h * 27 * sizeof *A2) : NULL;
    if (!rc && (!A || !A2))
        rc = TFT_ERR_NOMEM;
    if (!rc) {
        memcpy(A2, A, h * 27 * sizeof *A);
        memset(j->res.sv, 0, sizeof j->res.sv);
        rc = svd((int)h, 27, A2, j->res.sv, Vt, jobu_all);
    }
    for (int k = 0; !rc && k < 27; k++)
        t[k] = Vt[26 + 27 * k];
    if (!rc)
        rc = tfti_epipoles(t, a4, b4);
    if (!rc)
        rc = recompute(A, h, a4, b4, Pn[1], Pn[2], jobu_all);
    free(A);
    free(A2);
    return rc ? rc : tfti_finish(j, &f, t, Pn);
}
