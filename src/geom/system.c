/* system.c - storage of A t = 0 (see system.h for the three modes). */
#include <math.h>
#include <string.h>
#include "geom/system.h"

int tfti_sys_init(tft_problem *p, tfti_sys *s, int mode, size_t total_rows)
{
    memset(s, 0, sizeof *s);
    s->mode = mode;
    s->full = mode == TFTI_SYS_FULL_A || mode == TFTI_SYS_FULL_N;
    s->ld = s->full ? (total_rows > 27 ? total_rows : 27) : 27;
    s->cap = tfti_mul(tfti_mul(s->ld, 27), sizeof(double));
    s->M = s->cap ? tfti_alloc(p, s->cap) : NULL;
    if (!s->M)
        return TFT_ERR_NOMEM;
    memset(s->M, 0, s->cap);
    if (mode != TFTI_SYS_QR)
        return TFT_OK;
    s->blk = tfti_alloc(p, TFTI_BLOCK_ROWS * 27 * sizeof(double));
    s->work = tfti_alloc(p, tfti_qr_work_size(27, TFTI_BLOCK_ROWS) *
                                sizeof(double));
    if (!s->blk || !s->work) {
        tfti_sys_free(p, s);
        return TFT_ERR_NOMEM;
    }
    return TFT_OK;
}

void tfti_sys_free(tft_problem *p, tfti_sys *s)
{
    tfti_free(p, s->M, s->cap);
    tfti_free(p, s->blk, TFTI_BLOCK_ROWS * 27 * sizeof(double));
    tfti_free(p, s->work,
              tfti_qr_work_size(27, TFTI_BLOCK_ROWS) * sizeof(double));
    s->M = s->blk = s->work = NULL;
}

/* GRAM: symmetrise G from its lower triangle, then R = chol(G + shift I).
 * The shift (1e-13 of the mean diagonal) moves every eigenvalue alike, so
 * the eigenvectors are those of G. */
static int factor_gram(tfti_sys *s)
{
    double tr = 0.0, A[27 * 27];
    for (int c = 0; c < 27; c++) {
        for (int r = 0; r < c; r++)
            s->M[r + 27 * c] = s->M[c + 27 * r];
        tr += s->M[c + 27 * c];
    }
    s->shift = 1e-13 * (tr / 27.0 + 1e-300);
    memcpy(A, s->M, sizeof A);
    for (int c = 0; c < 27; c++)
        A[c + 27 * c] += s->shift;
    int rc = tfti_cholesky_upper(27, A);
    if (rc)
        return rc;
    memset(s->R, 0, sizeof s->R);
    for (int c = 0; c < 27; c++)
        for (int r = 0; r <= c; r++)
            s->R[r + 27 * c] = A[r + 27 * c];
    return TFT_OK;
}

int tfti_sys_flush(tfti_sys *s)
{
    int rc = TFT_OK;
    if (s->mode == TFTI_SYS_GRAM)
        return factor_gram(s);
    if (s->mode == TFTI_SYS_QR && s->blk_used > 0) {
        rc = tfti_qr_update(27, (int)s->blk_used, TFTI_BLOCK_ROWS, s->M,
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
        double *dst;
        size_t ld;
        if (s->full) {
            dst = s->M + s->rows;
            ld = s->ld;
        } else {
            if (s->blk_used == TFTI_BLOCK_ROWS) {
                int rc = tfti_sys_flush(s);
                if (rc)
                    return rc;
            }
            dst = s->blk + s->blk_used++;
            ld = TFTI_BLOCK_ROWS;
        }
        for (int c = 0; c < 27; c++)
            dst[ld * (size_t)c] = rows[27 * r + c];
    }
    return TFT_OK;
}

void tfti_sys_mark(const tfti_sys *s, double *saved, size_t *saved_rows)
{
    if (!s->full)
        memcpy(saved, s->M, 27 * 27 * sizeof(double));
    *saved_rows = s->rows;
}

void tfti_sys_reset(tfti_sys *s, const double *saved, size_t saved_rows)
{
    if (!s->full)
        memcpy(s->M, saved, 27 * 27 * sizeof(double));
    s->rows = saved_rows;
    s->blk_used = 0;
}

size_t tfti_sys_height(const tfti_sys *s)
{
    return s->full ? s->rows : 27;
}

const double *tfti_sys_matrix(const tfti_sys *s, size_t *ld)
{
    *ld = s->full ? s->ld : 27;
    return s->mode == TFTI_SYS_GRAM ? s->R : s->M;
}
