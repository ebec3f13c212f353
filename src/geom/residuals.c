/*
 * residuals.c - the paper's residuals (Section 7), pixels: points by the
 * distance measured-to-reprojected, lines by the perpendicular distance of
 * each measured endpoint to the reprojected line.
 */
#include <math.h>
#include "geom/geom.h"

static void project(const double P[12], const double X[4], double x[3])
{
    for (int r = 0; r < 3; r++)
        x[r] = P[4 * r] * X[0] + P[4 * r + 1] * X[1] + P[4 * r + 2] * X[2] +
               P[4 * r + 3] * X[3];
}

/* Sum over the three views of the squared distances. */
double tfti_point_sq(const double P[36], const double xy[6], const double X[4])
{
    double sum = 0.0;
    for (int v = 0; v < 3; v++) {
        double x[3];
        project(P + 12 * v, X, x);
        if (x[2] == 0.0)
            return HUGE_VAL;
        double dx = x[0] / x[2] - xy[2 * v], dy = x[1] / x[2] - xy[2 * v + 1];
        sum += dx * dx + dy * dy;
    }
    return sum;
}

/* Sum over views of xi0 + sum_e (q_e . l)^2 / (l1^2 + l2^2) (Appendix C;
 * for a segment the two endpoint distances squared). */
double tfti_line_sq(const double P[36], const tfti_line *ln, const double X[8])
{
    double sum = 0.0;
    for (int v = 0; v < 3; v++) {
        double a[3], b[3], l[3];
        project(P + 12 * v, X, a);
        project(P + 12 * v, X + 4, b);
        tfti_cross(a, b, l);
        double h2 = l[0] * l[0] + l[1] * l[1];
        if (!(h2 > 0.0))
            return HUGE_VAL;
        double da = tfti_dot3(ln->q[v][0], l), db = tfti_dot3(ln->q[v][1], l);
        sum += ln->xi0[v] + (da * da + db * db) / h2;
    }
    return sum;
}

void tfti_residuals(const tfti_input *in, const double P[36],
                    const double *X, const double *L, double *point_res,
                    double *line_res, double *points_rms, double *lines_rms)
{
    double sp = 0.0, sl = 0.0, nl = 0.0;
    for (size_t i = 0; i < in->n; i++) {
        double s = tfti_point_sq(P, in->pts + 6 * i, X + 4 * i);
        point_res[i] = sqrt(s / 3.0);
        sp += s;
    }
    for (size_t i = 0; i < in->m; i++) {
        const tfti_line *ln = &in->lines[i];
        double s = tfti_line_sq(P, ln, L + 8 * i);
        double cnt = ln->count[0] + ln->count[1] + ln->count[2];
        line_res[i] = sqrt(s / cnt);
        sl += s;
        nl += cnt;
    }
    *points_rms = in->n ? sqrt(sp / (3.0 * (double)in->n)) : 0.0;
    *lines_rms = in->m ? sqrt(sl / nl) : 0.0;
}
