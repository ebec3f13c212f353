/* build_rows.c - the equations of all correspondences (Section 6 steps
 * 2-3), generated on the fly from the pixel input. */
#include <math.h>
#include "geom/system.h"

void tfti_norm_point(const tft_problem *p, const tfti_frames *f, size_t i,
                     int v, double u[3])
{
    const double *N = f->N[v], *x = p->pts + 6 * i + 2 * v;
    u[0] = N[0] * x[0] + N[2];
    u[1] = N[4] * x[1] + N[5];
    u[2] = 1.0;
}

/* The two (weighted) points of view v and the unit line through them. */
void tfti_norm_line(const tft_problem *p, const tfti_frames *f, size_t i,
                    int v, double q[2][3], double l[3])
{
    const tfti_line *ln = &p->lines[i];
    for (int e = 0; e < 2; e++)
        tfti_mat3_vec(f->N[v], ln->q[v][e], q[e]);
    tfti_cross(q[0], q[1], l);
    tfti_scale(l, 3, 1.0 / tfti_norm(l, 3));
}

int tfti_add_point_rows(const tft_problem *p, const tfti_frames *f,
                        tfti_sys *s)
{
    double rows[9 * 27];
    for (size_t i = 0; i < p->n_points; i++) {
        double u1[3], u2[3], u3[3];
        int rc;
        tfti_norm_point(p, f, i, 0, u1);
        tfti_norm_point(p, f, i, 1, u2);
        tfti_norm_point(p, f, i, 2, u3);
        if (p->eq_per_point == 4) {
            tfti_point_rows4(u1, u2, u3, rows);
            rc = tfti_sys_add(s, rows, 4);
        } else if (s->full) { /* the literal 9 rows of eq. (9) */
            tfti_point_rows9(u1, u2, u3, rows);
            rc = tfti_sys_add(s, rows, 9);
        } else if (s->mode == TFTI_SYS_QR) { /* 4 rows, same normal matrix */
            tfti_point_rows9_compact(u1, u2, u3, rows);
            rc = tfti_sys_add(s, rows, 4);
        } else { /* their normal matrix, formed directly */
            tfti_gram_point9(u1, u2, u3, s->M);
            s->rows += 9;
            rc = TFT_OK;
        }
        if (rc)
            return rc;
    }
    return TFT_OK;
}

/* Section 4: weight (l1^2 + l2^2)^(-1/2) of the transferred line (eq. 4). */
static double transfer_weight(const double *t, const double l2[3],
                              const double l3[3])
{
    double lt[3];
    if (!t)
        return 1.0;
    tfti_transfer_line_raw(t, l2, l3, lt);
    double h = hypot(lt[0], lt[1]);
    return h > 0.0 ? 1.0 / h : 1.0;
}

static void line_rows(const tft_problem *p, const tfti_frames *f, size_t i,
                      const double *t, double rows[2 * 27])
{
    double q1[2][3], q2[2][3], q3[2][3], l1[3], l2[3], l3[3];
    tfti_norm_line(p, f, i, 0, q1, l1);
    tfti_norm_line(p, f, i, 1, q2, l2);
    tfti_norm_line(p, f, i, 2, q3, l3);
    double w = transfer_weight(t, l2, l3), ws[2] = {w, w};
    tfti_line_rows(q1, l2, l3, ws, rows);
}

int tfti_add_line_rows(const tft_problem *p, const tfti_frames *f,
                       const double *t, tfti_sys *s)
{
    double rows[2 * 27];
    s->tw = NULL;
    if (t) { /* remembered for the exact products of tfti_normal_apply */
        for (int k = 0; k < 27; k++)
            s->twbuf[k] = t[k];
        s->tw = s->twbuf;
    }
    for (size_t i = 0; i < p->n_lines; i++) {
        line_rows(p, f, i, s->tw, rows);
        int rc = tfti_sys_add(s, rows, 2);
        if (rc)
            return rc;
    }
    return TFT_OK;
}

double tfti_normal_apply(const tft_problem *p, const tfti_frames *f,
                         const tfti_sys *s, const double t[27], double g[27])
{
    double rows[4 * 27], e = 0.0;
    for (int k = 0; k < 27; k++)
        g[k] = 0.0;
    for (size_t i = 0; i < p->n_points; i++) {
        double u1[3], u2[3], u3[3];
        tfti_norm_point(p, f, i, 0, u1);
        tfti_norm_point(p, f, i, 1, u2);
        tfti_norm_point(p, f, i, 2, u3);
        if (p->eq_per_point == 4) {
            tfti_point_rows4(u1, u2, u3, rows);
            e += tfti_normal_rows(rows, 4, t, g);
        } else {
            e += tfti_normal_point9(u1, u2, u3, t, g);
        }
    }
    for (size_t i = 0; i < p->n_lines; i++) {
        line_rows(p, f, i, s->tw, rows);
        e += tfti_normal_rows(rows, 2, t, g);
    }
    return e;
}
