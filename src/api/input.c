/* input.c - adding correspondences: validate everything, then append. */
#include <math.h>
#include <string.h>
#include "internal.h"

static int reserve_points(tft_problem *p, size_t extra)
{
    size_t need = p->n_points + extra;
    if (need < p->n_points)
        return TFT_ERR_NOMEM;
    if (need <= p->cap_points)
        return TFT_OK;
    size_t cap = p->cap_points ? p->cap_points : 16;
    while (cap < need)
        cap = cap > ((size_t)-1) / 2 ? need : cap * 2;
    size_t old = tfti_mul(p->cap_points, 6 * sizeof(double));
    size_t bytes = tfti_mul(cap, 6 * sizeof(double));
    double *np = bytes ? tfti_grow(p, p->pts, old, bytes) : NULL;
    if (!np)
        return tfti_fail(p, TFT_ERR_NOMEM, "growing the point array");
    p->pts = np;
    p->cap_points = cap;
    return TFT_OK;
}

static int reserve_lines(tft_problem *p, size_t extra)
{
    size_t need = p->n_lines + extra;
    if (need < p->n_lines)
        return TFT_ERR_NOMEM;
    if (need <= p->cap_lines)
        return TFT_OK;
    size_t cap = p->cap_lines ? p->cap_lines : 16;
    while (cap < need)
        cap = cap > ((size_t)-1) / 2 ? need : cap * 2;
    size_t old = tfti_mul(p->cap_lines, sizeof(tfti_line));
    size_t bytes = tfti_mul(cap, sizeof(tfti_line));
    tfti_line *nl = bytes ? tfti_grow(p, p->lines, old, bytes) : NULL;
    if (!nl)
        return tfti_fail(p, TFT_ERR_NOMEM, "growing the line array");
    p->lines = nl;
    p->cap_lines = cap;
    return TFT_OK;
}

/* Input changes invalidate results (their arrays are sized by counts)
 * and the degeneracy diagnostics (kept apart from results). */
static void invalidate(tft_problem *p)
{
    if (p->solved || p->res.X || p->res.L)
        tfti_results_free(p);
    p->diag.valid = 0;
}

int tft_add_points(tft_problem *p, const double *xy, size_t n)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (!xy || n == 0)
        return tfti_fail(p, TFT_ERR_INVALID_ARGUMENT, "points array");
    for (size_t i = 0; i < n; i++)
        if (!tfti_all_finite(xy + 6 * i, 6))
            return tfti_fail_at(p, TFT_ERR_NONFINITE, "coordinate", "point",
                                i);
    if ((rc = reserve_points(p, n)) != TFT_OK)
        return rc;
    invalidate(p);
    memcpy(p->pts + 6 * p->n_points, xy, n * 6 * sizeof(double));
    p->n_points += n;
    return TFT_OK;
}

int tft_add_point(tft_problem *p, const double xy[6])
{
    return tft_add_points(p, xy, 1);
}

static int zero_length(const double *s)
{
    double d = hypot(s[2] - s[0], s[3] - s[1]);
    double mag = fabs(s[0]) + fabs(s[1]) + fabs(s[2]) + fabs(s[3]);
    return !(d > 1e-13 * mag);
}

static void line_from_segment(const double seg[12], tfti_line *l)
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
    if (!seg || m == 0)
        return tfti_fail(p, TFT_ERR_INVALID_ARGUMENT, "segments array");
    for (size_t i = 0; i < m; i++) {
        if (!tfti_all_finite(seg + 12 * i, 12))
            return tfti_fail_at(p, TFT_ERR_NONFINITE, "coordinate", "line", i);
        for (int v = 0; v < 3; v++)
            if (zero_length(seg + 12 * i + 4 * v))
                return tfti_fail_at(p, TFT_ERR_ZERO_LENGTH, "segment", "line",
                                    i);
    }
    if ((rc = reserve_lines(p, m)) != TFT_OK)
        return rc;
    invalidate(p);
    for (size_t i = 0; i < m; i++)
        line_from_segment(seg + 12 * i, &p->lines[p->n_lines + i]);
    p->n_lines += m;
    return TFT_OK;
}

int tft_add_line(tft_problem *p, const double seg[12])
{
    return tft_add_lines(p, seg, 1);
}

int tft_add_line_points(tft_problem *p, const double *const pts[3],
                        const size_t n[3])
{
    int rc = tfti_check(p);
    tfti_line l;
    if (rc)
        return rc;
    if (!pts || !n)
        return tfti_fail(p, TFT_ERR_INVALID_ARGUMENT, "point sets");
    memset(&l, 0, sizeof l);
    for (int v = 0; v < 3; v++) {
        if (!pts[v] || n[v] < 2)
            return tfti_fail_at(p, TFT_ERR_INVALID_ARGUMENT,
                                "need >= 2 points", "view", (size_t)v + 1);
        if (!tfti_all_finite(pts[v], 2 * n[v]))
            return tfti_fail_at(p, TFT_ERR_NONFINITE, "coordinate", "view",
                                (size_t)v + 1);
        rc = tfti_line_view_from_points(pts[v], n[v], l.q[v], &l.xi0[v],
                                        l.ends[v]);
        if (rc == TFT_ERR_NONFINITE)
            return tfti_fail_at(p, rc, "coordinates overflow", "view",
                                (size_t)v + 1);
        if (rc != TFT_OK)
            return tfti_fail_at(p, TFT_ERR_ZERO_LENGTH, "points coincide",
                                "view", (size_t)v + 1);
        l.count[v] = (double)n[v];
    }
    if ((rc = reserve_lines(p, 1)) != TFT_OK)
        return rc;
    invalidate(p);
    p->lines[p->n_lines++] = l;
    return TFT_OK;
}

int tft_point_count(const tft_problem *p, size_t *n)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (!n)
        return TFT_ERR_INVALID_ARGUMENT;
    *n = p->n_points;
    return TFT_OK;
}

int tft_line_count(const tft_problem *p, size_t *m)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (!m)
        return TFT_ERR_INVALID_ARGUMENT;
    *m = p->n_lines;
    return TFT_OK;
}
