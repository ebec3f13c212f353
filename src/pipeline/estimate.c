/* estimate.c - Sections 4 and 5 in the normalised frames: the linear
 * tensor, its degeneracy test, the epipoles and the cameras. */
#include "geom/cameras.h"
#include "pipeline/pipeline.h"

/* Section 5: cameras by the chosen method (5.2 by default). */
static int cameras(tfti_job *j, const tfti_sys *s, const double t[27],
                   const double a4[3], const double b4[3], double Pn[3][12])
{
    switch (j->lin.camera_method) {
    case TFT_CAMERAS_CLOSED_FORM:
        return tfti_cameras_closed_form(t, a4, b4, Pn[1], Pn[2]);
    case TFT_CAMERAS_DIRECT:
        return tfti_cameras_direct(t, a4, b4, Pn[1], Pn[2]);
    default:
        return tfti_cameras_recompute(j->c, s, a4, b4, Pn[1], Pn[2]);
    }
}

int tfti_estimate(tfti_job *j, const tfti_frames *f, double t[27],
                  double Pn[3][12])
{
    tfti_sys s;
    double a4[3], b4[3];
    tfti_msg *m = j->c->msg;
    int rc = tfti_linear_tensor(j->c, &j->in, f, &j->lin, TFTI_SYS_GRAM, &s,
                                t, j->res.sv);
    if (rc)
        rc = tfti_fail(m, rc, "solving A t = 0");
    if (!rc) /* undetermined tensor: code of the cause (degeneracy.c) */
        rc = tfti_degeneracy_check(j->c, &j->in, f, t, j->res.sv, &j->diag);
    if (!rc && (rc = tfti_epipoles(t, a4, b4)) != TFT_OK)
        rc = tfti_degeneracy_camera(j->c, &j->in, f, &j->diag, rc,
                                    "epipoles (Proposition 2)");
    if (!rc && j->lin.epipole_method == TFT_EPIPOLES_ALGEBRAIC &&
        (rc = tfti_algebraic_epipoles(j->c, &s, a4, b4)) != TFT_OK)
        rc = tfti_fail(m, rc, "epipoles (algebraic minimisation)");
    if (!rc && (rc = cameras(j, &s, t, a4, b4, Pn)) != TFT_OK)
        rc = tfti_degeneracy_camera(j->c, &j->in, f, &j->diag, rc,
                                    "camera matrices");
    tfti_sys_free(j->c, &s);
    return rc;
}
