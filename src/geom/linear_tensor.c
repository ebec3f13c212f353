/*
 * linear_tensor.c - Section 4: t minimising |A t| with |t| = 1 is the
 * right singular vector of the smallest singular value of A (or of R, as
 * R^T R = A^T A). dgesvd runs with jobu = 'N': U is never formed.
 */
#include <string.h>
#include "geom/system.h"

/* SVD of the stored system; t = last right singular vector. */
static int null_vector(tft_problem *p, const tfti_sys *s, int full_u,
                       double t[27], double sv[27])
{
    size_t h = tfti_sys_height(s);
    size_t bytes = tfti_mul(tfti_mul(h, 27), sizeof(double));
    double Vt[27 * 27], *A = tfti_alloc(p, bytes);
    int rc;
    if (!A)
        return TFT_ERR_NOMEM;
    for (int c = 0; c < 27; c++)
        memcpy(A + h * (size_t)c, s->M + s->ld * (size_t)c, h * sizeof(double));
    for (int i = 0; i < 27; i++)
        sv[i] = 0.0; /* fewer than 27 rows: the missing values are 0 */
    rc = full_u ? tfti_svd_full_u(p, (int)h, 27, A, sv, Vt)
                : tfti_svd_vt(p, (int)h, 27, A, sv, Vt);
    tfti_free(p, A, bytes);
    for (int c = 0; c < 27; c++)
        t[c] = Vt[26 + 27 * c];
    return rc;
}

static int build(tft_problem *p, const tfti_frames *f, tfti_sys *s,
                 const double *t)
{
    int rc = tfti_add_line_rows(p, f, t, s);
    return rc ? rc : tfti_sys_flush(s);
}

/* full: 0 streaming, 1 whole A with jobu = 'A', 2 whole A with 'N'. */
int tfti_linear_tensor(tft_problem *p, const tfti_frames *f, tfti_sys *s,
                       int full, double t[27], double sv[27])
{
    double saved[27 * 27];
    size_t saved_rows = 0;
    int rc = tfti_add_point_rows(p, f, s);
    if (!rc)
        rc = tfti_sys_flush(s);
    if (rc)
        return rc;
    tfti_sys_mark(s, saved, &saved_rows);
    if ((rc = build(p, f, s, NULL)) || (rc = null_vector(p, s, full == 1, t, sv)))
        return rc;
    /* Section 4 re-weighting: each pass weights the line equations by
     * (l1^2 + l2^2)^(-1/2) of the line transferred by the last estimate. */
    for (int it = 0; it < p->line_reweight && p->n_lines > 0; it++) {
        double tprev[27];
        memcpy(tprev, t, sizeof tprev);
        tfti_sys_reset(s, saved, saved_rows);
        if ((rc = build(p, f, s, tprev)) ||
            (rc = null_vector(p, s, full == 1, t, sv)))
            return rc;
    }
    return TFT_OK;
}
