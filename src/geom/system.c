/* system.c - storage of A t = 0 (see system.h for the two modes). */
#include <math.h>
#include <string.h>
#include "geom/system.h"

#define M_DOUBLES (27 * 27 + 216 + 96) /* G or R, moments */

/* The main block: M and the moments, and in GRAM mode the factor R. */
static size_t main_bytes(int mode)
{
    return (M_DOUBLES + (mode == TFTI_SYS_GRAM ? 27 * 27 : 0)) *
           sizeof(double);
}

/* Rows of the QR block: the input's own count when smaller, so that a
 * minimal problem does not hold a 110 KB block. */
static size_t block_rows(size_t total_rows)
{
    if (total_rows < 1)
        return 1;
    return total_rows < TFTI_BLOCK_ROWS ? total_rows : TFTI_BLOCK_ROWS;
}

static size_t block_bytes(size_t rows) { return rows * 27 * sizeof(double); }

static size_t work_bytes(size_t rows)
{
    return tfti_qr_work_size(27, (int)rows) * sizeof(double);
}

/* Features a GRAM stage holds: all of them when fewer. */
static size_t stage_cap(size_t features)
{
    if (features < 1)
        return 1;
    return features < TFTI_STAGE ? features : TFTI_STAGE;
}

static size_t stage_bytes(size_t cap)
{
    return tfti_stage_doubles(cap) * sizeof(double);
}

int tfti_sys_init(const tfti_ctx *c, tfti_sys *s, const tfti_input *in,
                  const tfti_frames *f, const tfti_linear_opts *o, int mode,
                  size_t total_rows)
{
    memset(s, 0, sizeof *s);
    s->in = in;
    s->f = f;
    s->eq = o->eq_per_point;
    s->pw_kind = o->point_weight_kind;
    s->mode = mode;
    s->M = tfti_alloc(c, main_bytes(mode));
    if (!s->M)
        return TFT_ERR_NOMEM;
    memset(s->M, 0, main_bytes(mode));
    s->mom = s->M + 27 * 27;
    s->pmom = s->mom + 216;
    if (mode != TFTI_SYS_QR) {
        s->R = s->M + M_DOUBLES;
        s->stage_cap = stage_cap(in->n + in->m);
        if (!(s->stage = tfti_alloc(c, stage_bytes(s->stage_cap)))) {
            tfti_sys_free(c, s);
            return TFT_ERR_NOMEM;
        }
        return TFT_OK;
    }
    s->blk_rows = block_rows(total_rows);
    s->blk = tfti_alloc(c, block_bytes(s->blk_rows));
    s->work = tfti_alloc(c, work_bytes(s->blk_rows));
    if (!s->blk || !s->work) {
        tfti_sys_free(c, s);
        return TFT_ERR_NOMEM;
    }
    return TFT_OK;
}

void tfti_sys_free(const tfti_ctx *c, tfti_sys *s)
{
    tfti_free(c, s->stage, stage_bytes(s->stage_cap));
    tfti_free(c, s->M, main_bytes(s->mode));
    tfti_free(c, s->blk, block_bytes(s->blk_rows));
    tfti_free(c, s->work, work_bytes(s->blk_rows));
    s->M = s->blk = s->work = s->R = s->stage = NULL;
}

void tfti_sys_workspace(tfti_wsum *w, size_t total_rows, size_t features)
{
    size_t b = block_rows(total_rows);
    tfti_wsum gram = {0, 0}, qr = {0, 0};
    tfti_wsum_block(&gram, main_bytes(TFTI_SYS_GRAM));
    tfti_wsum_block(&gram, stage_bytes(stage_cap(features)));
    tfti_wsum_block(&qr, main_bytes(TFTI_SYS_QR));
    tfti_wsum_block(&qr, block_bytes(b));
    tfti_wsum_block(&qr, work_bytes(b));
    tfti_wsum_add_max(w, &gram, &qr);
}

/* GRAM: symmetrise G from its lower triangle, then R = chol(G + shift I).
 * The shift (1e-13 of the mean diagonal) moves every eigenvalue alike, so
 * the eigenvectors are those of G. */
static int factor_gram(tfti_sys *s)
{
    double tr = 0.0;
    tfti_stage_flush(s);
    tfti_moments_fold_pair(s->pmom, s->mom);
    tfti_moments_expand(s->mom, s->M);
    for (int c = 0; c < 27; c++) {
        for (int r = 0; r < c; r++)
            s->M[r + 27 * c] = s->M[c + 27 * r];
        tr += s->M[c + 27 * c];
    }
    s->shift = 1e-13 * (tr / 27.0 + 1e-300);
    memcpy(s->R, s->M, 27 * 27 * sizeof(double)); /* factored in place */
    for (int c = 0; c < 27; c++)
        s->R[c + 27 * c] += s->shift;
    int rc = tfti_cholesky_upper(27, s->R);
    for (int c = 0; c < 27; c++) /* the triangle only */
        for (int r = c + 1; r < 27; r++)
            s->R[r + 27 * c] = 0.0;
    return rc;
}

int tfti_sys_flush(tfti_sys *s)
{
    int rc = TFT_OK;
    if (s->mode == TFTI_SYS_GRAM)
        return factor_gram(s);
    if (s->blk_used > 0) {
        rc = tfti_qr_update(27, (int)s->blk_used, (int)s->blk_rows, s->M,
                            s->blk, s->work);
        s->blk_used = 0;
    }
    return rc;
}

int tfti_sys_add(tfti_sys *s, const double *rows, int nrows)
{
    if (s->mode == TFTI_SYS_GRAM) {
        tfti_gram_rows(rows, nrows, s->M);
        s->rows += (size_t)nrows;
        return TFT_OK;
    }
    for (int r = 0; r < nrows; r++, s->rows++) {
        if (s->blk_used == s->blk_rows) {
            int rc = tfti_sys_flush(s);
            if (rc)
                return rc;
        }
        double *dst = s->blk + s->blk_used++;
        for (int c = 0; c < 27; c++)
            dst[s->blk_rows * (size_t)c] = rows[27 * r + c];
    }
    return TFT_OK;
}

void tfti_sys_clear(tfti_sys *s)
{
    memset(s->M, 0, M_DOUBLES * sizeof(double));
    s->staged9 = s->staged4 = 0;
    s->rows = 0;
    s->blk_used = 0;
}

const double *tfti_sys_matrix(const tfti_sys *s)
{
    return s->mode == TFTI_SYS_GRAM ? s->R : s->M;
}
