/* finish.c - from normalised-frame cameras to every result in pixels:
 * structure, tensor, epipoles, fundamental matrices, residuals. */
#include <math.h>
#include <string.h>
#include "pipeline/pipeline.h"

/* Section 6 step 5 in the normalised frame, results in pixels. */
int tfti_reconstruct(tfti_job *j, const tfti_frames *f, const tfti_views *vw)
{
    for (size_t i = 0; i < j->in.n; i++) {
        double Xn[4];
        int rc = tfti_triangulate(&j->in, f, vw, i, j->lin.tri_iters, Xn);
        if (rc)
            return tfti_fail_at(j->c->msg, rc, "triangulation", "point", i);
        tfti_denormalize_point(f, Xn, j->res.X + 4 * i);
    }
    for (size_t i = 0; i < j->in.m; i++) {
        double Ln[8];
        int rc = tfti_line3d(&j->in, f, vw, i, Ln);
        if (rc)
            return tfti_fail_at(j->c->msg, rc, "line reconstruction", "line",
                                i);
        tfti_denormalize_point(f, Ln, j->res.L + 8 * i);
        tfti_denormalize_point(f, Ln + 4, j->res.L + 8 * i + 4);
    }
    return TFT_OK;
}

double tfti_camera_cost(const tfti_job *j, const tfti_frames *f,
                        double Pn[3][12])
{
    tfti_views vw;
    double P[36] = {0.0}, cost = 0.0;
    tfti_views_of(f, Pn, &vw);
    P[0] = P[5] = P[10] = 1.0;
    for (int v = 1; v < 3; v++)
        tfti_denormalize_camera(f, v, Pn[v], P + 12 * v);
    for (size_t i = 0; i < j->in.n; i++) {
        double Xn[4], X[4];
        if (tfti_triangulate(&j->in, f, &vw, i, j->lin.tri_iters, Xn))
            return HUGE_VAL;
        tfti_denormalize_point(f, Xn, X);
        cost += tfti_point_sq(P, j->in.pts + 6 * i, X);
    }
    for (size_t i = 0; i < j->in.m; i++) {
        double Ln[8], L[8];
        if (tfti_line3d(&j->in, f, &vw, i, Ln))
            return HUGE_VAL;
        tfti_denormalize_point(f, Ln, L);
        tfti_denormalize_point(f, Ln + 4, L + 4);
        cost += tfti_line_sq(P, &j->in.lines[i], L);
    }
    return cost;
}

static void epipole_out(const double P[12], double e[3])
{
    for (int r = 0; r < 3; r++)
        e[r] = P[4 * r + 3];
    double n = tfti_norm(e, 3);
    tfti_scale(e, 3, fabs(e[2]) > 1e-12 * n ? 1.0 / e[2] : 1.0 / n);
}

/* Pixel cameras with unit P2, P3 whose tensor is +T; T, T_lin, e, F. */
void tfti_pixel_results(tfti_job *j, const tfti_frames *f, const double *t,
                        const double Pn[3][12])
{
    tfti_result *r = &j->res;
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
    if (t) { /* the linear tensor, when there is one */
        tfti_tensor_change(t, f->N[0], f->Ninv[1], f->Ninv[2], r->T_lin);
        tfti_unit_sign(r->T_lin, 27);
    }
    epipole_out(P + 12, r->e21);
    epipole_out(P + 24, r->e31);
    tfti_fundamental(r->T, r->e21, r->e31, r->F21, r->F31);
    tfti_unit_sign(r->F21, 9);
    tfti_unit_sign(r->F31, 9);
}

void tfti_views_of(const tfti_frames *f, double Pn[3][12], tfti_views *vw)
{
    memset(Pn[0], 0, 12 * sizeof(double));
    Pn[0][0] = Pn[0][5] = Pn[0][10] = 1.0;
    for (int v = 0; v < 3; v++) {
        memcpy(vw->P[v], Pn[v], 12 * sizeof(double));
        vw->px[v] = 1.0 / f->N[v][0];
        vw->weight[v] = 1.0 / tfti_norm(Pn[v], 12);
    }
}

/* Unit norm up to rounding: fails for an array that vanished (underflow)
 * or holds NaN/Inf. */
static int unit(const double *x, size_t n)
{
    return tfti_all_finite(x, n) && fabs(tfti_norm(x, n) - 1.0) < 1e-9;
}

/* The header's promises on the results. Finite cameras can still break
 * them (e.g. P2 = [~0 | e] makes F21 underflow to 0: found by
 * tests/fuzz), and such cameras are degenerate. */
static int results_valid(const tfti_job *j, const double *t)
{
    const tfti_result *r = &j->res;
    return unit(r->T, 27) && (!t || unit(r->T_lin, 27)) &&
           unit(r->F21, 9) && unit(r->F31, 9) && unit(r->P + 12, 12) &&
           unit(r->P + 24, 12) && tfti_all_finite(r->e21, 3) &&
           tfti_all_finite(r->e31, 3) &&
           tfti_all_finite(r->X, 4 * j->in.n) &&
           tfti_all_finite(r->L, 8 * j->in.m);
}

int tfti_finish(tfti_job *j, const tfti_frames *f, const double *t,
                double Pn[3][12])
{
    tfti_views vw;
    int rc;
    tfti_views_of(f, Pn, &vw);
    if ((rc = tfti_results_alloc(j)) || (rc = tfti_reconstruct(j, f, &vw))) {
        tfti_results_free(j);
        return rc;
    }
    tfti_pixel_results(j, f, t, Pn);
    if (!results_valid(j, t)) {
        tfti_results_free(j);
        return tfti_fail(j->c->msg, TFT_ERR_DEGENERATE,
                         "vanishing or non-finite tensor, fundamental "
                         "matrix or cameras");
    }
    tfti_job_residuals(j);
    j->res.lin_points_rms = j->res.points_rms;
    j->res.lin_lines_rms = j->res.lines_rms;
    j->solved = 1;
    return TFT_OK;
}
