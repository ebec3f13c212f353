/* frames.c - the normalisations of the three views (Section 6 step 1). */
#include "pipeline/pipeline.h"

int tfti_input_frames(const tfti_ctx *c, const tfti_input *in,
                      tfti_frames *f)
{
    for (int v = 0; v < 3; v++) {
        int rc = tfti_normalization(in, v, f->N[v]);
        if (rc)
            return tfti_fail_at(c->msg, rc, "cannot normalise", "view",
                                (size_t)v + 1);
        tfti_normalization_inverse(f->N[v], f->Ninv[v]);
    }
    return TFT_OK;
}

int tfti_job_frames(const tfti_job *j, tfti_frames *f)
{
    return tfti_input_frames(j->c, &j->in, f);
}
