/* system.c - storage of A t = 0: streamed into R by QR updates, or whole. */
#include <string.h>
#include "geom/system.h"

int tfti_sys_init(tft_problem *p, tfti_sys *s, int full, size_t total_rows)
{
    memset(s, 0, sizeof *s);
    s->full = full;
    s->ld = full ? (total_rows > 27 ? total_rows : 27) : 27;
    s->cap = tfti_mul(tfti_mul(s->ld, 27), sizeof(double));
    s->M = s->cap ? tfti_alloc(p, s->cap) : NULL;
    if (!s->M)
        return TFT_ERR_NOMEM;
    memset(s->M, 0, s->cap);
    if (full)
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
    memset(s, 0, sizeof *s);
}

int tfti_sys_flush(tfti_sys *s)
{
    int rc = TFT_OK;
    if (!s->full && s->blk_used > 0) {
        rc = tfti_qr_update(27, (int)s->blk_used, TFTI_BLOCK_ROWS, s->M,
                            s->blk, s->work);
        s->rows += s->blk_used;
        s->blk_used = 0;
    }
    return rc;
}

int tfti_sys_add(tfti_sys *s, const double *rows, int nrows)
{
    for (int r = 0; r < nrows; r++) {
        double *dst;
        size_t ld;
        if (s->full) {
            dst = s->M + s->rows++;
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
