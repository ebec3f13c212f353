/* problem.c - what stays constant during one refinement. */
#include <string.h>
#include "lm/lm.h"

void tfti_lm_problem_init(tfti_lm_problem *lp, const tfti_ctx *c,
                          const tfti_input *in, const tfti_frames *f,
                          const tfti_lm_options *o)
{
    memset(lp, 0, sizeof *lp);
    lp->c = c;
    lp->in = in;
    lp->f = f;
    lp->opt = *o;
    lp->refit = TFTI_LM_REFIT;
    for (int v = 0; v < 3; v++)
        lp->scale[v] = f->N[v][0]; /* normalised units per pixel */
}
