/*
 * degeneracy.c - is the tensor determined by the equations, and if not,
 * which configuration is to blame? Indicators: degeneracy_measure.c.
 *
 * Policy. Exact data: the tensor is undetermined when s26 <= 1e-9 s1 (A
 * has a null space of dimension >= 2); the code names the cause whose
 * indicator vanishes (below REL of the image spread), else DEGENERATE
 * (too few independent equations, e.g. duplicates). Noise never leaves
 * s26 at 0, so a second test is opened ("gated") when the null space is
 * not clearly one-dimensional, s27/s26 > 0.25 or s26/s1 < 1e-6, and the
 * tensor is then rejected only if a geometric cause explains the data
 * within the noise sigma that the linear tensor's own residuals imply
 * (degeneracy_measure.c). Each indicator is the RMS of the r residuals of
 * a fit that leaves d degrees of freedom (a homography on 7 points: 14
 * per direction, 6), so in a degenerate scene it is sqrt(d / r) times the
 * fit's noise per dof, and with few dof it is also small by chance: the
 * cause is named when the indicator, at the upper 95 % confidence bound
 * of that per-dof noise, lies within KAPPA sigma (a homography's per-dof
 * error is about 2 sigma: noise in both views), that per-dof tolerance
 * capped at CAP of the image spread (a wild tensor must not make every
 * model look alike); a fit with no dof explains any data and names no
 * cause. For a homography on 7, 8 and 20 points the tolerance is 2.0,
 * 2.5 and 4.2 sigma, at most 1.5, 1.9 and 3.2 % of the spread (before:
 * 3 times a sigma taken too high by sqrt(r / (r - 26)), 6.0, 6.9 and 3.7
 * of the present sigma, at most 3 %). Measured (tests/bench/
 * study_degeneracy, 5000 random scenes a row): random 7- and 8-point
 * scenes refused in none at 0.5 and 1 px and one at 2 px, each fitted by
 * a homography as closely as a degenerate scene is (before: 13-27 and
 * 6-8); the noisy families of check_degeneracy.c (10+ points or 40 lines)
 * caught as before up to 1 px (but one collinear scene of 500 at 0.1 px
 * whose sigma came out 0.27 of the true one) and more often at 2 px;
 * degenerate scenes of 7 or 8 noisy points much less often (8-point C1 =
 * C2 at 1 px: 86 % against 96 %; planar: 38 against 89 %), their few dof
 * rarely proving it. The real VGG triples pass, the corridor's views 1-2
 * (forward motion) with their homography error 5x the noise. Beyond the
 * cap a degenerate scene goes undetected. Causes, in this order:
 *  - COLLINEAR: one image's points and endpoints on one line: all of the
 *    structure on a plane through that camera's centre, degenerate whatever
 *    the singular values say, so tested even when not gated;
 *  - CONCURRENT: every view's lines through one point, and fewer than 7
 *    points (7 points fix the tensor whatever the lines do);
 *  - PLANAR: homographies relate two pairs of views, hence all three;
 *  - COINCIDENT_CENTRES: one pair only (no parallax between them); for
 *    C2 = C3, 8 points still fix the tensor (it is then the epipolar
 *    geometry of views 1-2, on which lines give no equation), so that pair
 *    needs fewer points.
 */
#include <math.h>
#include <string.h>
#include "geom/degeneracy.h"

#define GAP_EXACT TFTI_GAP_EXACT
#define GAP_GATE 1e-6
#define RATIO_GATE 0.25
#define KAPPA 6.0
#define CAP 4.5e-2
#define REL 1e-6
#define Z95 1.6449 /* the normal distribution's one-sided 95 % point */

static const char *const pair_name[3] = {"1 and 2", "1 and 3", "2 and 3"};

typedef struct verdict {
    int code;  /* TFT_OK or the cause */
    int pair;  /* COINCIDENT_CENTRES: 0, 1, 2 for views 1-2, 1-3, 2-3 */
    double tol; /* the named cause's (the homographies' for none) */
} verdict;

/* Tolerances (pixels) of the indicators of one solve; < 0: the fit has
 * no residual dof, its indicator says nothing. */
typedef struct tolerance {
    double hom, line, point; /* homography, image line, lines' point */
} tolerance;

static double spread(const tfti_diag *d)
{
    return (d->spread[0] + d->spread[1] + d->spread[2]) / 3.0;
}

static int gated(const tfti_diag *d)
{
    double gap = d->value[TFT_DIAG_NULL_GAP];
    return !(gap > GAP_GATE) || d->value[TFT_DIAG_SV_RATIO] > RATIO_GATE;
}

/* Tolerance factor of the RMS of r residuals of a fit leaving d dof:
 * sqrt(d / r) times the per-dof noise, that noise at its upper 95 %
 * bound sqrt(d / chi2_d) (chi2_d the 5 % point of chi-square with d dof,
 * Wilson-Hilferty; conservative below 2 dof): sqrt(chi2_d / r). -1 when
 * d <= 0 (the fit explains any data). */
static double dof_factor(double r, double d)
{
    if (!(d > 0.0))
        return -1.0;
    double a = 2.0 / (9.0 * d), q = 1.0 - a - Z95 * sqrt(a);
    return q > 0.0 ? sqrt(d * q * q * q / r) : -1.0;
}

static double scaled(double t, double factor, double floor)
{
    return factor < 0.0 ? -1.0 : fmax(t * factor, floor);
}

/* The tolerances for a per-dof noise level t (pixels), at least floor
 * (t = 0: floor). Residuals and dof of the fits (degeneracy_measure.c):
 * a homography, 2 equations per point or line and direction, 8 dof; an
 * image's best line, 1 per point or endpoint, 2 dof; the lines' best
 * common point, 1 per line once the line's own direction is fitted, 2
 * dof. */
static tolerance tolerances(size_t n, size_t m, double t, double floor)
{
    double eq_h = 2.0 * (double)(n + m), eq_l = (double)n + 2.0 * (double)m;
    tolerance r = {scaled(t, dof_factor(eq_h, eq_h - 8.0), floor),
                   scaled(t, dof_factor(eq_l, eq_l - 2.0), floor),
                   scaled(t, dof_factor((double)m, (double)m - 2.0), floor)};
    return r;
}

/* The cause whose indicator is within its tolerance, or TFT_OK. Two pairs
 * related by homographies make the third one too (H23 = H13 H12^-1):
 * PLANAR when two fit (a looser "second pair within 2 tol" rejected a
 * random 10-point scene at 1 px whose fits were 6.5, 7.6 and 3.4 px
 * against 3.6). Points alone fix the tensor when C2 = C3 (8 or more: the
 * epipolar geometry of views 1-2, lines give no equation on it) and
 * whatever the lines do (7 or more), so those causes need fewer points. */
static verdict cause(const tfti_diag *d, size_t n, tolerance tol)
{
    const double *h = d->value + TFT_DIAG_HOMOGRAPHY_12;
    verdict r = {TFT_OK, 0, tol.hom};
    int fit = 0;
    for (int k = 0; k < 3; k++) {
        fit += h[k] <= tol.hom;
        if (h[k] < h[r.pair])
            r.pair = k;
    }
    if (d->value[TFT_DIAG_IMAGE_COLLINEARITY] <= tol.line) {
        r.code = TFT_ERR_COLLINEAR;
        r.tol = tol.line;
    } else if (n < 7 && d->value[TFT_DIAG_LINE_CONCURRENCY] <= tol.point) {
        r.code = TFT_ERR_CONCURRENT;
        r.tol = tol.point;
    } else if (fit >= 2) {
        r.code = TFT_ERR_PLANAR;
    } else if (fit == 1 && (r.pair < 2 || n < 8)) {
        r.code = TFT_ERR_COINCIDENT_CENTRES;
    }
    return r;
}

/* The tolerances of the widened test (see the policy above). */
static tolerance noise_tol(const tfti_diag *d, size_t n, size_t m)
{
    double s = spread(d);
    return tolerances(n, m, fmin(KAPPA * d->noise, CAP * s), REL * s);
}

/* Exact rank deficiency: the data are exact too, so is the cause (the
 * linear tensor is then an arbitrary member of the null space, and the
 * noise its residuals suggest means nothing). Otherwise the widened test;
 * only COLLINEAR goes without the gate. */
static verdict judge(const tfti_diag *d, size_t n, size_t m)
{
    if (!(d->value[TFT_DIAG_NULL_GAP] > GAP_EXACT)) {
        verdict r = cause(d, n, tolerances(n, m, 0.0, REL * spread(d)));
        if (r.code == TFT_OK)
            r.code = TFT_ERR_DEGENERATE;
        return r;
    }
    verdict r = cause(d, n, noise_tol(d, n, m));
    if (r.code != TFT_ERR_COLLINEAR && !gated(d))
        r.code = TFT_OK;
    return r;
}

/* ---- messages ---- */

static void num(tfti_text *t, double v)
{
    t->at = tfti_text_num(t->buf, sizeof t->buf, t->at, v);
}

static void explain(tfti_text *t, const tfti_diag *d, verdict r)
{
    const double *v = d->value;
    switch (r.code) {
    case TFT_ERR_COLLINEAR:
        tfti_put(t, "view ");
        t->at = tfti_text_uint(t->buf, sizeof t->buf, t->at,
                               (size_t)d->collinear_view + 1);
        tfti_put(t, " (RMS ");
        num(t, v[TFT_DIAG_IMAGE_COLLINEARITY]);
        break;
    case TFT_ERR_PLANAR:
        tfti_put(t, "homographies fit views 1-2, 1-3, 2-3 to ");
        for (int k = 0; k < 3; k++) {
            num(t, v[TFT_DIAG_HOMOGRAPHY_12 + k]);
            tfti_put(t, k < 2 ? ", " : "");
        }
        tfti_put(t, " px RMS (");
        break;
    case TFT_ERR_COINCIDENT_CENTRES:
        tfti_put(t, "a homography fits views ");
        tfti_put(t, pair_name[r.pair]);
        tfti_put(t, " to ");
        num(t, v[TFT_DIAG_HOMOGRAPHY_12 + r.pair]);
        tfti_put(t, " px RMS (");
        break;
    case TFT_ERR_CONCURRENT:
        tfti_put(t, "the lines meet in one point in every view (RMS ");
        num(t, v[TFT_DIAG_LINE_CONCURRENCY]);
        break;
    default:
        tfti_put(t, "too few independent equations (");
        break;
    }
    if (r.code == TFT_ERR_COLLINEAR || r.code == TFT_ERR_CONCURRENT)
        tfti_put(t, " px; ");
    tfti_put(t, "tolerance ");
    num(t, r.tol);
    tfti_put(t, " px, s26/s1 ");
    num(t, v[TFT_DIAG_NULL_GAP]);
    tfti_put(t, ", s27/s26 ");
    num(t, v[TFT_DIAG_SV_RATIO]);
    tfti_put(t, ")");
}

static int fail_with(const tfti_ctx *c, const tfti_diag *d, verdict r,
                     const char *what)
{
    tfti_text t = {{0}, 0};
    if (!c->msg)
        return r.code;
    if (what) {
        tfti_put(&t, what);
        tfti_put(&t, ": ");
    }
    explain(&t, d, r);
    return tfti_fail(c->msg, r.code, t.buf);
}

/* Only an undetermined or doubtful null space needs the causes' fits. */
static int needs_fits(const double sv[27])
{
    double gap = sv[0] > 0.0 ? sv[25] / sv[0] : 0.0;
    double ratio = sv[25] > 0.0 ? sv[26] / sv[25] : 1.0;
    return !(gap > GAP_GATE) || ratio > RATIO_GATE;
}

int tfti_degeneracy_check(const tfti_ctx *c, const tfti_input *in,
                          const tfti_frames *f, const double t[27],
                          const double sv[27], tfti_diag *d)
{
    int rc = tfti_diag_measure(c, in, f, t, sv, needs_fits(sv), d);
    if (rc)
        return tfti_fail(c->msg, rc, "degeneracy indicators");
    verdict r = judge(d, in->n, in->m);
    return r.code == TFT_OK ? TFT_OK : fail_with(c, d, r, NULL);
}

int tfti_degeneracy_camera(const tfti_ctx *c, const tfti_input *in,
                           const tfti_frames *f, tfti_diag *d, int rc,
                           const char *what)
{
    verdict r = {TFT_OK, 0, 0.0};
    double t[27], sv[27];
    int m = TFT_OK;
    memcpy(t, d->t, sizeof t);
    memcpy(sv, d->sv, sizeof sv);
    if (rc == TFT_ERR_DEGENERATE && d->valid && !d->complete &&
        (m = tfti_diag_measure(c, in, f, t, sv, 1, d)) != TFT_OK)
        return tfti_fail(c->msg, m, "degeneracy indicators");
    if (rc == TFT_ERR_DEGENERATE && d->valid)
        r = cause(d, in->n, noise_tol(d, in->n, in->m));
    if (r.code == TFT_OK)
        return tfti_fail(c->msg, rc, what);
    return fail_with(c, d, r, what);
}
