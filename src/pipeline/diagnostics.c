/* diagnostics.c - one degeneracy indicator of the job's last solve. A
 * solve whose null space was clearly one-dimensional measured only the
 * cheap ones (geom/degeneracy.c); the rest are measured here, on demand,
 * from what the solve kept (its input, the linear tensor, the singular
 * values), into a copy: asking changes nothing. */
#include "pipeline/pipeline.h"

int tfti_job_diagnostic(const tfti_job *j, int key, double *value)
{
    tfti_diag d = j->diag;
    tfti_frames f;
    if (!d.valid)
        return TFT_ERR_NOT_SOLVED;
    if (!d.complete) {
        tfti_job quiet = *j;
        tfti_ctx c = {j->c->mem, NULL};
        double t[27], sv[27];
        quiet.c = &c;
        for (int k = 0; k < 27; k++) {
            t[k] = d.t[k];
            sv[k] = d.sv[k];
        }
        if (tfti_job_frames(&quiet, &f) != TFT_OK ||
            tfti_diag_measure(&j->in, &f, t, sv, 1, &d) != TFT_OK)
            return TFT_ERR_LAPACK;
    }
    *value = d.value[key];
    return TFT_OK;
}
