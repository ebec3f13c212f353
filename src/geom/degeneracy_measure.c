/*
 * degeneracy_measure.c - the indicators of tft_get_diagnostic, in two
 * streamed passes over the data (no allocation, O(n)): the first sums the
 * normal matrices of the three pairwise homographies, of each view's line
 * pencil and each view's scatter; the second measures the pixel errors of
 * those fits, and of the linear tensor itself: the noise level the
 * tolerances of degeneracy.c scale with. With 8 points or more that is the
 * Sampson distance to its epipolar geometries F21, F31 (eq. 15; Hartley &
 * Zisserman eq. 11.9): well conditioned, about the noise sigma per
 * constraint whether the tensor is determined or a member of a degenerate
 * family, and taken from its median, which outliers hardly move (a mean
 * would let them inflate the tolerances). With fewer points and lines it
 * is the same for the lines: the median first-order distance of view 1's
 * endpoints from eq. (4) in all 12 endpoint coordinates
 * (tfti_line_sampson_sq; the plain transfer error, used before, grows with
 * the transfer's conditioning: on lines-only VGG triples it put the noise
 * at 3-10x the residuals and 10 of 16 were refused as planar or coincident
 * centres), scaled by sqrt(r / (r - 26)), r = 4 n + 2 m independent
 * equations, for the 26 fitted parameters; points alone (7) keep the RMS
 * transfer error of eq. 7 with that factor (noise_of).
 */
#include <math.h>
#include <string.h>
#include "geom/degeneracy.h"

static const int pair_of[3][2] = {{0, 1}, {0, 2}, {1, 2}};

typedef struct fits {
    tfti_hfit G[3];  /* homographies 1-2, 1-3, 2-3 (normalised frames) */
    double C[3][9];  /* sum of l l^T, lines with l1^2 + l2^2 = 1 */
    double S[3][3];  /* scatter xx, xy, yy of points and endpoints */
    double n[3][2];  /* normal of each view's total least-squares line */
    double H[3][9], Hi[3][9]; /* the fitted homographies (pixels), inverses */
    int singular[3];          /* H not invertible: every error TFTI_FAR */
    double x[3][3];  /* best common point of each view's lines, pixels */
    double F[2][9];  /* F21, F31 of the linear tensor (pixels) */
    int epipolar;    /* F computed (the epipoles are defined) */
    double hsq[3], csq[3], lsq[3], tsq;
    int full;        /* the fits too, not just collinearity and noise */
    size_t stride;   /* every stride-th point enters the noise's median */
    tfti_hist esq;   /* squared Sampson distances */
} fits;

static void scatter_add(double S[3], const double u[3])
{
    S[0] += u[0] * u[0];
    S[1] += u[0] * u[1];
    S[2] += u[1] * u[1];
}

/* Normalised coordinates of (x, y) in view v. */
static void to_norm(const tfti_frames *f, int v, const double xy[2],
                    double u[3])
{
    u[0] = f->N[v][0] * xy[0] + f->N[v][2];
    u[1] = f->N[v][4] * xy[1] + f->N[v][5];
    u[2] = 1.0;
}

/* A line's view v in the first pass: its endpoints join the scatter, its
 * line l (normalised, scaled to l1^2 + l2^2 = 1) the pencil's normal
 * matrix. */
static void line_view_first(fits *w, const tfti_frames *f, int v,
                            const double e[4], const double l[3])
{
    double a[3], b[3], s = 1.0 / (l[0] * l[0] + l[1] * l[1]);
    to_norm(f, v, e, a);
    to_norm(f, v, e + 2, b);
    scatter_add(w->S[v], a);
    scatter_add(w->S[v], b);
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            w->C[v][3 * r + c] += l[r] * l[c] * s;
}

static void first_pass(const tfti_input *in, const tfti_frames *f, fits *w)
{
    for (size_t i = 0; i < in->n; i++) {
        double u[3][3];
        for (int v = 0; v < 3; v++) {
            tfti_norm_point(in, f, i, v, u[v]);
            scatter_add(w->S[v], u[v]);
        }
        for (int k = 0; k < 3; k++)
            if (w->full)
                tfti_hfit_point(&w->G[k], u[pair_of[k][0]],
                                u[pair_of[k][1]]);
    }
    for (size_t i = 0; i < in->m; i++) {
        double q[3][2][3], l[3][3];
        for (int v = 0; v < 3; v++) {
            tfti_norm_line(in, f, i, v, q[v], l[v]);
            line_view_first(w, f, v, in->lines[i].ends[v], l[v]);
        }
        for (int k = 0; k < 3 && w->full; k++)
            tfti_hfit_line(&w->G[k], q[pair_of[k][0]], l[pair_of[k][1]]);
    }
}

/* Pixel point x (homogeneous) nearest, in the least-squares sense, to all
 * lines of view v: smallest eigenvector of C, in normalised coordinates. */
static int common_point(const tfti_frames *f, int v, double C[9],
                        double x[3])
{
    double s[3], V[9], xn[3];
    if (tfti_svd3(C, s, V) != TFT_OK) /* C is symmetric */
        return TFT_ERR_LAPACK;
    for (int c = 0; c < 3; c++)
        xn[c] = V[3 * c + 2];
    tfti_mat3_vec(f->Ninv[v], xn, x);
    return TFT_OK;
}

/* Pixel line of view v of line i (through its two points q). */
static void pixel_line(const tfti_line *ln, int v, double l[3])
{
    tfti_cross(ln->q[v][0], ln->q[v][1], l);
}

/* Symmetric transfer errors (a -> b by H, b -> a by H^-1), so that a
 * singular fit, which can send all of view a to one point on every line
 * of view b (concurrent lines), does not pass for a homography. */
static double hom_point_sq(const fits *w, int k, const double xy[6])
{
    if (w->singular[k])
        return 2.0 * TFTI_FAR * TFTI_FAR;
    return tfti_hfit_point_sq(w->H[k], w->Hi[k], xy + 2 * pair_of[k][0],
                              xy + 2 * pair_of[k][1]);
}

static double hom_line_sq(const fits *w, int k, const tfti_line *ln)
{
    int a = pair_of[k][0], b = pair_of[k][1];
    double la[3], lb[3];
    if (w->singular[k])
        return 4.0 * TFTI_FAR * TFTI_FAR;
    pixel_line(ln, a, la);
    pixel_line(ln, b, lb);
    return tfti_hfit_line_sq(w->H[k], w->Hi[k], ln->ends[a], la, ln->ends[b],
                             lb);
}

/* F21, F31 of the linear tensor (eq. 15), moved to pixels: N_b^T F N_1.
 * 0 when its epipoles are not defined (Proposition 2 fails). */
static int epipolar_pair(const tfti_frames *f, const double t[27],
                         double F[2][9])
{
    double e21[3], e31[3], Fn[2][9];
    if (tfti_epipoles(t, e21, e31) != TFT_OK)
        return 0;
    tfti_fundamental(t, e21, e31, Fn[0], Fn[1]);
    for (int k = 0; k < 2; k++) {
        double FN[9];
        const double *Nb = f->N[k + 1];
        tfti_mat3_mul(Fn[k], f->N[0], FN);
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++)
                F[k][3 * r + c] = Nb[r] * FN[c] + Nb[3 + r] * FN[3 + c] +
                                  Nb[6 + r] * FN[6 + c];
    }
    return 1;
}

/* Point i in the second pass: errors of the fits, noise of the tensor. */
static void point_second(const tfti_input *in, const tfti_frames *f,
                         const double t[27], size_t i, fits *w)
{
    const double *xy = in->pts + 6 * i;
    double u[3][3], u3[3];
    for (int k = 0; k < 3 && w->full; k++)
        w->hsq[k] += hom_point_sq(w, k, xy);
    for (int v = 0; v < 3; v++) {
        tfti_norm_point(in, f, i, v, u[v]);
        w->lsq[v] += tfti_tls_sq(w->n[v], u[v]);
    }
    if (w->epipolar) {
        if (i % w->stride == 0) { /* a median: 2048 distances will do */
            tfti_hist_add(&w->esq, tfti_sampson_sq(w->F[0], xy, xy + 2));
            tfti_hist_add(&w->esq, tfti_sampson_sq(w->F[1], xy, xy + 4));
        }
    } else {
        tfti_transfer_point_raw(t, u[0], u[1], u3);
        w->tsq += tfti_point_transfer_sq(f->Ninv[2], u3, xy + 4);
    }
}

/* Line i in the second pass. */
static void line_second(const tfti_input *in, const tfti_frames *f,
                        const double t[27], size_t i, fits *w)
{
    const tfti_line *ln = &in->lines[i];
    double u[3][2][3], scale[3], sq[2];
    for (int k = 0; k < 3 && w->full; k++)
        w->hsq[k] += hom_line_sq(w, k, ln);
    for (int v = 0; v < 3; v++) {
        const double *e = ln->ends[v];
        if (w->full)
            w->csq[v] += tfti_pencil_sq(w->x[v], e);
        to_norm(f, v, e, u[v][0]);
        to_norm(f, v, e + 2, u[v][1]);
        scale[v] = f->N[v][0];
        w->lsq[v] += tfti_tls_sq(w->n[v], u[v][0]) +
                     tfti_tls_sq(w->n[v], u[v][1]);
    }
    if (!w->epipolar) {
        tfti_line_sampson_sq(t, u, scale, sq);
        tfti_hist_add(&w->esq, sq[0]);
        tfti_hist_add(&w->esq, sq[1]);
    }
}

/* Noise sigma (pixels) implied by the linear tensor (see the top). The
 * Sampson distances need no correction for the tensor's fitted
 * parameters: the linear tensor minimises an algebraic error of all three
 * views, not these distances, and its F21, F31 fit them no better than
 * the true ones (measured on random scenes: median ratio to the true
 * sigma 1.11 at 8 points, 1.02 from 10 on; the factor sqrt(r / (r - 26))
 * applied before made it 2.6 at 8 points). A transferred point carries
 * the noise of views 1 and 2 besides its own, E |error|^2 about 4 sigma^2
 * (2 sigma^2 for an endpoint's distance to a transferred line); those
 * errors are residuals of the fit, so their sum keeps r - 26 of r
 * independent equations. None left (r = 26): the tensor fits any data,
 * the noise is unknown, 0. */
static double noise_of(const tfti_input *in, const fits *w)
{
    double n = (double)in->n, m = (double)in->m, eqs = 4.0 * n + 2.0 * m;
    if (!(eqs > 26.0) && !w->epipolar)
        return 0.0;
    if (w->epipolar) /* median Sampson^2 = 0.455 sigma^2 (chi^2_1) */
        return sqrt(tfti_hist_median(&w->esq) / 0.455);
    if (m > 0.0) /* the lines' endpoints, residuals of the fit */
        return sqrt(tfti_hist_median(&w->esq) / 0.455 * eqs / (eqs - 26.0));
    return sqrt(w->tsq / (4.0 * n) * eqs / (eqs - 26.0));
}

static void store(const tfti_input *in, const tfti_frames *f, const fits *w,
                  const double sv[27], tfti_diag *d)
{
    double terms = (double)in->n + 2.0 * (double)in->m;
    memset(d, 0, sizeof *d);
    d->value[TFT_DIAG_NULL_GAP] = sv[0] > 0.0 ? sv[25] / sv[0] : 0.0;
    d->value[TFT_DIAG_SV_RATIO] = sv[25] > 0.0 ? sv[26] / sv[25] : 1.0;
    for (int k = 0; k < 3 && w->full; k++)
        d->value[TFT_DIAG_HOMOGRAPHY_12 + k] =
            sqrt(w->hsq[k] / (2.0 * terms));
    d->value[TFT_DIAG_IMAGE_COLLINEARITY] = HUGE_VAL;
    for (int v = 0; v < 3; v++) {
        double c = sqrt(w->lsq[v] / terms) / f->N[v][0];
        if (c < d->value[TFT_DIAG_IMAGE_COLLINEARITY]) {
            d->value[TFT_DIAG_IMAGE_COLLINEARITY] = c;
            d->collinear_view = v;
        }
        if (in->m > 0 && w->full)
            d->value[TFT_DIAG_LINE_CONCURRENCY] =
                fmax(d->value[TFT_DIAG_LINE_CONCURRENCY],
                     sqrt(w->csq[v] / (2.0 * (double)in->m)));
        d->spread[v] = sqrt(2.0) / f->N[v][0];
    }
    d->noise = noise_of(in, w);
    for (int k = 1; k < 8; k++) /* overflow (huge coordinates): say so */
        if (isnan(d->value[k]))
            d->value[k] = HUGE_VAL;
    d->complete = w->full;
    d->valid = 1;
}

/* The fits of the homographies and pencils (the second pass's models). */
static int solve_fits(const tfti_frames *f, fits *w)
{
    for (int k = 0; k < 3; k++) {
        int a = pair_of[k][0], b = pair_of[k][1];
        if (tfti_hfit_solve(&w->G[k], f->N[a], f->Ninv[b], w->H[k]) != TFT_OK)
            return TFT_ERR_LAPACK;
        w->singular[k] = !tfti_inv3(w->H[k], w->Hi[k]);
    }
    for (int v = 0; v < 3; v++)
        if (common_point(f, v, w->C[v], w->x[v]) != TFT_OK)
            return TFT_ERR_LAPACK;
    return TFT_OK;
}

/* The two passes (see the top) with the sums in w, zeroed. */
static int measure(const tfti_input *in, const tfti_frames *f,
                   const double t[27], const double sv[27], fits *w,
                   tfti_diag *d)
{
    w->stride = in->n > 2048 ? in->n / 1024 : 1;
    first_pass(in, f, w);
    if (w->full && solve_fits(f, w) != TFT_OK)
        return TFT_ERR_LAPACK;
    for (int v = 0; v < 3; v++)
        tfti_tls_normal(w->S[v], w->n[v]);
    w->epipolar = in->n >= 8 && epipolar_pair(f, t, w->F);
    for (size_t i = 0; i < in->n; i++)
        point_second(in, f, t, i, w);
    for (size_t i = 0; i < in->m; i++)
        line_second(in, f, t, i, w);
    store(in, f, w, sv, d);
    memcpy(d->t, t, sizeof d->t);
    memcpy(d->sv, sv, sizeof d->sv);
    return TFT_OK;
}

/* The sums (7 KB, most of it the median's histogram) are allocated: the
 * frame stays within the 4 KiB bound of .ci/footprint.sh. */
int tfti_diag_measure(const tfti_ctx *c, const tfti_input *in,
                      const tfti_frames *f, const double t[27],
                      const double sv[27], int full, tfti_diag *d)
{
    fits *w = tfti_alloc(c, sizeof *w);
    if (!w)
        return TFT_ERR_NOMEM; /* d as it was */
    d->valid = 0;
    memset(w, 0, sizeof *w);
    w->full = full;
    int rc = measure(in, f, t, sv, w, d);
    tfti_free(c, w, sizeof *w);
    return rc;
}

void tfti_diag_measure_workspace(tfti_wsum *w)
{
    tfti_wsum_block(w, sizeof(fits));
}
