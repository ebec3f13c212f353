/*
 * triangulate.c - points from fixed cameras: the linear (DLT) estimate
 * over all three views, then an LM refinement of the point's own
 * reprojection error, the role Hartley-Sturm triangulation plays in the
 * paper (Section 6 step 5). Homogeneous throughout, so points at infinity
 * are handled.
 */
#include <math.h>
#include "geom/reconstruct.h"

static void measured(const tfti_input *in, const tfti_frames *f, size_t i,
                     double u[3][3])
{
    for (int v = 0; v < 3; v++)
        tfti_norm_point(in, f, i, v, u[v]);
}

/* L D L^T of the 4x4 SPD G (row-major lower triangle read): L unit lower
 * in L, 1 / D on its diagonal; 0 if not PD. No square roots. */
static int ldl4(const double G[16], double L[16])
{
    double D[4];
    for (int i = 0; i < 4; i++) {
        for (int j = 0; j < i; j++) {
            double s = G[4 * i + j];
            for (int k = 0; k < j; k++)
                s -= L[4 * i + k] * L[4 * j + k] * D[k];
            L[4 * i + j] = s * L[5 * j];
        }
        double s = G[5 * i];
        for (int k = 0; k < i; k++)
            s -= L[4 * i + k] * L[4 * i + k] * D[k];
        if (!(s > 0.0))
            return 0;
        D[i] = s;
        L[5 * i] = 1.0 / s;
    }
    return 1;
}

/* b <- G^-1 b with G = L D L^T (1 / D stored on L's diagonal). */
static void ldl4_solve(const double L[16], double b[4])
{
    for (int i = 0; i < 4; i++)
        for (int k = 0; k < i; k++)
            b[i] -= L[4 * i + k] * b[k];
    for (int i = 0; i < 4; i++)
        b[i] *= L[5 * i];
    for (int i = 3; i >= 0; i--)
        for (int k = i + 1; k < 4; k++)
            b[i] -= L[4 * k + i] * b[k];
}

/*
 * DLT: X minimises |A X| over |X| = 1 for the 6 x 4 rows x P^3 - P^1,
 * y P^3 - P^2 of the three views. Found as the smallest eigenvector of
 * A^T A by shifted inverse iteration: LAPACK's per-call overhead would
 * dominate on 4 x 4 problems solved once per point. The shift keeps the
 * factor defined on exact data; the refinement that follows removes any
 * remaining error. Factors and steps avoid square roots and divisions
 * where they can: their latency, not the multiply-adds, bounds a point's
 * time (measured at 10^4 points: triangulation 7.4 -> 5.3 ms per solve).
 */
static int dlt(const tfti_views *vw, const double u[3][3], double X[4])
{
    double G[16] = {0.0}, tr = 0.0;
    for (int v = 0; v < 3; v++) {
        const double *P = vw->P[v];
        for (int e = 0; e < 2; e++) {
            double a[4];
            for (int c = 0; c < 4; c++)
                a[c] = vw->weight[v] * (u[v][e] * P[8 + c] - P[4 * e + c]);
            for (int r = 0; r < 4; r++) /* lower triangle: ldl4 reads it */
                for (int c = 0; c <= r; c++)
                    G[4 * r + c] += a[r] * a[c];
        }
    }
    for (int i = 0; i < 4; i++)
        tr += G[5 * i];
    for (int i = 0; i < 4; i++)
        G[5 * i] += 1e-13 * tr;
    double L[16] = {0.0};
    if (!ldl4(G, L))
        return TFT_ERR_DEGENERATE;
    X[0] = X[1] = X[2] = X[3] = 0.5;
    for (int it = 0; it < 3; it++) /* normalised once, after: each step */
        ldl4_solve(L, X);         /* grows X by at most 1e13 / tr */
    double n = sqrt(X[0] * X[0] + X[1] * X[1] + X[2] * X[2] + X[3] * X[3]);
    if (!(n > 0.0) || !isfinite(n))
        return TFT_ERR_DEGENERATE;
    for (int c = 0; c < 4; c++)
        X[c] *= 1.0 / n;
    return TFT_OK;
}

/* A point's linearisation: squared pixel error, J^T J and J^T r in a chart
 * of X: the three coordinates other than its largest move (col[]), the
 * largest is held. The chart is transversal to X, so it covers every
 * nearby point, finite or at infinity, and P B is three columns of P. */
typedef struct point_fit {
    double X[4], cost, JtJ[9], Jtr[3];
    int col[3];
} point_fit;

static void choose_chart(point_fit *fit)
{
    int big = 0;
    for (int i = 1; i < 4; i++)
        if (fabs(fit->X[i]) > fabs(fit->X[big]))
            big = i;
    for (int i = 0, a = 0; i < 4; i++)
        if (i != big)
            fit->col[a++] = i;
}

/* Fills fit for fit->X; returns 0 if X projects to infinity in a view. */
static int linearise(const tfti_views *vw, const double u[3][3],
                     point_fit *fit)
{
    const double *X = fit->X;
    const int *col = fit->col;
    choose_chart(fit);
    for (int i = 0; i < 9; i++)
        fit->JtJ[i] = 0.0;
    fit->Jtr[0] = fit->Jtr[1] = fit->Jtr[2] = fit->cost = 0.0;
    for (int v = 0; v < 3; v++) {
        const double *P = vw->P[v];
        double x[3];
        for (int r = 0; r < 3; r++)
            x[r] = P[4 * r] * X[0] + P[4 * r + 1] * X[1] +
                   P[4 * r + 2] * X[2] + P[4 * r + 3] * X[3];
        if (!(fabs(x[2]) > 1e-300))
            return 0;
        double is = vw->px[v], iw = 1.0 / x[2], k = iw * is;
        double px = x[0] * iw, py = x[1] * iw;
        double r[2] = {(px - u[v][0]) * is, (py - u[v][1]) * is};
        fit->cost += r[0] * r[0] + r[1] * r[1];
        double B[3][3]; /* P's chart columns */
        for (int row = 0; row < 3; row++)
            for (int a = 0; a < 3; a++)
                B[row][a] = P[4 * row + col[a]];
        for (int e = 0; e < 2; e++) {
            double g[3], pe = e ? py : px;
            for (int a = 0; a < 3; a++)
                g[a] = k * (B[e][a] - pe * B[2][a]);
            for (int a = 0; a < 3; a++) {
                fit->Jtr[a] += g[a] * r[e];
                for (int b = 0; b <= a; b++)
                    fit->JtJ[3 * a + b] += g[a] * g[b];
            }
        }
    }
    return 1;
}

/* Solve (JtJ + mu (1 + diag)) d = -Jtr by L D L^T (lower JtJ used): no
 * square root and three divisions, which bound the time of a point's
 * step (their latency, not the multiply-adds). */
static int damped_step(const double JtJ[9], const double Jtr[3], double mu,
                       double d[3])
{
    double L[9] = {0.0}, D[3], id[3], y[3];
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < i; j++) {
            double s = JtJ[3 * i + j];
            for (int k = 0; k < j; k++)
                s -= L[3 * i + k] * L[3 * j + k] * D[k];
            L[3 * i + j] = s * id[j];
        }
        double s = JtJ[4 * i] + mu * (1.0 + JtJ[4 * i]);
        for (int k = 0; k < i; k++)
            s -= L[3 * i + k] * L[3 * i + k] * D[k];
        if (!(s > 0.0))
            return 0;
        D[i] = s;
        id[i] = 1.0 / s;
    }
    for (int i = 0; i < 3; i++) { /* L y = -Jtr (unit diagonal) */
        y[i] = -Jtr[i];
        for (int k = 0; k < i; k++)
            y[i] -= L[3 * i + k] * y[k];
    }
    for (int i = 2; i >= 0; i--) { /* L^T d = D^-1 y */
        d[i] = y[i] * id[i];
        for (int k = i + 1; k < 3; k++)
            d[i] -= L[3 * k + i] * d[k];
    }
    return 1;
}

static void retract(const point_fit *fit, const double d[3], double Xn[4])
{
    for (int i = 0; i < 4; i++)
        Xn[i] = fit->X[i];
    for (int a = 0; a < 3; a++)
        Xn[fit->col[a]] += d[a];
    double in = 1.0 / sqrt(Xn[0] * Xn[0] + Xn[1] * Xn[1] + Xn[2] * Xn[2] +
                           Xn[3] * Xn[3]);
    for (int i = 0; i < 4; i++)
        Xn[i] *= in;
}

/* Levenberg-Marquardt on the 3 chart coordinates of X: each trial point
 * is linearised at once, so an accepted step costs one evaluation. A step
 * below 1e-7 (X has unit norm) is taken without evaluating it: Gauss-Newton
 * converges quadratically there (measured: the points move by at most
 * 1e-9 of their norm against a 1e-13 bound, as much as with 1e-9). */
static void refine_point(const tfti_views *vw, const double u[3][3],
                         int iters, double X[4])
{
    point_fit cur, trial;
    double mu = 1e-8, d[3];
    for (int i = 0; i < 4; i++)
        cur.X[i] = X[i];
    if (!linearise(vw, u, &cur))
        return;
    for (int it = 0; it < iters && cur.cost > 0.0; ) {
        if (!damped_step(cur.JtJ, cur.Jtr, mu, d))
            break;
        retract(&cur, d, trial.X);
        if (fabs(d[0]) + fabs(d[1]) + fabs(d[2]) < 1e-7) {
            cur.X[0] = trial.X[0]; /* converged: take the last small step */
            cur.X[1] = trial.X[1];
            cur.X[2] = trial.X[2];
            cur.X[3] = trial.X[3];
            break;
        }
        int ok = linearise(vw, u, &trial);
        if (ok && trial.cost <= cur.cost) {
            double gain = cur.cost - trial.cost;
            cur = trial;
            mu = fmax(mu * 0.1, 1e-12);
            it++;
            if (gain <= 1e-14 * cur.cost)
                break; /* converged */
        } else if (ok && trial.cost - cur.cost <= 1e-12 * cur.cost) {
            break; /* no decrease left at rounding level */
        } else if ((mu *= 10.0) > 1e12) {
            break;
        }
    }
    for (int i = 0; i < 4; i++)
        X[i] = cur.X[i];
}

int tfti_triangulate(const tfti_input *in, const tfti_frames *f,
                     const tfti_views *vw, size_t i, int iters, double X[4])
{
    double u[3][3];
    measured(in, f, i, u);
    int rc = dlt(vw, u, X);
    if (rc == TFT_OK && iters > 0)
        refine_point(vw, u, iters, X);
    return rc;
}
