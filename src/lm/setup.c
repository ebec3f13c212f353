/* setup.c - the LM problem of a solved handle: the current solution moved
 * into the normalised frames (unit cameras and points, orthonormal line
 * pairs), shared by tft_refine, the tests and the benchmarks. */
#include <string.h>
#include "api/pipeline.h"
#include "lm/lm.h"

int tfti_lm_setup(tft_problem *p, const tfti_frames *f, tfti_lm_problem *lp,
                  tfti_lm_state *s)
{
    memset(lp, 0, sizeof *lp);
    lp->p = p;
    lp->f = f;
    lp->opt = p->lm;
    for (int v = 0; v < 3; v++)
        lp->scale[v] = f->N[v][0];
    memset(s->P[0], 0, sizeof s->P[0]);
    s->P[0][0] = s->P[0][5] = s->P[0][10] = 1.0;
    for (int v = 1; v < 3; v++)
        tfti_camera_to_normalised(f, v, p->res.P + 12 * v, s->P[v]);
    for (size_t i = 0; i < p->n_points; i++)
        tfti_point_to_normalised(f, p->res.X + 4 * i, s->X + 4 * i);
    for (size_t i = 0; i < p->n_lines; i++) {
        double L[8];
        tfti_point_to_normalised(f, p->res.L + 8 * i, L);
        tfti_point_to_normalised(f, p->res.L + 8 * i + 4, L + 4);
        if (!tfti_line_basis(L, s->L + 8 * i))
            return tfti_fail_at(p, TFT_ERR_DEGENERATE,
                                "3D line given by coincident points", "line",
                                i);
    }
    return TFT_OK;
}
