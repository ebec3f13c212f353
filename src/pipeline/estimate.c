/* estimate.c - Sections 4 and 5 in the normalised frames: the linear
 * tensor, its degeneracy test, the epipoles and the cameras. */
#include <string.h>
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

/* The default's guard (issue: the algebraic minimisation can leave a
 * worse reprojection error than Proposition 2's epipoles at minimal
 * counts): up to TFTI_COMPARE_MAX correspondences the cameras of
 * Proposition 2's epipoles are kept too, for tfti_job_solve to compare. */
static int want_alternative(const tfti_job *j)
{
    return j->lin.epipole_method == TFT_EPIPOLES_ALGEBRAIC &&
           j->in.n + j->in.m <= TFTI_COMPARE_MAX;
}

int tfti_estimate(tfti_job *j, const tfti_frames *f, double t[27],
                  double Pn[3][12], double (*alt)[12], int *has_alt)
{
    tfti_sys s;
    double a4[3], b4[3], a0[3], b0[3];
    tfti_msg *m = j->c->msg;
    if (has_alt)
        *has_alt = 0;
    int rc = tfti_linear_tensor(j->c, &j->in, f, &j->lin, TFTI_SYS_GRAM, &s,
                                t, j->res.sv);
    if (rc)
        rc = tfti_fail(m, rc, "solving A t = 0");
    if (!rc) /* undetermined tensor: code of the cause (degeneracy.c) */
        rc = tfti_degeneracy_check(j->c, &j->in, f, t, j->res.sv, &j->diag);
    if (!rc && (rc = tfti_epipoles(t, a4, b4)) != TFT_OK)
        rc = tfti_degeneracy_camera(j->c, &j->in, f, &j->diag, rc,
                                    "epipoles (Proposition 2)");
    if (!rc) {
        memcpy(a0, a4, sizeof a0);
        memcpy(b0, b4, sizeof b0);
    }
    if (!rc && j->lin.epipole_method == TFT_EPIPOLES_ALGEBRAIC &&
        (rc = tfti_algebraic_epipoles(j->c, &s, a4, b4)) != TFT_OK)
        rc = tfti_fail(m, rc, "epipoles (algebraic minimisation)");
    if (!rc && (rc = cameras(j, &s, t, a4, b4, Pn)) != TFT_OK)
        rc = tfti_degeneracy_camera(j->c, &j->in, f, &j->diag, rc,
                                    "camera matrices");
    if (!rc && alt && has_alt && want_alternative(j) &&
        (memcmp(a0, a4, sizeof a0) || memcmp(b0, b4, sizeof b0))) {
        int ra = cameras(j, &s, t, a0, b0, alt);
        *has_alt = ra == TFT_OK;
        if (ra == TFT_ERR_NOMEM)
            rc = tfti_fail(m, ra, "camera matrices");
    }
    tfti_sys_free(j->c, &s);
    return rc;
}
