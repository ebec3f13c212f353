/*
 * linear_tensor.c - Section 4: t minimising |A t| with |t| = 1 is the
 * right singular vector of the smallest singular value of A, or of the
 * triangle R with R^T R = A^T A. dgesvd runs with jobu = 'N': U is never
 * formed (Table 1).
 */
#include <math.h>
#include <string.h>
#include "geom/system.h"

/* SVD of the stored system (R or A); t = last right singular vector.
 * With R from the normal matrix, t is then refined against the equations
 * and sv[26] = |A t| exactly. */
static int null_vector(tft_problem *p, const tfti_frames *f,
                       const tfti_sys *s, int full_u, double t[27],
                       double sv[27])
{
    size_t h = tfti_sys_height(s), ld = 0;
    const double *M = tfti_sys_matrix(s, &ld);
    size_t bytes = tfti_mul(tfti_mul(h, 27), sizeof(double));
    double Vt[27 * 27], *A = tfti_alloc(p, bytes), e = 0.0;
    int rc;
    if (!A)
        return TFT_ERR_NOMEM;
    for (int c = 0; c < 27; c++)
        memcpy(A + h * (size_t)c, M + ld * (size_t)c, h * sizeof(double));
    for (int i = 0; i < 27; i++)
        sv[i] = 0.0; /* fewer than 27 rows: the missing values are 0 */
    rc = full_u ? tfti_svd_full_u(p, (int)h, 27, A, sv, Vt)
                : tfti_svd_vt(p, (int)h, 27, A, sv, Vt);
    tfti_free(p, A, bytes);
    for (int c = 0; c < 27; c++)
        t[c] = Vt[26 + 27 * c];
    if (rc || s->mode != TFTI_SYS_GRAM)
        return rc;
    tfti_refine_null(p, f, s, sv, Vt, t, &e);
    for (int i = 0; i < 26; i++) /* singular values of A, not of R */
        sv[i] = sqrt(fmax(sv[i] * sv[i] - s->shift, 0.0));
    sv[26] = sqrt(e);
    return TFT_OK;
}

static int build(tft_problem *p, const tfti_frames *f, tfti_sys *s,
                 const double *t)
{
    int rc = tfti_add_line_rows(p, f, t, s);
    return rc ? rc : tfti_sys_flush(s);
}

/* Section 4 re-weighting, for lines (the paper's) and points (towards a
 * geometric distance, point_weights.c): pass k > 0 weights the line rows
 * for k <= line_reweight, and rebuilds the point rows weighted for
 * k <= point_reweight, by the estimate of pass k - 1; a weighting whose
 * passes are over keeps its last weights. */
static int solve_in(tft_problem *p, const tfti_frames *f, tfti_sys *s,
                    double t[27], double sv[27])
{
    double tp[27], tl[27], *empty, *saved;
    size_t empty_rows = 0, saved_rows = 0, snap = 2 * 27 * 27 * sizeof(double);
    int full_u = s->mode == TFTI_SYS_FULL_A, rc = TFT_OK;
    int np = p->n_points > 0 ? p->point_reweight : 0;
    int nl = p->n_lines > 0 ? p->line_reweight : 0;
    if (np == 0 && nl == 0) { /* one pass, nothing to restore */
        rc = tfti_add_point_rows(p, f, NULL, s);
        if (!rc)
            rc = tfti_sys_flush(s);
        if (!rc)
            rc = build(p, f, s, NULL);
        return rc ? rc : null_vector(p, f, s, full_u, t, sv);
    }
    /* the two snapshots of the system live on the heap: 11.7 KB of stack
     * is too much for small embedded threads */
    if (!(empty = tfti_alloc(p, snap)))
        return TFT_ERR_NOMEM;
    saved = empty + 27 * 27;
    tfti_sys_mark(s, empty, &empty_rows);
    for (int k = 0; !rc && k <= (np > nl ? np : nl); k++) {
        if (k > 0 && k <= nl)
            memcpy(tl, t, sizeof tl);
        if (k <= np) {
            if (k > 0) {
                memcpy(tp, t, sizeof tp);
                tfti_sys_reset(s, empty, empty_rows);
            }
            rc = tfti_add_point_rows(p, f, k > 0 ? tp : NULL, s);
            if (!rc)
                rc = tfti_sys_flush(s);
            tfti_sys_mark(s, saved, &saved_rows);
        } else {
            tfti_sys_reset(s, saved, saved_rows);
        }
        if (!rc)
            rc = build(p, f, s, k > 0 && nl > 0 ? tl : NULL);
        if (!rc)
            rc = null_vector(p, f, s, full_u, t, sv);
    }
    tfti_free(p, empty, snap);
    return rc;
}

/* The normal matrix is used while eps * cond(A)^2 stays below 1e-12, the
 * accuracy the refinement then reaches (large, well spread inputs: cond
 * about 15-20); otherwise the equations are folded by Householder QR
 * (eps * cond(A)), which costs about 4x more per correspondence. */
static int well_conditioned(const double sv[27])
{
    double kappa = sv[25] > 0.0 ? sv[0] / sv[25] : HUGE_VAL;
    return 2.2e-16 * kappa * kappa <= 1e-12;
}

int tfti_linear_tensor(tft_problem *p, const tfti_frames *f, tfti_sys *s,
                       int mode, double t[27], double sv[27])
{
    size_t rows = p->n_points * (size_t)p->eq_per_point + 2 * p->n_lines;
    if (mode == TFTI_SYS_GRAM && rows < 270)
        mode = TFTI_SYS_QR; /* tiny inputs: usually ill-conditioned, QR cheap */
    int rc = tfti_sys_init(p, s, mode, rows);
    if (!rc)
        rc = solve_in(p, f, s, t, sv);
    if (mode != TFTI_SYS_GRAM || (!rc && well_conditioned(sv)) ||
        (rc && rc != TFT_ERR_DEGENERATE)) /* DEGENERATE: G not factored */
        return rc;
    tfti_sys_free(p, s);
    rc = tfti_sys_init(p, s, TFTI_SYS_QR, rows);
    return rc ? rc : solve_in(p, f, s, t, sv);
}
