/* input.c - adding correspondences: validate everything, then append. */
#include <math.h>
#include <string.h>
#include "api/handle.h"

/* Coordinates beyond this (pixels) are refused: squares of differences
 * and their sums over the data must stay finite in every step. */
#define COORD_MAX 1e100

#define FIRST_CAP 16

/* The next capacity on the way to need (doubling from FIRST_CAP). */
static size_t grown(size_t cap, size_t need)
{
    cap = cap ? cap : FIRST_CAP;
    while (cap < need)
        cap = cap > ((size_t)-1) / 2 ? need : cap * 2;
    return cap;
}

int tfti_reserve_points(tft_problem *p, size_t extra)
{
    size_t need = p->job.in.n + extra;
    if (need < p->job.in.n)
        return tfti_api_fail(p, TFT_ERR_NOMEM, "too many points");
    if (need <= p->cap_points)
        return TFT_OK;
    size_t cap = grown(p->cap_points, need);
    size_t old = tfti_mul(p->cap_points, 6 * sizeof(double));
    size_t bytes = tfti_mul(cap, 6 * sizeof(double));
    double *np = bytes ? tfti_grow(&p->ctx, p->pts, old, bytes) : NULL;
    if (!np)
        return tfti_api_fail(p, TFT_ERR_NOMEM, "growing the point array");
    p->pts = np;
    p->job.in.pts = np;
    p->cap_points = cap;
    return TFT_OK;
}

int tfti_reserve_lines(tft_problem *p, size_t extra)
{
    size_t need = p->job.in.m + extra;
    if (need < p->job.in.m)
        return tfti_api_fail(p, TFT_ERR_NOMEM, "too many lines");
    if (need <= p->cap_lines)
        return TFT_OK;
    size_t cap = grown(p->cap_lines, need);
    size_t old = tfti_mul(p->cap_lines, sizeof(tfti_line));
    size_t bytes = tfti_mul(cap, sizeof(tfti_line));
    tfti_line *nl = bytes ? tfti_grow(&p->ctx, p->lines, old, bytes) : NULL;
    if (!nl)
        return tfti_api_fail(p, TFT_ERR_NOMEM, "growing the line array");
    p->lines = nl;
    p->job.in.lines = nl;
    p->cap_lines = cap;
    return TFT_OK;
}

/* Every capacity the arrays pass through on the way to count entries of
 * elem bytes: a grown array may leave its old block as a hole, so all are
 * counted (a geometric series: < 2x the final array). */
static void capacities(tfti_wsum *w, size_t count, size_t elem)
{
    size_t cap = FIRST_CAP;
    while (count > 0 && !w->overflow) {
        tfti_wsum_block(w, tfti_wsum_mul(w, cap, elem));
        if (cap >= count)
            break;
        cap = cap > ((size_t)-1) / 2 ? count : cap * 2;
    }
}

void tfti_input_workspace(tfti_wsum *w, size_t n, size_t m)
{
    capacities(w, n, 6 * sizeof(double));
    capacities(w, m, sizeof(tfti_line));
}

int tfti_coordinates_ok(const double *x, size_t count)
{
    if (!tfti_all_finite(x, count))
        return TFT_ERR_NONFINITE;
    for (size_t k = 0; k < count; k++)
        if (fabs(x[k]) > COORD_MAX)
            return TFT_ERR_OUT_OF_RANGE;
    return TFT_OK;
}

int tfti_coordinates(tft_problem *p, const double *x, size_t count,
                     const char *noun, size_t index)
{
    char what[64];
    size_t at;
    int rc = tfti_coordinates_ok(x, count);
    if (rc == TFT_ERR_NONFINITE)
        return tfti_fail_at(&p->msg, rc, "coordinate", noun, index);
    if (rc == TFT_OK)
        return rc;
    at = tfti_text_put(what, sizeof what, 0, "coordinate ");
#ifndef TFT_MINIMAL /* the minimal core's messages carry no numbers */
    size_t k = 0;
    while (fabs(x[k]) <= COORD_MAX)
        k++;
    at = tfti_text_num(what, sizeof what, at, x[k]);
    at = tfti_text_put(what, sizeof what, at, " ");
#endif
    tfti_text_put(what, sizeof what, at, "beyond +-1e100 px");
    return tfti_fail_at(&p->msg, rc, what, noun, index);
}

int tft_add_points(tft_problem *p, const double *xy, size_t n)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (n == 0)
        return TFT_OK; /* an empty array: nothing to add */
    if (!xy)
        return tfti_api_fail(p, TFT_ERR_INVALID_ARGUMENT, "points array");
    for (size_t i = 0; i < n; i++)
        if ((rc = tfti_coordinates(p, xy + 6 * i, 6, "point", i)))
            return rc;
    if ((rc = tfti_reserve_points(p, n)) != TFT_OK)
        return rc;
    tfti_input_changed(p);
    memcpy(p->pts + 6 * p->job.in.n, xy, n * 6 * sizeof(double));
    p->job.in.n += n;
    return TFT_OK;
}

int tft_add_point(tft_problem *p, const double xy[6])
{
    return tft_add_points(p, xy, 1);
}

int tfti_zero_length(const double s[4])
{
    double d = hypot(s[2] - s[0], s[3] - s[1]);
    double mag = fabs(s[0]) + fabs(s[1]) + fabs(s[2]) + fabs(s[3]);
    return !(d > 1e-13 * mag);
}

void tfti_line_from_segment(const double seg[12], tfti_line *l)
{
    memset(l, 0, sizeof *l);
    for (int v = 0; v < 3; v++) {
        const double *s = seg + 4 * v;
        l->q[v][0][0] = s[0];
        l->q[v][0][1] = s[1];
        l->q[v][0][2] = 1.0;
        l->q[v][1][0] = s[2];
        l->q[v][1][1] = s[3];
        l->q[v][1][2] = 1.0;
        l->count[v] = 2.0;
        memcpy(l->ends[v], s, 4 * sizeof(double));
    }
}

int tft_add_lines(tft_problem *p, const double *seg, size_t m)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (m == 0)
        return TFT_OK; /* an empty array: nothing to add */
    if (!seg)
        return tfti_api_fail(p, TFT_ERR_INVALID_ARGUMENT, "segments array");
    for (size_t i = 0; i < m; i++) {
        if ((rc = tfti_coordinates(p, seg + 12 * i, 12, "line", i)))
            return rc;
        for (int v = 0; v < 3; v++)
            if (tfti_zero_length(seg + 12 * i + 4 * v))
                return tfti_fail_at(&p->msg, TFT_ERR_ZERO_LENGTH, "segment",
                                    "line", i);
    }
    if ((rc = tfti_reserve_lines(p, m)) != TFT_OK)
        return rc;
    tfti_input_changed(p);
    for (size_t i = 0; i < m; i++)
        tfti_line_from_segment(seg + 12 * i, &p->lines[p->job.in.m + i]);
    p->job.in.m += m;
    return TFT_OK;
}

int tft_add_line(tft_problem *p, const double seg[12])
{
    return tft_add_lines(p, seg, 1);
}

int tft_point_count(const tft_problem *p, size_t *n)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (!n)
        return TFT_ERR_INVALID_ARGUMENT;
    *n = p->job.in.n;
    return TFT_OK;
}

int tft_line_count(const tft_problem *p, size_t *m)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (!m)
        return TFT_ERR_INVALID_ARGUMENT;
    *m = p->job.in.m;
    return TFT_OK;
}
