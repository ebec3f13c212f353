/* solve.c - the linear pipeline of Section 6, driven step by step. */
#include <math.h>
#include <string.h>
#include "geom/cameras.h"
#include "geom/reconstruct.h"

static int make_frames(tft_problem *p, tfti_frames *f)
{
    for (int v = 0; v < 3; v++) {
        int rc = tfti_normalization(p, v, f->N[v]);
        if (rc)
            return tfti_fail_at(p, rc, "cannot normalise", "view",
                                (size_t)v + 1);
        tfti_inv3(f->N[v], f->Ninv[v]);
    }
    return TFT_OK;
}

/* Sections 4 and 5 in the normalised frame: tensor, epipoles, cameras. */
static int estimate(tft_problem *p, const tfti_frames *f, int full,
                    double t[27], double Pn[3][12])
{
    tfti_sys s;
    double a4[3], b4[3];
    size_t rows = p->n_points * (size_t)(full ? p->eq_per_point : 4) +
                  2 * p->n_lines;
    int rc = tfti_sys_init(p, &s, full, rows);
    if (rc)
        return tfti_fail(p, rc, "equation storage");
    rc = tfti_linear_tensor(p, f, &s, full, t, p->res.sv);
    if (!rc && !(p->res.sv[25] > 1e-9 * p->res.sv[0]))
        rc = tfti_fail(p, TFT_ERR_DEGENERATE,
                       "the equations leave the tensor undetermined");
    if (!rc && (rc = tfti_epipoles(t, a4, b4)) != TFT_OK)
        rc = tfti_fail(p, rc, "epipoles (Proposition 2)");
    if (!rc) {
        if (p->camera_method == TFT_CAMERAS_CLOSED_FORM)
            rc = tfti_cameras_closed_form(t, a4, b4, Pn[1], Pn[2]);
        else if (p->camera_method == TFT_CAMERAS_DIRECT)
            rc = tfti_cameras_direct(t, a4, b4, Pn[1], Pn[2]);
        else
            rc = tfti_cameras_recompute(p, &s, a4, b4, Pn[1], Pn[2]);
        if (rc)
            rc = tfti_fail(p, rc, "camera matrices");
    }
    tfti_sys_free(p, &s);
    return rc;
}

static int alloc_results(tft_problem *p)
{
    tfti_result *r = &p->res;
    r->X = tfti_alloc(p, tfti_mul(p->n_points, 4 * sizeof(double)));
    r->point_res = tfti_alloc(p, tfti_mul(p->n_points, sizeof(double)));
    r->L = tfti_alloc(p, tfti_mul(p->n_lines, 8 * sizeof(double)));
    r->line_res = tfti_alloc(p, tfti_mul(p->n_lines, sizeof(double)));
    if ((p->n_points && (!r->X || !r->point_res)) ||
        (p->n_lines && (!r->L || !r->line_res)))
        return tfti_fail(p, TFT_ERR_NOMEM, "result arrays");
    return TFT_OK;
}

/* Section 6 step 5 in the normalised frame, results in pixels. */
static int reconstruct(tft_problem *p, const tfti_frames *f,
                       const tfti_views *vw)
{
    for (size_t i = 0; i < p->n_points; i++) {
        double Xn[4];
        int rc = tfti_triangulate(p, f, vw, i, p->tri_iters, Xn);
        if (rc)
            return tfti_fail_at(p, rc, "triangulation", "point", i);
        tfti_denormalize_point(f, Xn, p->res.X + 4 * i);
    }
    for (size_t i = 0; i < p->n_lines; i++) {
        double Ln[8];
        int rc = tfti_line3d(p, f, vw, i, Ln);
        if (rc)
            return tfti_fail_at(p, rc, "line reconstruction", "line", i);
        tfti_denormalize_point(f, Ln, p->res.L + 8 * i);
        tfti_denormalize_point(f, Ln + 4, p->res.L + 8 * i + 4);
    }
    return TFT_OK;
}

static void epipole_out(const double P[12], double e[3])
{
    for (int r = 0; r < 3; r++)
        e[r] = P[4 * r + 3];
    double n = tfti_norm(e, 3);
    tfti_scale(e, 3, fabs(e[2]) > 1e-12 * n ? 1.0 / e[2] : 1.0 / n);
}

/* Pixel cameras with unit P2, P3 whose tensor is +T; T, T_lin, e, F. */
static void pixel_results(tft_problem *p, const tfti_frames *f,
                          const double t[27], const double Pn[3][12])
{
    tfti_result *r = &p->res;
    double *P = r->P, Tc[27];
    memset(P, 0, 12 * sizeof(double));
    P[0] = P[5] = P[10] = 1.0;
    for (int v = 1; v < 3; v++) {
        tfti_denormalize_camera(f, v, Pn[v], P + 12 * v);
        tfti_unit_sign(P + 12 * v, 12);
    }
    tfti_tensor_of_cameras_I(P + 12, P + 24, Tc);
    int im = 0;
    for (int i = 1; i < 27; i++)
        if (fabs(Tc[i]) > fabs(Tc[im]))
            im = i;
    if (Tc[im] < 0.0) { /* flip P3 so that the cameras give +T */
        tfti_scale(P + 24, 12, -1.0);
        tfti_scale(Tc, 27, -1.0);
    }
    memcpy(r->T, Tc, sizeof Tc);
    tfti_scale(r->T, 27, 1.0 / tfti_norm(Tc, 27));
    tfti_tensor_change(t, f->N[0], f->Ninv[1], f->Ninv[2], r->T_lin);
    tfti_unit_sign(r->T_lin, 27);
    epipole_out(P + 12, r->e21);
    epipole_out(P + 24, r->e31);
    tfti_fundamental(r->T, r->e21, r->e31, r->F21, r->F31);
    tfti_unit_sign(r->F21, 9);
    tfti_unit_sign(r->F31, 9);
}

static void views_of(const tfti_frames *f, double Pn[3][12], tfti_views *vw)
{
    memset(Pn[0], 0, 12 * sizeof(double));
    Pn[0][0] = Pn[0][5] = Pn[0][10] = 1.0;
    for (int v = 0; v < 3; v++) {
        memcpy(vw->P[v], Pn[v], 12 * sizeof(double));
        vw->scale[v] = f->N[v][0];
        vw->weight[v] = 1.0 / tfti_norm(Pn[v], 12);
    }
}

int tfti_solve_mode(tft_problem *p, int full)
{
    tfti_frames f;
    tfti_views vw;
    double t[27], Pn[3][12];
    int rc = tfti_check(p);
    if (rc)
        return rc;
    tfti_results_free(p);
    p->msg[0] = '\0';
    if (2 * p->n_lines + 4 * p->n_points < 26)
        return tfti_fail(p, TFT_ERR_TOO_FEW, "need 7 points, 13 lines or a mix");
    if ((rc = make_frames(p, &f)) || (rc = estimate(p, &f, full, t, Pn)))
        return rc;
    views_of(&f, Pn, &vw);
    if ((rc = alloc_results(p)) || (rc = reconstruct(p, &f, &vw))) {
        tfti_results_free(p);
        return rc;
    }
    pixel_results(p, &f, t, Pn);
    tfti_residuals(p, p->res.P, p->res.X, p->res.L, p->res.point_res,
                   p->res.line_res, &p->res.points_rms, &p->res.lines_rms);
    p->solved = 1;
    return TFT_OK;
}

int tft_solve(tft_problem *p) { return tfti_solve_mode(p, 0); }
