/*
 * linear_tensor.c - Section 4: t minimising |A t| with |t| = 1 is the
 * right singular vector of the smallest singular value of A, or of the
 * triangle R with R^T R = A^T A. dgesvd runs with jobu = 'N': U is never
 * formed (Table 1).
 */
#include <math.h>
#include <string.h>
#include "geom/system.h"

/* SVD of the triangle R (a copy, and V^T, on the heap: 11.7 KB is too
 * much stack for small embedded threads); t = last right singular vector.
 * With R from the normal matrix, t is then refined against the equations
 * and sv[26] = |A t| exactly. */
static int null_vector(const tfti_ctx *c, const tfti_sys *s, double t[27],
                       double sv[27])
{
    size_t bytes = 2 * 27 * 27 * sizeof(double);
    double *A = tfti_alloc(c, bytes), *Vt, e = 0.0;
    int rc;
    if (!A)
        return TFT_ERR_NOMEM;
    Vt = A + 27 * 27;
    memcpy(A, tfti_sys_matrix(s), 27 * 27 * sizeof(double));
    rc = tfti_svd_vt(c, 27, 27, A, sv, Vt);
    for (int k = 0; k < 27; k++)
        t[k] = Vt[26 + 27 * k];
    if (!rc && s->mode == TFTI_SYS_GRAM) {
        tfti_refine_null(s, sv, Vt, t, &e);
        for (int i = 0; i < 26; i++) /* singular values of A, not of R */
            sv[i] = sqrt(fmax(sv[i] * sv[i] - s->shift, 0.0));
        sv[26] = sqrt(e);
    }
    tfti_free(c, A, bytes);
    return rc;
}

/* The point rows (weighted by tp, or not), the line rows (by tl), and the
 * flush that completes them: the normal matrix is factored once. QR
 * folds the points' rows before the lines' (one Householder update more
 * than needed): each update flips the signs of R's rows, and with them
 * the sign dgesvd gives t and the recomputed tensor, which the reported
 * cameras and points follow (P2's last column, the points' fourth
 * coordinate: an equivalent reconstruction, but not the same numbers). */
static int build(tfti_sys *s, const double *tp, const double *tl)
{
    int rc = tfti_add_point_rows(s, tp);
    if (!rc && s->mode == TFTI_SYS_QR)
        rc = tfti_sys_flush(s);
    if (!rc)
        rc = tfti_add_line_rows(s, tl);
    return rc ? rc : tfti_sys_flush(s);
}

/* Section 4 re-weighting, for lines (the paper's) and points (towards a
 * geometric distance, point_weights.c): pass k > 0 weights the line rows
 * for k <= line_reweight, and the point rows for k <= point_reweight, by
 * the estimate of pass k - 1; a weighting whose passes are over keeps its
 * last weights. Each pass rebuilds the system from the zero state (no
 * snapshot of it is kept: the memory a re-weighting would need otherwise
 * is counted by every workspace bound, re-weighting or not). */
#ifdef TFT_MINIMAL /* no re-weighting: its option table takes 0 only */
static int solve_in(const tfti_ctx *c, const tfti_linear_opts *o,
                    tfti_sys *s, double t[27], double sv[27])
{
    (void)o;
    int rc = build(s, NULL, NULL);
    return rc ? rc : null_vector(c, s, t, sv);
}
#else
static int solve_in(const tfti_ctx *c, const tfti_linear_opts *o,
                    tfti_sys *s, double t[27], double sv[27])
{
    double tp[27], tl[27];
    int rc = TFT_OK;
    int np = s->in->n > 0 ? o->point_reweight : 0;
    int nl = s->in->m > 0 ? o->line_reweight : 0;
    for (int k = 0; !rc && k <= (np > nl ? np : nl); k++) {
        if (k > 0 && k <= nl)
            memcpy(tl, t, sizeof tl);
        if (k > 0 && k <= np)
            memcpy(tp, t, sizeof tp);
        if (k > 0)
            tfti_sys_clear(s);
        rc = build(s, k > 0 && np > 0 ? tp : NULL,
                   k > 0 && nl > 0 ? tl : NULL);
        if (!rc)
            rc = null_vector(c, s, t, sv);
    }
    return rc;
}
#endif

/* The normal matrix is used while eps * cond(A)^2 stays below 1e-12, the
 * accuracy the refinement then reaches (large, well spread inputs: cond
 * about 15-20); otherwise the equations are folded by Householder QR
 * (eps * cond(A)), which costs about 4x more per correspondence. */
static int well_conditioned(const double sv[27])
{
    double kappa = sv[25] > 0.0 ? sv[0] / sv[25] : HUGE_VAL;
    return 2.2e-16 * kappa * kappa <= 1e-12;
}

int tfti_linear_tensor(const tfti_ctx *c, const tfti_input *in,
                       const tfti_frames *f, const tfti_linear_opts *o,
                       int mode, tfti_sys *s, double t[27], double sv[27])
{
    size_t rows = in->n * (size_t)o->eq_per_point + 2 * in->m;
    if (rows < 270)
        mode = TFTI_SYS_QR; /* tiny inputs: usually ill-conditioned, QR cheap */
    int rc = tfti_sys_init(c, s, in, f, o, mode, rows);
    if (!rc)
        rc = solve_in(c, o, s, t, sv);
    if (mode != TFTI_SYS_GRAM || (!rc && well_conditioned(sv)) ||
        (rc && rc != TFT_ERR_DEGENERATE)) /* DEGENERATE: G not factored */
        return rc;
    tfti_sys_free(c, s);
    rc = tfti_sys_init(c, s, in, f, o, TFTI_SYS_QR, rows);
    return rc ? rc : solve_in(c, o, s, t, sv);
}

/* The SVD's copy of R and its V^T, and its work. */
void tfti_linear_tensor_workspace(tfti_wsum *w)
{
    tfti_wsum_doubles(w, 2 * 27 * 27);
    tfti_wsum_doubles(w, tfti_svd_vt_lwork(27, 27));
}
