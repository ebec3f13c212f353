/*
 * left_out.c - built in the minimal core only (TFT_MINIMAL; src/minimal.txt
 * lists what it leaves out of geom/), in place of:
 *  - degeneracy*.c: the degeneracy test keeps its exact part, s26 <=
 *    1e-9 s1 (the equations leave the tensor undetermined), which fails
 *    with TFT_ERR_DEGENERATE without naming a cause; the indicators that
 *    name one (PLANAR, COLLINEAR, ...) or refuse a noisy degenerate scene
 *    are left out, and tft_get_diagnostic has the singular values' two;
 *  - closed_form.c, direct.c, point_weights.c: the variants of the linear
 *    method the option table takes only the default of there (camera
 *    method recompute, no point or line re-weighting; linear_tensor.c
 *    has no re-weighting passes there), so these are never reached.
 */
#include <string.h>
#include "geom/cameras.h"
#include "geom/degeneracy.h"

/* The indicators of the singular values, all the minimal core has. */
static void sv_indicators(const double t[27], const double sv[27],
                          tfti_diag *d)
{
    memset(d, 0, sizeof *d);
    d->value[TFT_DIAG_NULL_GAP] = sv[0] > 0.0 ? sv[25] / sv[0] : 0.0;
    d->value[TFT_DIAG_SV_RATIO] = sv[25] > 0.0 ? sv[26] / sv[25] : 1.0;
    memcpy(d->t, t, sizeof d->t);
    memcpy(d->sv, sv, sizeof d->sv);
    d->valid = d->complete = 1;
}

int tfti_diag_measure(const tfti_ctx *c, const tfti_input *in,
                      const tfti_frames *f, const double t[27],
                      const double sv[27], int full, tfti_diag *d)
{
    (void)c, (void)in, (void)f, (void)full;
    sv_indicators(t, sv, d);
    return TFT_OK;
}

void tfti_diag_measure_workspace(tfti_wsum *w)
{
    (void)w; /* no allocation */
}

int tfti_degeneracy_check(const tfti_ctx *c, const tfti_input *in,
                          const tfti_frames *f, const double t[27],
                          const double sv[27], tfti_diag *d)
{
    (void)in, (void)f;
    sv_indicators(t, sv, d);
    if (d->value[TFT_DIAG_NULL_GAP] > TFTI_GAP_EXACT)
        return TFT_OK;
    return tfti_fail(c->msg, TFT_ERR_DEGENERATE, "s26 / s1 <= 1e-9");
}

int tfti_degeneracy_camera(const tfti_ctx *c, const tfti_input *in,
                           const tfti_frames *f, tfti_diag *d, int rc,
                           const char *what)
{
    (void)in, (void)f, (void)d;
    return tfti_fail(c->msg, rc, what);
}

int tfti_cameras_closed_form(const double t[27], const double a4[3],
                             const double b4[3], double P2[12],
                             double P3[12])
{
    (void)t, (void)a4, (void)b4, (void)P2, (void)P3;
    return TFT_ERR_UNSUPPORTED;
}

int tfti_cameras_direct(const double t[27], const double a4[3],
                        const double b4[3], double P2[12], double P3[12])
{
    (void)t, (void)a4, (void)b4, (void)P2, (void)P3;
    return TFT_ERR_UNSUPPORTED;
}

/* Unweighted, should they be reached: the solve without re-weighting. */
double tfti_point_weight(int eq, const double u[3][3], const double t[27])
{
    (void)eq, (void)u, (void)t;
    return 1.0;
}

int tfti_point_rows_weighted(int eq, int kind, const double u[3][3],
                             const double t[27], double rows[9 * 27])
{
    (void)kind, (void)t;
    if (eq == 4) {
        tfti_point_rows4(u[0], u[1], u[2], rows);
        return 4;
    }
    tfti_point_rows9(u[0], u[1], u[2], rows);
    return 9;
}
