/*
 * scene.c - seeded synthetic three-view scenes (Section 7 of the paper):
 * 35 mm cameras with a 50 mm lens, 600 x 600 px images, the scene about
 * 5 units ahead. Every random choice comes from one tfs_rng stream, so a
 * seed fixes the whole scene.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "scene.h"

#define FOCAL (50.0 / 36.0 * 600.0)
#define IMAGE 600.0
#define MARGIN 10.0     /* keep projections this far inside the image */
#define MAX_TRIES 100000
#define HOUSE_POINTS 10
#define HOUSE_EDGES 17

static const double scene_centre[3] = {0.0, 0.0, 5.0};

/* Nominal camera centres: non-collinear, 1-2 units apart. */
static const double camera_base[3][3] = {
    {-1.0, 0.1, 0.0}, {0.2, -0.5, 0.3}, {1.0, 0.3, -0.2}};

static void mat3_mul(const double A[9], const double B[9], double C[9])
{
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            C[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] +
                           A[3 * i + 2] * B[6 + j];
}

static void cross(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

static void normalize3(double a[3])
{
    double n = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    a[0] /= n;
    a[1] /= n;
    a[2] /= n;
}

/* Rotation by the axis-angle vector w (Rodrigues' formula). */
static void rodrigues(const double w[3], double R[9])
{
    double th = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    double k[3], s, c;
    int i, j;
    if (th == 0.0) {
        memset(R, 0, 9 * sizeof *R);
        R[0] = R[4] = R[8] = 1.0;
        return;
    }
    for (i = 0; i < 3; i++)
        k[i] = w[i] / th;
    s = sin(th);
    c = 1.0 - cos(th);
    /* R = cos I + (1 - cos) k k^T + sin [k]x */
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            R[3 * i + j] = (i == j ? cos(th) : 0.0) + c * k[i] * k[j];
    R[1] -= s * k[2];
    R[2] += s * k[1];
    R[3] += s * k[2];
    R[5] -= s * k[0];
    R[6] -= s * k[1];
    R[7] += s * k[0];
}

/* Rows right, down, forward of a camera at c looking at target; image y
 * grows downwards, as world y does. */
static void look_at(const double c[3], const double target[3], double R[9])
{
    static const double down[3] = {0.0, 1.0, 0.0};
    double f[3], r[3], d[3];
    int i;
    for (i = 0; i < 3; i++)
        f[i] = target[i] - c[i];
    normalize3(f);
    cross(down, f, r);
    normalize3(r);
    cross(f, r, d);
    for (i = 0; i < 3; i++) {
        R[i] = r[i];
        R[3 + i] = d[i];
        R[6 + i] = f[i];
    }
}

/* P = K [R | -R c] with K = [f 0 300; 0 f 300; 0 0 1]. */
static void compose_camera(const double R[9], const double c[3], double P[12])
{
    static const double K[9] = {FOCAL, 0.0, IMAGE / 2, 0.0, FOCAL,
                                IMAGE / 2, 0.0, 0.0, 1.0};
    double KR[9];
    int i;
    mat3_mul(K, R, KR);
    for (i = 0; i < 3; i++) {
        P[4 * i] = KR[3 * i];
        P[4 * i + 1] = KR[3 * i + 1];
        P[4 * i + 2] = KR[3 * i + 2];
        P[4 * i + 3] = -(KR[3 * i] * c[0] + KR[3 * i + 1] * c[1] +
                         KR[3 * i + 2] * c[2]);
    }
}

/* Camera v: jittered centre, aimed near the scene centre, then turned by a
 * small random rotation (about a degree). */
static void random_camera(tfs_rng *r, int v, double P[12])
{
    double c[3], target[3], w[3], Rl[9], Rs[9], R[9];
    int i;
    for (i = 0; i < 3; i++) {
        c[i] = camera_base[v][i] + tfs_rng_range(r, -0.15, 0.15);
        target[i] = scene_centre[i] + tfs_rng_range(r, -0.2, 0.2);
        w[i] = tfs_rng_range(r, -0.02, 0.02);
    }
    look_at(c, target, Rl);
    rodrigues(w, Rs);
    mat3_mul(Rs, Rl, R);
    compose_camera(R, c, P);
}

/* Project the Euclidean point X by P; 1 if it lies in front of the camera
 * and inside the image margin. */
static int project(const double P[12], const double X[3], double xy[2])
{
    double h[3];
    int i;
    for (i = 0; i < 3; i++)
        h[i] = P[4 * i] * X[0] + P[4 * i + 1] * X[1] + P[4 * i + 2] * X[2] +
               P[4 * i + 3];
    if (h[2] <= 0.0)
        return 0;
    xy[0] = h[0] / h[2];
    xy[1] = h[1] / h[2];
    return xy[0] >= MARGIN && xy[0] <= IMAGE - MARGIN && xy[1] >= MARGIN &&
           xy[1] <= IMAGE - MARGIN;
}

/* All three views are projected (no short cut), so xy is always set. */
static int visible(const double P[36], const double X[3], double xy[6])
{
    int a = project(P, X, xy);
    int b = project(P + 12, X, xy + 2);
    int c = project(P + 24, X, xy + 4);
    return a && b && c;
}

static void box_point(tfs_rng *r, double X[3])
{
    int i;
    for (i = 0; i < 3; i++)
        X[i] = scene_centre[i] + tfs_rng_range(r, -1.0, 1.0);
}

/* Point i: rejection-sampled in the box until all three views see it. */
static void random_point(tfs_scene *s, tfs_rng *r, size_t i)
{
    double X[3], xy[6];
    int t;
    for (t = 0; t < MAX_TRIES; t++) {
        box_point(r, X);
        if (visible(s->P, X, xy))
            break;
    }
    memcpy(s->X + 4 * i, X, sizeof X);
    s->X[4 * i + 3] = 1.0;
    memcpy(s->pts + 6 * i, xy, sizeof xy);
}

static double dist2(const double *a, const double *b, int n)
{
    double d = 0.0;
    int i;
    for (i = 0; i < n; i++)
        d += (a[i] - b[i]) * (a[i] - b[i]);
    return d;
}

/* A 3D segment worth measuring: long in space and in every image. */
static int good_segment(const double P[36], const double A[3],
                        const double B[3])
{
    double a[6], b[6];
    int v;
    if (dist2(A, B, 3) < 0.8 * 0.8 || !visible(P, A, a) || !visible(P, B, b))
        return 0;
    for (v = 0; v < 3; v++)
        if (dist2(a + 2 * v, b + 2 * v, 2) < 60.0 * 60.0)
            return 0;
    return 1;
}

/* View v's image of a random 50-90 % piece of the segment A-B, so the
 * endpoints of different views are images of different 3D points. */
static void sub_segment(tfs_rng *r, const double P[12], const double A[3],
                        const double B[3], double out[4])
{
    double frac = tfs_rng_range(r, 0.5, 0.9);
    double t0 = tfs_rng_range(r, 0.0, 1.0 - frac);
    double E[2][3];
    int i, e;
    for (e = 0; e < 2; e++)
        for (i = 0; i < 3; i++)
            E[e][i] = A[i] + (t0 + e * frac) * (B[i] - A[i]);
    project(P, E[0], out);
    project(P, E[1], out + 2);
}

/* Store segment j (true 3D endpoints A, B) and its three images. */
static void store_segment(tfs_scene *s, tfs_rng *r, size_t j,
                          const double A[3], const double B[3])
{
    double *L = s->L + 8 * j;
    int v;
    memcpy(L, A, 3 * sizeof *A);
    memcpy(L + 4, B, 3 * sizeof *B);
    L[3] = L[7] = 1.0;
    for (v = 0; v < 3; v++)
        sub_segment(r, s->P + 12 * v, A, B, s->segs + 12 * j + 4 * v);
}

static void random_segment(tfs_scene *s, tfs_rng *r, size_t j)
{
    double A[3], B[3];
    int t;
    for (t = 0; t < MAX_TRIES; t++) {
        box_point(r, A);
        box_point(r, B);
        if (good_segment(s->P, A, B))
            break;
    }
    store_segment(s, r, j, A, B);
}

/* calloc that treats a count of 0 as success (NULL, nothing to free). */
static int alloc_array(double **out, size_t count)
{
    *out = NULL;
    if (count == 0)
        return 0;
    *out = calloc(count, sizeof **out);
    return *out ? 0 : -1;
}

static int scene_alloc(tfs_scene *s, size_t n, size_t m)
{
    memset(s, 0, sizeof *s);
    if (alloc_array(&s->X, 4 * n) || alloc_array(&s->pts, 6 * n) ||
        alloc_array(&s->L, 8 * m) || alloc_array(&s->segs, 12 * m)) {
        tfs_scene_free(s);
        return -1;
    }
    s->n_points = n;
    s->n_lines = m;
    return 0;
}

static void random_cameras(tfs_scene *s, tfs_rng *r)
{
    int v;
    for (v = 0; v < 3; v++)
        random_camera(r, v, s->P + 12 * v);
}

int tfs_scene_random(tfs_scene *s, size_t n_points, size_t n_lines,
                     uint64_t seed)
{
    tfs_rng r;
    size_t i;
    if (scene_alloc(s, n_points, n_lines))
        return -1;
    tfs_rng_seed(&r, seed);
    random_cameras(s, &r);
    for (i = 0; i < n_points; i++)
        random_point(s, &r, i);
    for (i = 0; i < n_lines; i++)
        random_segment(s, &r, i);
    return 0;
}

/* ---- two houses ---------------------------------------------------------- */

/* Edges of a house as corner index pairs: ground rectangle, vertical
 * corners, eaves and gable bottoms, ridge, the four roof slopes. */
static const int house_edges[HOUSE_EDGES][2] = {
    {0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 5}, {2, 6}, {3, 7}, {4, 5},
    {5, 6}, {6, 7}, {7, 4}, {8, 9}, {4, 8}, {5, 8}, {6, 9}, {7, 9}};

/* Corners of a box w x h x d with a gable roof of height rh, ground at
 * local y = 0 (world y points down), turned by yaw and moved to at. */
static void house_corners(const double at[3], double yaw, const double dim[4],
                          double C[HOUSE_POINTS][3])
{
    double w = dim[0] / 2, h = dim[1], d = dim[2] / 2, rh = dim[3];
    double local[HOUSE_POINTS][3] = {
        {-w, 0, -d}, {w, 0, -d}, {w, 0, d}, {-w, 0, d},
        {-w, -h, -d}, {w, -h, -d}, {w, -h, d}, {-w, -h, d},
        {0, -h - rh, -d}, {0, -h - rh, d}};
    double c = cos(yaw), s = sin(yaw);
    int k;
    for (k = 0; k < HOUSE_POINTS; k++) {
        C[k][0] = at[0] + c * local[k][0] + s * local[k][2];
        C[k][1] = at[1] + local[k][1];
        C[k][2] = at[2] - s * local[k][0] + c * local[k][2];
    }
}

/* House k (0 or 1) with its position and size jittered by the seed. */
static void random_house(tfs_rng *r, int k, double C[HOUSE_POINTS][3])
{
    static const double at[2][3] = {{-0.55, 0.6, 5.0}, {0.6, 0.6, 5.3}};
    static const double yaw[2] = {0.4, -0.3};
    static const double dim[4] = {0.7, 0.6, 0.9, 0.35};
    double a[3], dm[4];
    int i;
    for (i = 0; i < 3; i++)
        a[i] = at[k][i] + tfs_rng_range(r, -0.05, 0.05);
    for (i = 0; i < 4; i++)
        dm[i] = dim[i] * tfs_rng_range(r, 0.95, 1.05);
    house_corners(a, yaw[k] + tfs_rng_range(r, -0.05, 0.05), dm, C);
}

static void store_house(tfs_scene *s, tfs_rng *r, int k,
                        const double C[HOUSE_POINTS][3])
{
    size_t i0 = (size_t)k * HOUSE_POINTS, j0 = (size_t)k * HOUSE_EDGES;
    double xy[6];
    int i;
    for (i = 0; i < HOUSE_POINTS; i++) {
        visible(s->P, C[i], xy);
        memcpy(s->X + 4 * (i0 + i), C[i], 3 * sizeof(double));
        s->X[4 * (i0 + i) + 3] = 1.0;
        memcpy(s->pts + 6 * (i0 + i), xy, sizeof xy);
    }
    for (i = 0; i < HOUSE_EDGES; i++)
        store_segment(s, r, j0 + i, C[house_edges[i][0]],
                      C[house_edges[i][1]]);
}

int tfs_scene_house(tfs_scene *s, uint64_t seed)
{
    double C[HOUSE_POINTS][3];
    tfs_rng r;
    int k;
    if (scene_alloc(s, 2 * HOUSE_POINTS, 2 * HOUSE_EDGES))
        return -1;
    tfs_rng_seed(&r, seed);
    random_cameras(s, &r);
    for (k = 0; k < 2; k++) {
        random_house(&r, k, C);
        store_house(s, &r, k, C);
    }
    return 0;
}

/* ---- noise and cleanup ------------------------------------------------------ */

void tfs_scene_add_noise(tfs_scene *s, double sigma, uint64_t seed)
{
    tfs_rng r;
    size_t i;
    tfs_rng_seed(&r, seed);
    for (i = 0; i < 6 * s->n_points; i++)
        s->pts[i] += sigma * tfs_rng_normal(&r);
    for (i = 0; i < 12 * s->n_lines; i++)
        s->segs[i] += sigma * tfs_rng_normal(&r);
}

void tfs_scene_free(tfs_scene *s)
{
    free(s->X);
    free(s->L);
    free(s->pts);
    free(s->segs);
    memset(s, 0, sizeof *s);
}
