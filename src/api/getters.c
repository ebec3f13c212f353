/* getters.c - results into caller-owned arrays. An output of zero length
 * may be NULL. */
#include <math.h>
#include <string.h>
#include "api/handle.h"

/* TFT_OK when p is solved and out may be written (count values). */
static int ready(const tft_problem *p, const void *out, size_t count)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (!out && count > 0)
        return TFT_ERR_INVALID_ARGUMENT;
    return p->job.solved ? TFT_OK : TFT_ERR_NOT_SOLVED;
}

#define COPY_GETTER(name, field, count)                                     \
    int name(const tft_problem *p, double out[count])                       \
    {                                                                       \
        int rc = ready(p, out, count);                                      \
        if (rc == TFT_OK)                                                   \
            memcpy(out, p->job.res.field, (count) * sizeof(double));        \
        return rc;                                                          \
    }

COPY_GETTER(tft_get_tensor, T, 27)
COPY_GETTER(tft_get_tensor_linear, T_lin, 27)
COPY_GETTER(tft_get_singular_values, sv, 27)
COPY_GETTER(tft_get_cameras, P, 36)

int tft_get_epipoles(const tft_problem *p, double e21[3], double e31[3])
{
    int rc = ready(p, e21, 3);
    if (rc == TFT_OK && !e31)
        rc = TFT_ERR_INVALID_ARGUMENT;
    if (rc == TFT_OK) {
        memcpy(e21, p->job.res.e21, 3 * sizeof(double));
        memcpy(e31, p->job.res.e31, 3 * sizeof(double));
    }
    return rc;
}

int tft_get_fundamental(const tft_problem *p, double F21[9], double F31[9])
{
    int rc = ready(p, F21, 9);
    if (rc == TFT_OK && !F31)
        rc = TFT_ERR_INVALID_ARGUMENT;
    if (rc == TFT_OK) {
        memcpy(F21, p->job.res.F21, 9 * sizeof(double));
        memcpy(F31, p->job.res.F31, 9 * sizeof(double));
    }
    return rc;
}

int tft_get_points_h(const tft_problem *p, double *X)
{
    size_t n = p && !tfti_check(p) ? p->job.in.n : 0;
    int rc = ready(p, X, n);
    if (rc == TFT_OK && n)
        memcpy(X, p->job.res.X, n * 4 * sizeof(double));
    return rc;
}

/* Euclidean where finite, else the unit direction (never NaN). */
static int to_euclid(const double X[4], double out[3])
{
    double n3 = tfti_norm(X, 3);
    if (fabs(X[3]) > 1e-14 * n3) {
        for (int c = 0; c < 3; c++)
            out[c] = X[c] / X[3];
        return 1;
    }
    for (int c = 0; c < 3; c++)
        out[c] = n3 > 0.0 ? X[c] / n3 : 0.0;
    return 0;
}

int tft_get_points(const tft_problem *p, double *xyz, unsigned char *finite)
{
    size_t n = p && !tfti_check(p) ? p->job.in.n : 0;
    int rc = ready(p, xyz, n);
    for (size_t i = 0; rc == TFT_OK && i < n; i++) {
        int f = to_euclid(p->job.res.X + 4 * i, xyz + 3 * i);
        if (finite)
            finite[i] = (unsigned char)f;
    }
    return rc;
}

/* Line i as reported: the points nearest its view-1 endpoints (the
 * results keep the pair the line was found as, geom/reconstruct.h). */
static void reported_line(const tft_problem *p, size_t i, double X[8])
{
    const double *L = p->job.res.L + 8 * i;
    tfti_line_points_near(p->job.in.lines[i].ends[0], L, L + 4, X);
}

int tft_get_lines_h(const tft_problem *p, double *seg3d_h)
{
    size_t m = p && !tfti_check(p) ? p->job.in.m : 0;
    int rc = ready(p, seg3d_h, m);
    for (size_t i = 0; rc == TFT_OK && i < m; i++)
        reported_line(p, i, seg3d_h + 8 * i);
    return rc;
}

int tft_get_lines(const tft_problem *p, double *seg3d)
{
    size_t m = p && !tfti_check(p) ? p->job.in.m : 0;
    int rc = ready(p, seg3d, m);
    for (size_t i = 0; rc == TFT_OK && i < m; i++) {
        double X[8];
        reported_line(p, i, X);
        to_euclid(X, seg3d + 6 * i);
        to_euclid(X + 4, seg3d + 6 * i + 3);
    }
    return rc;
}

int tft_get_residuals(const tft_problem *p, int kind, double *points_rms,
                      double *lines_rms)
{
    int rc = ready(p, points_rms, 1);
    if (rc == TFT_OK && !lines_rms)
        rc = TFT_ERR_INVALID_ARGUMENT;
    if (rc == TFT_OK && kind != TFT_RESIDUALS_LINEAR &&
        kind != TFT_RESIDUALS_REFINED)
        rc = TFT_ERR_INVALID_ARGUMENT;
    if (rc == TFT_OK && kind == TFT_RESIDUALS_REFINED && !p->job.res.refined)
        rc = TFT_ERR_NOT_SOLVED;
    if (rc == TFT_OK) {
        const tfti_result *r = &p->job.res;
        int lin = kind == TFT_RESIDUALS_LINEAR;
        *points_rms = lin ? r->lin_points_rms : r->points_rms;
        *lines_rms = lin ? r->lin_lines_rms : r->lines_rms;
    }
    return rc;
}

int tft_get_feature_residuals(const tft_problem *p, double *point_rms,
                              double *line_rms)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (!point_rms && !line_rms && p->job.in.n + p->job.in.m > 0)
        return TFT_ERR_INVALID_ARGUMENT;
    if (!p->job.solved)
        return TFT_ERR_NOT_SOLVED;
    if (point_rms && p->job.in.n)
        memcpy(point_rms, p->job.res.point_res, p->job.in.n * sizeof(double));
    if (line_rms && p->job.in.m)
        memcpy(line_rms, p->job.res.line_res, p->job.in.m * sizeof(double));
    return TFT_OK;
}
