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
 * within the noise: its indicator is at most KAPPA times the noise sigma
 * that the linear tensor's own residuals imply (degeneracy_measure.c), so
 * that a homography or a pencil fits about as well as the tensor (whose
 * homography error is about 2 sigma in a planar scene), that tolerance
 * capped at CAP of the image spread (a wild tensor must not make every
 * model look alike). Measured (check_degeneracy.c, and 30 seeds per case
 * on the synthetic 600 px images): caught up to about 1 px of noise, and
 * no determined scene rejected up to 2 px; the real VGG triples pass, the
 * corridor's views 1-2 (forward motion) with their homography error 5x
 * the noise. Beyond the cap a degenerate scene goes undetected. Causes,
 * in this order:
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
#define KAPPA 3.0
#define CAP 3e-2
#define REL 1e-6

static const char *const pair_name[3] = {"1 and 2", "1 and 3", "2 and 3"};

typedef struct verdict {
    int code;  /* TFT_OK or the cause */
    int pair;  /* COINCIDENT_CENTRES: 0, 1, 2 for views 1-2, 1-3, 2-3 */
    double tol;
} verdict;

static double spread(const tfti_diag *d)
{
    return (d->spread[0] + d->spread[1] + d->spread[2]) / 3.0;
}

static int gated(const tfti_diag *d)
{
    double gap = d->value[TFT_DIAG_NULL_GAP];
    return !(gap > GAP_GATE) || d->value[TFT_DIAG_SV_RATIO] > RATIO_GATE;
}

/* The cause whose indicator is within tol, or TFT_OK. Two pairs related
 * by homographies make the third one too (H23 = H13 H12^-1): PLANAR when
 * two fit (a looser "second pair within 2 tol" rejected a random 10-point
 * scene at 1 px whose fits were 6.5, 7.6 and 3.4 px against 3.6).
 * Points alone fix the tensor when C2 = C3 (8 or more: the epipolar
 * geometry of views 1-2, lines give no equation on it) and whatever the
 * lines do (7 or more), so those causes need fewer points. */
static verdict cause(const tfti_diag *d, size_t n, size_t m, double tol)
{
    const double *h = d->value + TFT_DIAG_HOMOGRAPHY_12;
    verdict r = {TFT_OK, 0, tol};
    int fit = 0;
    for (int k = 0; k < 3; k++) {
        fit += h[k] <= tol;
        if (h[k] < h[r.pair])
            r.pair = k;
    }
    if (d->value[TFT_DIAG_IMAGE_COLLINEARITY] <= tol)
        r.code = TFT_ERR_COLLINEAR;
    else if (m >= 3 && n < 7 && d->value[TFT_DIAG_LINE_CONCURRENCY] <= tol)
        r.code = TFT_ERR_CONCURRENT;
    else if (fit >= 2)
        r.code = TFT_ERR_PLANAR;
    else if (fit == 1 && (r.pair < 2 || n < 8))
        r.code = TFT_ERR_COINCIDENT_CENTRES;
    return r;
}

/* tol of the widened test (see the policy above). */
static double noise_tol(const tfti_diag *d)
{
    double s = spread(d);
    return fmax(fmin(KAPPA * d->noise, CAP * s), REL * s);
}

/* Exact rank deficiency: the data are exact too, so is the cause (the
 * linear tensor is then an arbitrary member of the null space, and the
 * noise its residuals suggest means nothing). Otherwise the widened test;
 * only COLLINEAR goes without the gate. */
static verdict judge(const tfti_diag *d, size_t n, size_t m)
{
    if (!(d->value[TFT_DIAG_NULL_GAP] > GAP_EXACT)) {
        verdict r = cause(d, n, m, REL * spread(d));
        if (r.code == TFT_OK)
            r.code = TFT_ERR_DEGENERATE;
        return r;
    }
    verdict r = cause(d, n, m, noise_tol(d));
    if (r.code != TFT_ERR_COLLINEAR && !gated(d))
        r.code = TFT_OK;
    return r;
}

/* ---- messages ---- */

typedef struct text {
    char buf[TFTI_MSG_SIZE];
    size_t at;
} text;

static void put(text *t, const char *s)
{
    t->at = tfti_text_put(t->buf, sizeof t->buf, t->at, s);
}

static void num(text *t, double v)
{
    t->at = tfti_text_num(t->buf, sizeof t->buf, t->at, v);
}

static void explain(text *t, const tfti_diag *d, verdict r)
{
    const double *v = d->value;
    switch (r.code) {
    case TFT_ERR_COLLINEAR:
        put(t, "view ");
        t->at = tfti_text_uint(t->buf, sizeof t->buf, t->at,
                               (size_t)d->collinear_view + 1);
        put(t, " (RMS ");
        num(t, v[TFT_DIAG_IMAGE_COLLINEARITY]);
        break;
    case TFT_ERR_PLANAR:
        put(t, "homographies fit views 1-2, 1-3, 2-3 to ");
        for (int k = 0; k < 3; k++) {
            num(t, v[TFT_DIAG_HOMOGRAPHY_12 + k]);
            put(t, k < 2 ? ", " : "");
        }
        put(t, " px RMS (");
        break;
    case TFT_ERR_COINCIDENT_CENTRES:
        put(t, "a homography fits views ");
        put(t, pair_name[r.pair]);
        put(t, " to ");
        num(t, v[TFT_DIAG_HOMOGRAPHY_12 + r.pair]);
        put(t, " px RMS (");
        break;
    case TFT_ERR_CONCURRENT:
        put(t, "the lines meet in one point in every view (RMS ");
        num(t, v[TFT_DIAG_LINE_CONCURRENCY]);
        break;
    default:
        put(t, "too few independent equations (");
        break;
    }
    if (r.code == TFT_ERR_COLLINEAR || r.code == TFT_ERR_CONCURRENT)
        put(t, " px; ");
    put(t, "tolerance ");
    num(t, r.tol);
    put(t, " px, s26/s1 ");
    num(t, v[TFT_DIAG_NULL_GAP]);
    put(t, ", s27/s26 ");
    num(t, v[TFT_DIAG_SV_RATIO]);
    put(t, ")");
}

static int fail_with(const tfti_ctx *c, const tfti_diag *d, verdict r,
                     const char *what)
{
    text t = {{0}, 0};
    if (!c->msg)
        return r.code;
    if (what) {
        put(&t, what);
        put(&t, ": ");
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
        r = cause(d, in->n, in->m, noise_tol(d));
    if (r.code == TFT_OK)
        return tfti_fail(c->msg, rc, what);
    return fail_with(c, d, r, what);
}
