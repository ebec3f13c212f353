/* frames.c - the normalisations of the three views (Section 6 step 1). */
#include "pipeline/pipeline.h"

int tfti_job_frames(const tfti_job *j, tfti_frames *f)
{
    for (int v = 0; v < 3; v++) {
        int rc = tfti_normalization(&j->in, v, f->N[v]);
        if (rc)
            return tfti_fail_at(j->c->msg, rc, "cannot normalise", "view",
                                (size_t)v + 1);
        tfti_normalization_inverse(f->N[v], f->Ninv[v]);
    }
    return TFT_OK;
}
