/* system.c - storage of A t = 0 (see system.h for the two modes). */
#include <math.h>
#include <string.h>
#include "geom/system.h"

#define TRIANGLE_BYTES (27 * 27 * sizeof(double))
#define M_BYTES ((27 * 27 + 216 + 96) * sizeof(double)) /* G or R, moments */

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
    s->M = tfti_alloc(c, M_BYTES);
    if (!s->M)
        return TFT_ERR_NOMEM;
    memset(s->M, 0, M_BYTES);
    s->mom = s->M + 27 * 27;
    s->pmom = s->mom + 216;
    if (mode != TFTI_SYS_QR)
        return TFT_OK;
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
    tfti_free(c, s->M, M_BYTES);
    tfti_free(c, s->blk, block_bytes(s->blk_rows));
    tfti_free(c, s->work, work_bytes(s->blk_rows));
    s->M = s->blk = s->work = NULL;
}

void tfti_sys_workspace(tfti_wsum *w, size_t total_rows)
{
    size_t b = block_rows(total_rows);
    tfti_wsum_block(w, M_BYTES);
    tfti_wsum_block(w, block_bytes(b)); /* QR holds more than GRAM */
    tfti_wsum_block(w, work_bytes(b));
}

/* GRAM: symmetrise G from its lower triangle, then R = chol(G + shift I).
 * The shift (1e-13 of the mean diagonal) moves every eigenvalue alike, so
 * the eigenvectors are those of G. */
static int factor_gram(tfti_sys *s)
{
    double tr = 0.0, A[27 * 27];
    tfti_moments_fold_pair(s->pmom, s->mom);
    tfti_moments_expand(s->mom, s->M);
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

void tfti_sys_mark(const tfti_sys *s, double *saved, size_t *saved_rows)
{
    memcpy(saved, s->M, TRIANGLE_BYTES);
    *saved_rows = s->rows;
}

void tfti_sys_reset(tfti_sys *s, const double *saved, size_t saved_rows)
{
    memcpy(s->M, saved, TRIANGLE_BYTES);
    memset(s->mom, 0, (216 + 96) * sizeof(double)); /* saved after a flush */
    s->rows = saved_rows;
    s->blk_used = 0;
}

const double *tfti_sys_matrix(const tfti_sys *s)
{
    return s->mode == TFTI_SYS_GRAM ? s->R : s->M;
}
