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
        return tfti_cameras_recompute(j->c, s, a4, b4, NULL, Pn[1], Pn[2]);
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

/* The start's SVD the default's alternative is computed from. */
#define SVD_BYTES (TFTI_RECOMPUTE_SMALL_SVD * sizeof(double))

/* The alternative: the cameras of Proposition 2's epipoles e0 where the
 * minimisation moved the epipoles to a4, b4; with svd (the cameras are
 * recomputed) from the minimisation's start, else by the job's method. */
static int alternative(tfti_job *j, const tfti_sys *s, const double t[27],
                       const double e0[6], const double a4[3],
                       const double b4[3], const double *svd, int moved,
                       double (*alt)[12], int *has_alt)
{
    if (svd) {
        if (moved)
            (void)tfti_cameras_recompute(NULL, s, e0, e0 + 3, svd, alt[1],
                                         alt[2]);
        *has_alt = moved;
        return TFT_OK;
    }
#ifdef TFT_MINIMAL /* its cameras are always recomputed (minimal.txt) */
    (void)j, (void)t, (void)e0, (void)a4, (void)b4;
    return TFT_OK;
#else
    if (!memcmp(e0, a4, 3 * sizeof(double)) &&
        !memcmp(e0 + 3, b4, 3 * sizeof(double)))
        return TFT_OK;
    int rc = cameras(j, s, t, e0, e0 + 3, alt);
    *has_alt = rc == TFT_OK;
    return rc == TFT_ERR_NOMEM ? tfti_fail(j->c->msg, rc, "camera matrices")
                               : TFT_OK;
#endif
}

int tfti_estimate(tfti_job *j, const tfti_frames *f, double t[27],
                  double Pn[3][12], double (*alt)[12], int *has_alt)
{
    tfti_sys s;
    double a4[3], b4[3], e0[6], *svd = NULL;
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
        memcpy(e0, a4, sizeof a4);
        memcpy(e0 + 3, b4, sizeof b4);
    }
    int want = !rc && alt && has_alt && want_alternative(j), moved = 0;
    if (want && j->lin.camera_method == TFT_CAMERAS_RECOMPUTE &&
        !(svd = tfti_alloc(j->c, SVD_BYTES)))
        rc = tfti_fail(m, TFT_ERR_NOMEM, "camera matrices");
    if (!rc && j->lin.epipole_method == TFT_EPIPOLES_ALGEBRAIC &&
        (rc = tfti_algebraic_epipoles(j->c, &s, a4, b4, svd, &moved)))
        rc = tfti_fail(m, rc, "epipoles (algebraic minimisation)");
    if (!rc && (rc = cameras(j, &s, t, a4, b4, Pn)) != TFT_OK)
        rc = tfti_degeneracy_camera(j->c, &j->in, f, &j->diag, rc,
                                    "camera matrices");
    if (!rc && want)
        rc = alternative(j, &s, t, e0, a4, b4, svd, moved, alt, has_alt);
    tfti_free(j->c, svd, SVD_BYTES);
    tfti_sys_free(j->c, &s);
    return rc;
}
