/* getters.c - results into caller-owned arrays. */
#include <math.h>
#include <string.h>
#include "internal.h"

static int ready(const tft_problem *p, const void *out)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (!out)
        return TFT_ERR_INVALID_ARGUMENT;
    return p->solved ? TFT_OK : TFT_ERR_NOT_SOLVED;
}

#define COPY_GETTER(name, field, count)                                     \
    int name(const tft_problem *p, double out[count])                       \
    {                                                                       \
        int rc = ready(p, out);                                             \
        if (rc == TFT_OK)                                                   \
            memcpy(out, p->res.field, (count) * sizeof(double));            \
        return rc;                                                          \
    }

COPY_GETTER(tft_get_tensor, T, 27)
COPY_GETTER(tft_get_tensor_linear, T_lin, 27)
COPY_GETTER(tft_get_singular_values, sv, 27)
COPY_GETTER(tft_get_cameras, P, 36)

int tft_get_epipoles(const tft_problem *p, double e21[3], double e31[3])
{
    int rc = ready(p, e21);
    if (rc == TFT_OK && !e31)
        rc = TFT_ERR_INVALID_ARGUMENT;
    if (rc == TFT_OK) {
        memcpy(e21, p->res.e21, 3 * sizeof(double));
        memcpy(e31, p->res.e31, 3 * sizeof(double));
    }
    return rc;
}

int tft_get_fundamental(const tft_problem *p, double F21[9], double F31[9])
{
    int rc = ready(p, F21);
    if (rc == TFT_OK && !F31)
        rc = TFT_ERR_INVALID_ARGUMENT;
    if (rc == TFT_OK) {
        memcpy(F21, p->res.F21, 9 * sizeof(double));
        memcpy(F31, p->res.F31, 9 * sizeof(double));
    }
    return rc;
}

int tft_get_points_h(const tft_problem *p, double *X)
{
    int rc = ready(p, X);
    if (rc == TFT_OK && p->n_points)
        memcpy(X, p->res.X, p->n_points * 4 * sizeof(double));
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

int tft_get_points(const tft_problem *p, double *xyz, int *finite)
{
    int rc = ready(p, xyz);
    for (size_t i = 0; rc == TFT_OK && i < p->n_points; i++) {
        int f = to_euclid(p->res.X + 4 * i, xyz + 3 * i);
        if (finite)
            finite[i] = f;
    }
    return rc;
}

int tft_get_lines_h(const tft_problem *p, double *seg3d_h)
{
    int rc = ready(p, seg3d_h);
    if (rc == TFT_OK && p->n_lines)
        memcpy(seg3d_h, p->res.L, p->n_lines * 8 * sizeof(double));
    return rc;
}

int tft_get_lines(const tft_problem *p, double *seg3d)
{
    int rc = ready(p, seg3d);
    for (size_t i = 0; rc == TFT_OK && i < p->n_lines; i++) {
        to_euclid(p->res.L + 8 * i, seg3d + 6 * i);
        to_euclid(p->res.L + 8 * i + 4, seg3d + 6 * i + 3);
    }
    return rc;
}

int tft_get_residuals(const tft_problem *p, int kind, double *points_rms,
                      double *lines_rms)
{
    int rc = ready(p, points_rms);
    if (rc == TFT_OK && !lines_rms)
        rc = TFT_ERR_INVALID_ARGUMENT;
    if (rc == TFT_OK && kind != TFT_RESIDUALS_LINEAR &&
        kind != TFT_RESIDUALS_REFINED)
        rc = TFT_ERR_INVALID_ARGUMENT;
    if (rc == TFT_OK && kind == TFT_RESIDUALS_REFINED && !p->res.refined)
        rc = TFT_ERR_NOT_SOLVED;
    if (rc == TFT_OK) {
        int lin = kind == TFT_RESIDUALS_LINEAR;
        *points_rms = lin ? p->res.lin_points_rms : p->res.points_rms;
        *lines_rms = lin ? p->res.lin_lines_rms : p->res.lines_rms;
    }
    return rc;
}

int tft_get_feature_residuals(const tft_problem *p, double *point_rms,
                              double *line_rms)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (!point_rms && !line_rms)
        return TFT_ERR_INVALID_ARGUMENT;
    if (!p->solved)
        return TFT_ERR_NOT_SOLVED;
    if (point_rms && p->n_points)
        memcpy(point_rms, p->res.point_res, p->n_points * sizeof(double));
    if (line_rms && p->n_lines)
        memcpy(line_rms, p->res.line_res, p->n_lines * sizeof(double));
    return TFT_OK;
}
