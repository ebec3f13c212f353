/* cov_maps.c - the derivatives of cov_maps.h. */
#include <math.h>
#include <string.h>
#include "geom/cov_maps.h"

/* row += a * D[r] (n entries). */
static void add_row(double *row, double a, const double *D, int r, int n)
{
    for (int c = 0; c < n; c++)
        row[c] += a * D[n * r + c];
}

void tfti_tensor_jac_apply(const double P2[12], const double P3[12],
                           const double *D, int n, double *out)
{
    memset(out, 0, (size_t)(27 * n) * sizeof(double));
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++) {
                double *row = out + n * (9 * i + 3 * j + k);
                /* T_i^{jk} = P2[j][i] P3[k][3] - P2[j][3] P3[k][i] */
                add_row(row, P3[4 * k + 3], D, 4 * j + i, n);
                add_row(row, -P3[4 * k + i], D, 4 * j + 3, n);
                add_row(row, P2[4 * j + i], D, 12 + 4 * k + 3, n);
                add_row(row, -P2[4 * j + 3], D, 12 + 4 * k + i, n);
            }
}

int tfti_epipole_jac(const double P[12], double J[2 * 12])
{
    double e[3] = {P[3], P[7], P[11]};
    if (!(fabs(e[2]) > 1e-12 * tfti_norm(e, 3)))
        return 0;
    memset(J, 0, 2 * 12 * sizeof(double));
    for (int r = 0; r < 2; r++) {
        J[12 * r + 4 * r + 3] = 1.0 / e[2];
        J[12 * r + 11] = -e[r] / (e[2] * e[2]);
    }
    return 1;
}

/* u3 of the pair (i, j) of eq. 7 (see transfer.c). */
static void pair_vector(const double T[27], const double u1[3],
                        const double u2[3], int i, int j, double x[3])
{
    for (int l = 0; l < 3; l++) {
        x[l] = 0.0;
        for (int k = 0; k < 3; k++)
            x[l] += u1[k] * (u2[i] * T[9 * k + 3 * j + l] -
                             u2[j] * T[9 * k + 3 * i + l]);
    }
}

/* The pair tfti_transfer_point_raw uses: the largest vector. */
static void best_pair(const double T[27], const double u1[3],
                      const double u2[3], int *pi, int *pj, double u3[3])
{
    static const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
    double best = -1.0;
    for (int p = 0; p < 3; p++) {
        double x[3];
        pair_vector(T, u1, u2, pairs[p][0], pairs[p][1], x);
        if (tfti_norm(x, 3) > best) {
            best = tfti_norm(x, 3);
            *pi = pairs[p][0];
            *pj = pairs[p][1];
            memcpy(u3, x, sizeof x);
        }
    }
}

/* d u3 / d T (3 x 27) and d u3 / d(x1, y1, x2, y2) (3 x 4) of pair i, j. */
static void homogeneous_jac(const double T[27], const double u1[3],
                            const double u2[3], int i, int j,
                            double H[3 * 27], double G[3 * 4])
{
    memset(H, 0, 3 * 27 * sizeof(double));
    memset(G, 0, 3 * 4 * sizeof(double));
    for (int l = 0; l < 3; l++)
        for (int k = 0; k < 3; k++) {
            double a = T[9 * k + 3 * j + l], b = T[9 * k + 3 * i + l];
            H[27 * l + 9 * k + 3 * j + l] += u1[k] * u2[i];
            H[27 * l + 9 * k + 3 * i + l] -= u1[k] * u2[j];
            if (k < 2)
                G[4 * l + k] += u2[i] * a - u2[j] * b;
            if (i < 2)
                G[4 * l + 2 + i] += u1[k] * a;
            if (j < 2)
                G[4 * l + 2 + j] -= u1[k] * b;
        }
}

int tfti_transfer_point_jac(const double T[27], const double x1[2],
                            const double x2[2], double x3[2],
                            double JT[2 * 27], double Jx[2 * 4])
{
    double u1[3] = {x1[0], x1[1], 1.0}, u2[3] = {x2[0], x2[1], 1.0}, u3[3];
    double H[3 * 27], G[3 * 4];
    int i = 0, j = 1;
    best_pair(T, u1, u2, &i, &j, u3);
    double n = tfti_norm(u3, 3);
    double scale = tfti_norm(T, 27) * tfti_norm(u1, 3) * tfti_norm(u2, 3);
    if (!(n > 1e-10 * scale) || !(fabs(u3[2]) > 1e-14 * n))
        return 0;
    homogeneous_jac(T, u1, u2, i, j, H, G);
    for (int e = 0; e < 2; e++) {
        x3[e] = u3[e] / u3[2];
        for (int c = 0; c < 27; c++)
            JT[27 * e + c] = (H[27 * e + c] - x3[e] * H[54 + c]) / u3[2];
        for (int c = 0; c < 4; c++)
            Jx[4 * e + c] = (G[4 * e + c] - x3[e] * G[8 + c]) / u3[2];
    }
    return 1;
}

/* alpha_v: the returned P_v = alpha_v denormalised(Pn_v). */
static double camera_factor(const tfti_frames *f, int v, const double P[12])
{
    double Pn[12], D[12];
    tfti_camera_to_normalised(f, v, P, Pn);
    tfti_denormalize_camera(f, v, Pn, D);
    double dd = 0.0, pd = 0.0;
    for (int k = 0; k < 12; k++) {
        dd += D[k] * D[k];
        pd += P[k] * D[k];
    }
    return pd / dd;
}

void tfti_camera_cov_map(const tfti_frames *f, const double P[36],
                         const double *Bc, double Jp[24 * 18])
{
    double alpha[2] = {camera_factor(f, 1, P + 12),
                       camera_factor(f, 2, P + 24)};
    for (int c = 0; c < 18; c++)
        for (int v = 0; v < 2; v++) {
            const double *Pv = P + 12 * (v + 1);
            double d[12], along = 0.0;
            tfti_denormalize_camera(f, v + 1, Bc + 24 * c + 12 * v, d);
            for (int k = 0; k < 12; k++)
                along += Pv[k] * d[k];
            for (int k = 0; k < 12; k++) /* unit norm: no move along P_v */
                Jp[18 * (12 * v + k) + c] = alpha[v] * (d[k] - along * Pv[k]);
        }
}
