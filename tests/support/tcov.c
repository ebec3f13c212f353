/*
 * tcov.c - covariance test helpers (tcov.h), written apart from the core.
 */
#include <check.h>
#include <lapacke.h>
#include <math.h>
#include <string.h>
#include "tcov.h"
#include "tgeom.h"

/* K R [I | -c]: R's rows right, down, forward of a camera at c looking
 * at target (y down); R = I when target is NULL. */
static void rig_camera(const double c[3], const double *target, double P[12])
{
    const double f = 50.0 / 36.0 * 600.0, K[9] = {f, 0, 300, 0, f, 300,
                                                   0, 0, 1};
    double R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, KR[9];
    if (target) {
        double fw[3], rt[3], dn[3], down[3] = {0, 1, 0};
        for (int i = 0; i < 3; i++)
            fw[i] = target[i] - c[i];
        tg_cross(down, fw, rt);
        tg_cross(fw, rt, dn);
        for (int i = 0; i < 3; i++) {
            R[i] = rt[i] / tg_norm(rt, 3);
            R[3 + i] = dn[i] / tg_norm(dn, 3);
            R[6 + i] = fw[i] / tg_norm(fw, 3);
        }
    }
    tg_matmul(K, R, 3, 3, 3, KR);
    for (int r = 0; r < 3; r++) {
        for (int k = 0; k < 3; k++)
            P[4 * r + k] = KR[3 * r + k];
        P[4 * r + 3] = -tg_dot(KR + 3 * r, c, 3);
    }
}

/* Stretch the box of tfs_scene_random (+-1 around (0, 0, 5)): depths 3
 * to 7, so that the forward move of camera 2 sees parallax. */
static void stretch(double X[4])
{
    X[0] *= 1.5;
    X[1] *= 1.5;
    X[2] = 5.0 + 2.0 * (X[2] - 5.0);
}

void tc_forward_scene(tfs_scene *s, size_t n, size_t m, unsigned long seed)
{
    static const double c[3][3] = {
        {0.0, 0.0, 0.0}, {0.5, 0.1, 1.0}, {-1.0, 0.3, 0.2}};
    static const double target[3] = {0.0, 0.0, 5.0};
    ck_assert_int_eq(tfs_scene_random(s, n, m, seed), 0);
    for (size_t i = 0; i < n; i++)
        stretch(s->X + 4 * i);
    for (size_t j = 0; j < 2 * m; j++)
        stretch(s->L + 4 * j);
    for (int v = 0; v < 3; v++)
        rig_camera(c[v], v == 2 ? target : NULL, s->P + 12 * v);
    tc_reproject(s);
}

void tc_rig_scene(tfs_scene *s, size_t n, size_t m, unsigned long seed,
                  const double centres[3][3])
{
    ck_assert_int_eq(tfs_scene_random(s, n, m, seed), 0);
    for (int v = 0; v < 3; v++)
        rig_camera(centres[v], NULL, s->P + 12 * v);
    tc_reproject(s);
}

void tc_reproject(tfs_scene *s)
{
    for (size_t i = 0; i < s->n_points; i++)
        for (int v = 0; v < 3; v++)
            tg_project(s->P + 12 * v, s->X + 4 * i, s->pts + 6 * i + 2 * v);
    for (size_t j = 0; j < s->n_lines; j++)
        for (int v = 0; v < 3; v++) {
            tg_project(s->P + 12 * v, s->L + 8 * j, s->segs + 12 * j + 4 * v);
            tg_project(s->P + 12 * v, s->L + 8 * j + 4,
                       s->segs + 12 * j + 4 * v + 2);
        }
}

/* Every image point of view v of the noise-free scene, in turn. */
static void true_image(const tfs_scene *s, int v, size_t k, double xy[2])
{
    if (k < s->n_points) {
        tg_project(s->P + 12 * v, s->X + 4 * k, xy);
        return;
    }
    k -= s->n_points;
    tg_project(s->P + 12 * v, s->L + 8 * (k / 2) + 4 * (k % 2), xy);
}

void tc_normalisations(const tfs_scene *s, double N[3][9])
{
    size_t count = s->n_points + 2 * s->n_lines;
    for (int v = 0; v < 3; v++) {
        double c[2] = {0.0, 0.0}, mean = 0.0, xy[2];
        for (size_t k = 0; k < count; k++) {
            true_image(s, v, k, xy);
            c[0] += xy[0] / (double)count;
            c[1] += xy[1] / (double)count;
        }
        for (size_t k = 0; k < count; k++) {
            true_image(s, v, k, xy);
            mean += hypot(xy[0] - c[0], xy[1] - c[1]) / (double)count;
        }
        double g = sqrt(2.0) / mean, M[9] = {g, 0, -g * c[0], 0, g,
                                             -g * c[1], 0, 0, 1};
        memcpy(N[v], M, sizeof M);
    }
}

/* out = eq. 12 of T (no normalising). */
static void change(const double N[3][9], const double N1i[9],
                   const double T[27], double out[27])
{
    for (int a = 0; a < 3; a++)
        for (int s = 0; s < 3; s++)
            for (int t = 0; t < 3; t++) {
                double acc = 0.0;
                for (int i = 0; i < 3; i++)
                    for (int j = 0; j < 3; j++)
                        for (int k = 0; k < 3; k++)
                            acc += N1i[3 * i + a] * N[1][3 * s + j] *
                                   N[2][3 * t + k] * T[9 * i + 3 * j + k];
                out[9 * a + 3 * s + t] = acc;
            }
}

void tc_frames_map(const double N[3][9], double L[27 * 27])
{
    double N1i[9];
    ck_assert(tg_inv3(N[0], N1i));
    for (int c = 0; c < 27; c++) { /* the linear map, column by column */
        double e[27] = {0.0}, col[27];
        e[c] = 1.0;
        change(N, N1i, e, col);
        for (int r = 0; r < 27; r++)
            L[27 * r + c] = col[r];
    }
}

void tc_tensor_in_frames(const double L[27 * 27], const double T[27],
                         const double *ref, const double *C, double Tn[27],
                         double *Cn)
{
    double raw[27], J[27 * 27], JC[27 * 27];
    tg_matmul(L, T, 27, 27, 1, raw);
    double n = tg_norm(raw, 27), sg = ref && tg_dot(raw, ref, 27) < 0 ? -1 : 1;
    for (int r = 0; r < 27; r++)
        Tn[r] = sg * raw[r] / n;
    if (!C)
        return;
    for (int r = 0; r < 27; r++) /* (I - t t^T) L / |L T| */
        for (int c = 0; c < 27; c++) {
            double acc = 0.0;
            for (int k = 0; k < 27; k++)
                acc += ((r == k) - Tn[r] * Tn[k]) * L[27 * k + c];
            J[27 * r + c] = acc / n;
        }
    tg_matmul(J, C, 27, 27, 27, JC);
    for (int r = 0; r < 27; r++)
        for (int c = 0; c < 27; c++)
            Cn[27 * r + c] = tg_dot(JC + 27 * r, J + 27 * c, 27);
}

void tc_sym_eigen(int n, const double *A, double *w, double *V)
{
    memcpy(V, A, (size_t)(n * n) * sizeof(double));
    ck_assert_int_eq(LAPACKE_dsyev(LAPACK_ROW_MAJOR, 'V', 'U', n, V, n, w),
                     0);
}

void tc_cov(tft_problem *p, int kind, size_t index, double *out)
{
    int rc = tft_get_covariance(p, kind, index, out);
    ck_assert_msg(rc == TFT_OK, "covariance kind %d (%zu): %d (%s)", kind,
                  index, rc, tft_errmsg(p));
}

void tc_test_points(const tfs_scene *s, size_t k, double *X)
{
    size_t h = s->n_points / 2;
    ck_assert_uint_le(k, h);
    for (size_t i = 0; i < k; i++)
        for (int c = 0; c < 4; c++)
            X[4 * i + c] = 0.5 * (s->X[4 * i + c] + s->X[4 * (i + h) + c]);
}
