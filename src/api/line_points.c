/* line_points.c - tft_add_line_points: one line correspondence given by
 * many points on it in each view (Appendix C, geom/line_points.c). */
#include <string.h>
#include "api/handle.h"

/* View v's points (Appendix C) into l; a status with the view. */
static int line_view(tft_problem *p, const double *xy, size_t n, int v,
                     tfti_line *l)
{
    int rc;
    if (n < 2)
        return tfti_fail_at(&p->msg, TFT_ERR_INVALID_ARGUMENT,
                            "need >= 2 points", "view", (size_t)v + 1);
    rc = tfti_coordinates(p, xy, 2 * n, "view", (size_t)v + 1);
    if (rc != TFT_OK)
        return rc;
    rc = tfti_line_view_from_points(xy, n, l->q[v], &l->xi0[v], l->ends[v]);
    if (rc == TFT_ERR_NONFINITE)
        return tfti_fail_at(&p->msg, rc, "coordinates overflow", "view",
                            (size_t)v + 1);
    if (rc != TFT_OK)
        return tfti_fail_at(&p->msg, TFT_ERR_ZERO_LENGTH, "points coincide",
                            "view", (size_t)v + 1);
    l->count[v] = (double)n;
    return TFT_OK;
}

int tft_add_line_points(tft_problem *p, const double *xy, const size_t n[3])
{
    int rc = tfti_check(p);
    tfti_line l;
    if (rc)
        return rc;
    if (!xy || !n)
        return tfti_api_fail(p, TFT_ERR_INVALID_ARGUMENT, "point sets");
    if (n[0] > ((size_t)-1) / 4 || n[1] > ((size_t)-1) / 4 ||
        n[2] > ((size_t)-1) / 4)
        return tfti_api_fail(p, TFT_ERR_INVALID_ARGUMENT, "point counts");
    memset(&l, 0, sizeof l);
    for (int v = 0; v < 3; v++) {
        if ((rc = line_view(p, xy, n[v], v, &l)) != TFT_OK)
            return rc;
        xy += 2 * n[v];
    }
    if ((rc = tfti_reserve_lines(p, 1)) != TFT_OK)
        return rc;
    tfti_input_changed(p);
    p->lines[p->job.in.m++] = l;
    return TFT_OK;
}
