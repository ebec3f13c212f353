/* build_rows.c - the equations of all correspondences (Section 6 steps
 * 2-3), generated on the fly from the pixel input. */
#include <math.h>
#include "geom/system.h"

/* The two (weighted) points of view v and the unit line through them. */
void tfti_norm_line(const tfti_input *in, const tfti_frames *f, size_t i,
                    int v, double q[2][3], double l[3])
{
    const tfti_line *ln = &in->lines[i];
    for (int e = 0; e < 2; e++)
        tfti_mat3_vec(f->N[v], ln->q[v][e], q[e]);
    tfti_cross(q[0], q[1], l);
    tfti_scale(l, 3, 1.0 / tfti_norm(l, 3));
}

/* The point's normalised coordinates. Per-point weighting scales u1: the
 * rows are linear in u1, so all of them, and the Kronecker form of their
 * normal matrix (gram.c), scale by the weight. Returns 1 when the rows are
 * weighted one by one instead (tfti_point_rows_weighted). */
static int point_coords(const tfti_sys *s, size_t i, double u[3][3])
{
    for (int v = 0; v < 3; v++)
        tfti_norm_point(s->in, s->f, i, v, u[v]);
    if (!s->pw)
        return 0;
    if (s->pw_kind != TFTI_PW_POINT)
        return 1;
    tfti_scale(u[0], 3, tfti_point_weight(s->eq, u, s->pw));
    return 0;
}

static int add_point(const double u[3][3], tfti_sys *s, double rows[9 * 27])
{
    if (s->eq == 4 && s->mode == TFTI_SYS_GRAM) {
        tfti_stage_point4(s, u[0], u[1], u[2]); /* Kronecker form */
        s->rows += 4;
        return TFT_OK;
    }
    if (s->eq == 4) {
        tfti_point_rows4(u[0], u[1], u[2], rows);
        return tfti_sys_add(s, rows, 4);
    }
    if (s->mode == TFTI_SYS_QR) { /* 4 rows, same normal matrix as eq. 9 */
        tfti_point_rows9_compact(u[0], u[1], u[2], rows);
        return tfti_sys_add(s, rows, 4);
    }
    tfti_stage_point9(s, u[0], u[1], u[2]); /* their normal matrix */
    s->rows += 9;
    return TFT_OK;
}

int tfti_add_point_rows(tfti_sys *s, const double *t)
{
    double rows[9 * 27], u[3][3];
    s->pw = NULL;
    if (t) { /* remembered for the exact products of tfti_normal_apply */
        for (int k = 0; k < 27; k++)
            s->pwbuf[k] = t[k];
        s->pw = s->pwbuf;
    }
    for (size_t i = 0; i < s->in->n; i++) {
        int rc;
        if (point_coords(s, i, u)) {
            int n = tfti_point_rows_weighted(s->eq, s->pw_kind, u, s->pw,
                                             rows);
            rc = tfti_sys_add(s, rows, n);
        } else {
            rc = add_point(u, s, rows);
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

static void line_rows(const tfti_sys *s, size_t i, const double *t,
                      double rows[2 * 27])
{
    double q1[2][3], q2[2][3], q3[2][3], l1[3], l2[3], l3[3];
    tfti_norm_line(s->in, s->f, i, 0, q1, l1);
    tfti_norm_line(s->in, s->f, i, 1, q2, l2);
    tfti_norm_line(s->in, s->f, i, 2, q3, l3);
    double w = transfer_weight(t, l2, l3), ws[2] = {w, w};
    tfti_line_rows(q1, l2, l3, ws, rows);
}

int tfti_add_line_rows(tfti_sys *s, const double *t)
{
    double rows[2 * 27];
    s->tw = NULL;
    if (t) { /* remembered for the exact products of tfti_normal_apply */
        for (int k = 0; k < 27; k++)
            s->twbuf[k] = t[k];
        s->tw = s->twbuf;
    }
    for (size_t i = 0; i < s->in->m; i++) {
        if (s->mode == TFTI_SYS_GRAM) { /* Kronecker form */
            double q1[2][3], q[2][3], l1[3], l2[3], l3[3];
            tfti_norm_line(s->in, s->f, i, 0, q1, l1);
            tfti_norm_line(s->in, s->f, i, 1, q, l2);
            tfti_norm_line(s->in, s->f, i, 2, q, l3);
            tfti_stage_line(s, q1, l2, l3, transfer_weight(s->tw, l2, l3));
            s->rows += 2;
            continue;
        }
        line_rows(s, i, s->tw, rows);
        int rc = tfti_sys_add(s, rows, 2);
        if (rc)
            return rc;
    }
    return TFT_OK;
}

double tfti_normal_apply(const tfti_sys *s, const double t[27],
                         double g[27])
{
    double rows[9 * 27], u[3][3], e = 0.0;
    for (int k = 0; k < 27; k++)
        g[k] = 0.0;
    for (size_t i = 0; i < s->in->n; i++) {
        if (point_coords(s, i, u)) {
            int n = tfti_point_rows_weighted(s->eq, s->pw_kind, u, s->pw,
                                             rows);
            e += tfti_normal_rows(rows, n, t, g);
        } else if (s->eq == 4) {
            e += tfti_normal_point4(u[0], u[1], u[2], t, g);
        } else {
            e += tfti_normal_point9(u[0], u[1], u[2], t, g);
        }
    }
    for (size_t i = 0; i < s->in->m; i++) {
        line_rows(s, i, s->tw, rows);
        e += tfti_normal_rows(rows, 2, t, g);
    }
    return e;
}
