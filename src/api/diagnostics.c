/* diagnostics.c - tft_get_diagnostic: the degeneracy indicators of the last
 * tft_solve (measured by geom/degeneracy_measure.c, kept in the job). */
#include "api/handle.h"

int tft_get_diagnostic(const tft_problem *p, int key, double *value)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (!value || key < TFT_DIAG_NULL_GAP ||
        key > TFT_DIAG_IMAGE_COLLINEARITY)
        return TFT_ERR_INVALID_ARGUMENT;
#ifdef TFT_MINIMAL
    if (key > TFT_DIAG_SV_RATIO) /* the cause indicators: geom/minimal.c */
        return p->job.diag.valid ? TFT_ERR_UNSUPPORTED : TFT_ERR_NOT_SOLVED;
#endif
    return tfti_job_diagnostic(&p->job, key, value);
}
