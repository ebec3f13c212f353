/*
 * minimal.c - the smallest complete use of libtrifocal: ten points seen by
 * three known cameras, the trifocal tensor from them, and its residuals.
 *
 *   cc minimal.c $(pkg-config --cflags --libs trifocal) -o minimal
 */
#include <stdio.h>
#include <stdlib.h>
#include <trifocal.h>

#define N 10

/* Stop with the library's message if a call failed. */
static void check(int status, tft_problem *p, const char *what)
{
    if (status == TFT_OK)
        return;
    fprintf(stderr, "%s: %s\n", what,
            p ? tft_errmsg(p) : tft_strerror(status));
    tft_problem_destroy(p);
    exit(1);
}

/* P = K [R | t] with f = 800 px and the principal point at (320, 240). */
static void camera(const double R[9], const double t[3], double P[12])
{
    const double K[9] = {800, 0, 320, 0, 800, 240, 0, 0, 1};
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 4; c++) {
            P[4 * r + c] = 0;
            for (int k = 0; k < 3; k++)
                P[4 * r + c] += K[3 * r + k] * (c < 3 ? R[3 * k + c] : t[k]);
        }
}

static void project(const double P[12], const double X[3], double x[2])
{
    double h[3];
    for (int r = 0; r < 3; r++)
        h[r] = P[4 * r] * X[0] + P[4 * r + 1] * X[1] + P[4 * r + 2] * X[2] +
               P[4 * r + 3];
    x[0] = h[0] / h[2];
    x[1] = h[1] / h[2];
}

int main(void)
{
    /* Three cameras: rotations by about 16 degrees (cos 0.96, sin 0.28). */
    const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    const double Ry[9] = {0.96, 0, 0.28, 0, 1, 0, -0.28, 0, 0.96};
    const double Rx[9] = {1, 0, 0, 0, 0.96, -0.28, 0, 0.28, 0.96};
    const double t1[3] = {0, 0, 0}, t2[3] = {-1, 0, 0.2};
    const double t3[3] = {0.1, -1, 0.3};
    const double X[N][3] = {
        {-1.0, -0.8, 4.0}, {0.9, -1.1, 5.2}, {0.2, 0.7, 4.6},
        {-0.6, 1.2, 5.8},  {1.3, 0.4, 6.1},  {-1.4, 0.1, 5.0},
        {0.5, -0.3, 3.7},  {-0.2, -1.3, 6.4}, {1.1, 1.0, 4.3},
        {0.0, 0.2, 5.5}};
    double P[3][12], xy[N][6], T[27], Ttrue[27], pts_rms, lines_rms, dmax = 0;
    tft_problem *p = NULL;

    camera(I, t1, P[0]);
    camera(Ry, t2, P[1]);
    camera(Rx, t3, P[2]);
    for (int i = 0; i < N; i++)
        for (int v = 0; v < 3; v++)
            project(P[v], X[i], &xy[i][2 * v]);

    check(tft_problem_create(&p), p, "create");
    check(tft_add_points(p, &xy[0][0], N), p, "add points");
    check(tft_solve(p), p, "solve");
    check(tft_get_tensor(p, T), p, "tensor");
    check(tft_get_residuals(p, TFT_RESIDUALS_LINEAR, &pts_rms, &lines_rms), p,
          "residuals");

    printf("libtrifocal %s, tensor T[9i + 3j + k] = T_i^{jk}:\n",
           tft_version());
    for (int i = 0; i < 3; i++) {
        printf("  i = %d\n", i + 1);
        for (int j = 0; j < 3; j++)
            printf("    % .6e % .6e % .6e\n", T[9 * i + 3 * j],
                   T[9 * i + 3 * j + 1], T[9 * i + 3 * j + 2]);
    }
    printf("point residual (RMS): %.3g px\n", pts_rms);
    tft_problem_destroy(p);

    /* Exact data: the tensor equals the true cameras' one (both have unit
     * norm and the same sign convention). */
    check(tft_tensor_from_cameras(P[0], P[1], P[2], Ttrue), NULL, "tensor");
    for (int k = 0; k < 27; k++) {
        double d = T[k] > Ttrue[k] ? T[k] - Ttrue[k] : Ttrue[k] - T[k];
        dmax = d > dmax ? d : dmax;
    }
    printf("largest difference from the true tensor: %.3g\n", dmax);
    return dmax < 1e-6 ? 0 : 1;
}
