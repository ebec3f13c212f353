/* solve.c - the linear pipeline of Section 6, driven step by step. */
#include <math.h>
#include <string.h>
#include "geom/cameras.h"
#include "geom/degeneracy.h"
#include "api/pipeline.h"

/* N = [k 0 -k cx; 0 k -k cy; 0 0 1] has the exact inverse [1/k 0 cx;
 * 0 1/k cy; 0 0 1]. tfti_inv3's relative test would call N singular for
 * a tiny k (an image with a far-away point) and leave Ninv unset. */
static void invert_normalization(const double N[9], double Ninv[9])
{
    memset(Ninv, 0, 9 * sizeof(double));
    Ninv[0] = Ninv[4] = 1.0 / N[0];
    Ninv[2] = -N[2] / N[0];
    Ninv[5] = -N[5] / N[4];
    Ninv[8] = 1.0;
}

int tfti_make_frames(tft_problem *p, tfti_frames *f)
{
    for (int v = 0; v < 3; v++) {
        int rc = tfti_normalization(p, v, f->N[v]);
        if (rc)
            return tfti_fail_at(p, rc, "cannot normalise", "view",
                                (size_t)v + 1);
        invert_normalization(f->N[v], f->Ninv[v]);
    }
    return TFT_OK;
}

/* Sections 4 and 5 in the normalised frame: tensor, epipoles, cameras. */
int tfti_estimate(tft_problem *p, const tfti_frames *f, int full,
                  double t[27], double Pn[3][12])
{
    tfti_sys s;
    double a4[3], b4[3];
    int rc = tfti_linear_tensor(p, f, &s, full, t, p->res.sv);
    if (rc)
        rc = tfti_fail(p, rc, "solving A t = 0");
    if (!rc) /* undetermined tensor: code of the cause (degeneracy.c) */
        rc = tfti_degeneracy_check(p, f, t, p->res.sv);
    if (!rc && (rc = tfti_epipoles(t, a4, b4)) != TFT_OK)
        rc = tfti_degeneracy_camera(p, rc, "epipoles (Proposition 2)");
    if (!rc && p->epipole_method == TFT_EPIPOLES_ALGEBRAIC &&
        (rc = tfti_algebraic_epipoles(p, f, &s, a4, b4, NULL)) != TFT_OK)
        rc = tfti_fail(p, rc, "epipoles (algebraic minimisation)");
    if (!rc) {
        if (p->camera_method == TFT_CAMERAS_CLOSED_FORM)
            rc = tfti_cameras_closed_form(t, a4, b4, Pn[1], Pn[2]);
        else if (p->camera_method == TFT_CAMERAS_DIRECT)
            rc = tfti_cameras_direct(t, a4, b4, Pn[1], Pn[2]);
        else
            rc = tfti_cameras_recompute(p, f, &s, a4, b4, Pn[1], Pn[2]);
        if (rc)
            rc = tfti_degeneracy_camera(p, rc, "camera matrices");
    }
    tfti_sys_free(p, &s);
    return rc;
}

int tfti_solve_mode(tft_problem *p, int full)
{
    tfti_frames f;
    double t[27], Pn[3][12];
    int rc = tfti_check(p);
    if (rc)
        return rc;
    tfti_results_free(p);
    p->msg[0] = '\0';
    for (int i = 0; i < 16; i++) /* results are in the P1 = [I|0] frame */
        p->frame_inv[i] = i % 5 == 0 ? 1.0 : 0.0;
    if (2 * p->n_lines + 4 * p->n_points < 26)
        return tfti_fail(p, TFT_ERR_TOO_FEW, "need 7 points, 13 lines or a mix");
    if ((rc = tfti_make_frames(p, &f)) || (rc = tfti_estimate(p, &f, full, t, Pn)))
        return rc;
    return tfti_finish(p, &f, t, Pn);
}

int tft_solve(tft_problem *p) { return tfti_solve_mode(p, 0); }
