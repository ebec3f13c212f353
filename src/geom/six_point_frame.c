/*
 * six_point_frame.c - how well a basis frame of the six-point solver is
 * conditioned, judged on a reconstruction.
 *
 * When the four basis points are nearly coplanar in space, the frame that
 * sends them to E1..E4 and the fifth point to (1,1,1,1) squeezes every
 * other point and the camera centres towards (1,1,1,1): the dual F is then
 * nearly skew-symmetric and rounding in u, w is amplified by powers of the
 * squeeze (a 1e-3 squeeze costs about 1e-8 in the tensor). Image triangles
 * cannot see this; the reconstruction of any basis can, for all bases.
 */
#include <math.h>
#include <string.h>
#include "geom/six_point.h"

static double unit4(const double x[4], double out[4])
{
    double n = sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3]);
    for (int i = 0; i < 4; i++)
        out[i] = n > 0.0 ? x[i] / n : 0.0;
    return n;
}

/* sin of the angle between unit vectors with cosine c. */
static double sine(double c) { return sqrt(c * c < 1.0 ? 1.0 - c * c : 0.0); }

/* The pairs among E1..E4 and X5 are fixed (sines 1 and sqrt(3)/2): only
 * those with X6 or a centre are computed. */
double tfti_six_spread(const double X6[4], const double C[12])
{
    double q[4][4], m = 1.0;
    if (!(unit4(X6, q[0]) > 0.0))
        return 0.0;
    for (int v = 0; v < 3; v++)
        if (!(unit4(C + 4 * v, q[1 + v]) > 0.0))
            return 0.0;
    for (int a = 0; a < 4; a++) {
        double s = 0.5 * (q[a][0] + q[a][1] + q[a][2] + q[a][3]); /* X5 */
        double c = sine(s);
        m = c < m ? c : m;
        for (int i = 0; i < 4; i++) { /* E_i */
            c = sine(q[a][i]);
            m = c < m ? c : m;
        }
        for (int b = a + 1; b < 4; b++) {
            c = sine(q[a][0] * q[b][0] + q[a][1] * q[b][1] +
                     q[a][2] * q[b][2] + q[a][3] * q[b][3]);
            m = c < m ? c : m;
        }
    }
    return m;
}

void tfti_six_centres(const double c[12], double C[12])
{
    for (int v = 0; v < 3; v++) { /* null vector of [[a,0,0,d],[0,b,0,d],..] */
        double a = c[4 * v], b = c[4 * v + 1], g = c[4 * v + 2];
        double d = c[4 * v + 3];
        C[4 * v] = -d * b * g, C[4 * v + 1] = -d * a * g;
        C[4 * v + 2] = -d * a * b, C[4 * v + 3] = a * b * g;
    }
}

/* B z = r for nrhs right-hand sides (columns of r, 4 x nrhs row-major) by
 * Gaussian elimination with partial pivoting; 0 if B is singular. */
static int solve4(double B[16], double *r, int nrhs)
{
    for (int k = 0; k < 4; k++) {
        int p = k;
        for (int i = k + 1; i < 4; i++)
            if (fabs(B[4 * i + k]) > fabs(B[4 * p + k]))
                p = i;
        if (!(fabs(B[4 * p + k]) > 0.0))
            return 0;
        for (int j = 0; j < 4 && p != k; j++) {
            double t = B[4 * k + j];
            B[4 * k + j] = B[4 * p + j], B[4 * p + j] = t;
        }
        for (int j = 0; j < nrhs && p != k; j++) {
            double t = r[nrhs * k + j];
            r[nrhs * k + j] = r[nrhs * p + j], r[nrhs * p + j] = t;
        }
        for (int i = k + 1; i < 4; i++) {
            double f = B[4 * i + k] / B[4 * k + k];
            for (int j = k; j < 4; j++)
                B[4 * i + j] -= f * B[4 * k + j];
            for (int j = 0; j < nrhs; j++)
                r[nrhs * i + j] -= f * r[nrhs * k + j];
        }
    }
    for (int k = 3; k >= 0; k--)
        for (int j = 0; j < nrhs; j++) {
            double s = r[nrhs * k + j];
            for (int i = k + 1; i < 4; i++)
                s -= B[4 * k + i] * r[nrhs * i + j];
            r[nrhs * k + j] = s / B[4 * k + k];
        }
    return 1;
}

/* The basis nb sends its points to E1..E4 (columns of B^-1 Y) and ne[0]
 * to (1,1,1,1) (rows scaled by 1 / alpha); X6 and the centres follow. */
double tfti_six_spread_in(const double Y[24], const double C[12],
                          const int nb[4], const int ne[2])
{
    double B[16], r[20], X6[4], Cn[12];
    for (int i = 0; i < 4; i++) {
        for (int k = 0; k < 4; k++)
            B[4 * i + k] = Y[4 * nb[k] + i];
        r[5 * i] = Y[4 * ne[0] + i];
        r[5 * i + 1] = Y[4 * ne[1] + i];
        for (int v = 0; v < 3; v++)
            r[5 * i + 2 + v] = C[4 * v + i];
    }
    if (!solve4(B, r, 5))
        return 0.0;
    for (int i = 0; i < 4; i++) {
        if (!(fabs(r[5 * i]) > 0.0))
            return 0.0;
        X6[i] = r[5 * i + 1] / r[5 * i];
        for (int v = 0; v < 3; v++)
            Cn[4 * v + i] = r[5 * i + 2 + v] / r[5 * i];
    }
    return tfti_six_spread(X6, Cn);
}
