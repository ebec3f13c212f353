/* diagnostics.c - one degeneracy indicator of the job's last solve. A
 * solve whose null space was clearly one-dimensional measured only the
 * cheap ones (geom/degeneracy.c); the rest are measured here, on demand,
 * from what the solve kept (its input, the linear tensor, the singular
 * values), into a copy: asking changes nothing but for the memory the
 * measurement holds meanwhile (tfti_diagnostic_workspace). */
#include "pipeline/pipeline.h"

int tfti_job_diagnostic(const tfti_job *j, int key, double *value)
{
    tfti_diag d = j->diag;
    tfti_frames f;
    if (!d.valid)
        return TFT_ERR_NOT_SOLVED;
    if (!d.complete) {
        tfti_ctx c = {j->c->mem, NULL}; /* quiet: j's message stays */
        double t[27], sv[27];
        for (int k = 0; k < 27; k++) {
            t[k] = d.t[k];
            sv[k] = d.sv[k];
        }
        int rc = tfti_input_frames(&c, &j->in, &f);
        if (rc || (rc = tfti_diag_measure(&c, &j->in, &f, t, sv, 1, &d)))
            return rc;
    }
    *value = d.value[key];
    return TFT_OK;
}
