/*
 * tdegenerate.c - degenerate scenes for the degeneracy tests (see
 * tdegenerate.h). The structure is placed in 3D and re-projected by the
 * scene's cameras; each view sees its own random 50-90 % piece of every
 * 3D segment, as in src/synth/scene.c.
 */
#include <math.h>
#include <string.h>
#include "tdegenerate.h"
#include "tgeom.h"

#define FOCAL (50.0 / 36.0 * 600.0) /* the cameras of src/synth/scene.c */
#define PP 300.0
#define TRIES 10000

static const double centre[3] = {0.0, 0.0, 5.0};

static void set_point(double *X, const double a[3])
{
    X[0] = a[0];
    X[1] = a[1];
    X[2] = a[2];
    X[3] = 1.0;
}

static void unit3(double a[3])
{
    double n = tg_norm(a, 3);
    a[0] /= n;
    a[1] /= n;
    a[2] /= n;
}

/* X = o + s u + t w. */
static void at(const double o[3], const double u[3], double s,
               const double w[3], double t, double X[3])
{
    for (int i = 0; i < 3; i++)
        X[i] = o[i] + s * u[i] + t * w[i];
}

/* Orthonormal u, w spanning the plane through the origin normal to n. */
static void plane_basis(const double n[3], double u[3], double w[3])
{
    const double down[3] = {0.0, 1.0, 0.0}, side[3] = {1.0, 0.0, 0.0};
    double nn[3] = {n[0], n[1], n[2]};
    unit3(nn);
    tg_cross(nn, fabs(nn[1]) < 0.9 ? down : side, u);
    unit3(u);
    tg_cross(nn, u, w);
}

static double dist3(const double *a, const double *b)
{
    double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    return tg_norm(d, 3);
}

/* Shortest image of the segment A-B over the views (pixels). */
static double image_length(const tfs_scene *s, const double *A,
                           const double *B)
{
    double best = HUGE_VAL;
    for (int v = 0; v < 3; v++) {
        double a[2], b[2];
        tg_project(s->P + 12 * v, A, a);
        tg_project(s->P + 12 * v, B, b);
        best = fmin(best, tg_dist2d(a, b));
    }
    return best;
}

/* Segment j from A to B (Euclidean 3-vectors). */
static void set_segment(tfs_scene *s, size_t j, const double A[3],
                        const double B[3])
{
    set_point(s->L + 8 * j, A);
    set_point(s->L + 8 * j + 4, B);
}

/* Every image from the 3D structure and the cameras. */
static void project_all(tfs_scene *s, unsigned long seed)
{
    tfs_rng r;
    tfs_rng_seed(&r, seed ^ 0x5eed5eedu);
    for (size_t i = 0; i < s->n_points; i++)
        for (int v = 0; v < 3; v++)
            tg_project(s->P + 12 * v, s->X + 4 * i, s->pts + 6 * i + 2 * v);
    for (size_t j = 0; j < s->n_lines; j++)
        for (int v = 0; v < 3; v++) {
            const double *A = s->L + 8 * j, *B = A + 4;
            double f = tfs_rng_range(&r, 0.5, 0.9);
            double t0 = tfs_rng_range(&r, 0.0, 1.0 - f), E[4];
            for (int e = 0; e < 2; e++) {
                double t = t0 + e * f;
                for (int c = 0; c < 3; c++)
                    E[c] = A[c] + t * (B[c] - A[c]);
                E[3] = 1.0;
                tg_project(s->P + 12 * v, E, s->segs + 12 * j + 4 * v + 2 * e);
            }
        }
}

/* A random point of the square |s|, |t| <= h of the plane o + s u + t w. */
static void plane_point(tfs_rng *r, const double o[3], const double u[3],
                        const double w[3], double h, double X[3])
{
    at(o, u, tfs_rng_range(r, -h, h), w, tfs_rng_range(r, -h, h), X);
}

/* n points and m segments (from index j0) on the plane o + span(u, w). */
static void fill_plane(tfs_scene *s, tfs_rng *r, const double o[3],
                       const double u[3], const double w[3], size_t j0,
                       size_t m)
{
    for (size_t i = 0; i < s->n_points; i++) {
        double X[3];
        plane_point(r, o, u, w, 1.0, X);
        set_point(s->X + 4 * i, X);
    }
    for (size_t j = j0; j < j0 + m; j++) {
        double A[4] = {0, 0, 0, 1}, B[4] = {0, 0, 0, 1};
        for (int t = 0; t < TRIES; t++) {
            plane_point(r, o, u, w, 1.0, A);
            plane_point(r, o, u, w, 1.0, B);
            if (dist3(A, B) > 0.8 && image_length(s, A, B) > 60.0)
                break;
        }
        set_segment(s, j, A, B);
    }
}

int td_planar(tfs_scene *s, size_t n, size_t m_in, size_t m_off,
              unsigned long seed)
{
    const double normal[3] = {0.3, -0.4, 1.0};
    double u[3], w[3];
    tfs_rng r;
    if (tfs_scene_random(s, n, m_in + m_off, seed))
        return -1;
    tfs_rng_seed(&r, seed);
    plane_basis(normal, u, w);
    fill_plane(s, &r, centre, u, w, 0, m_in);
    project_all(s, seed);
    return 0;
}

int td_image_line(tfs_scene *s, int v, size_t n, size_t m_in, size_t m_off,
                  unsigned long seed)
{
    double C[4], u[3], w[3] = {0.0, 1.0, 0.0}, normal[3];
    tfs_rng r;
    if (tfs_scene_random(s, n, m_in + m_off, seed))
        return -1;
    tfs_rng_seed(&r, seed);
    tg_camera_centre(s->P + 12 * v, C);
    for (int i = 0; i < 3; i++)
        u[i] = centre[i] - C[i] / C[3]; /* the plane holds C and centre */
    tg_cross(u, w, normal);
    plane_basis(normal, u, w);
    fill_plane(s, &r, centre, u, w, 0, m_in);
    project_all(s, seed);
    return 0;
}

/* R = rotation by angle about the unit axis k (Rodrigues). */
static void rotation(const double k[3], double angle, double R[9])
{
    double c = cos(angle), sn = sin(angle), S[9] = {0, -k[2], k[1], k[2],
                                                    0, -k[0], -k[1], k[0], 0};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            R[3 * i + j] = (i == j ? c : 0.0) + (1.0 - c) * k[i] * k[j] +
                           sn * S[3 * i + j];
}

int td_coincident(tfs_scene *s, int a, int b, size_t n, size_t m,
                  unsigned long seed)
{
    const double K[9] = {FOCAL, 0, PP, 0, FOCAL, PP, 0, 0, 1};
    double axis[3] = {0.3, 1.0, -0.2}, R[9], Ki[9], KR[9], H[9];
    if (tfs_scene_random(s, n, m, seed))
        return -1;
    unit3(axis);
    rotation(axis, 0.06, R); /* about 3.4 degrees */
    tg_inv3(K, Ki);
    tg_matmul(K, R, 3, 3, 3, KR);
    tg_matmul(KR, Ki, 3, 3, 3, H); /* P_b = K R K^-1 P_a: a's centre */
    tg_matmul(H, s->P + 12 * a, 3, 3, 4, s->P + 12 * b);
    project_all(s, seed);
    return 0;
}

int td_concurrent(tfs_scene *s, size_t n, size_t m, unsigned long seed)
{
    double X0[3] = {0.1, -0.2, 5.2};
    tfs_rng r;
    if (tfs_scene_random(s, n, m, seed))
        return -1;
    tfs_rng_seed(&r, seed);
    for (size_t j = 0; j < m; j++) {
        double A[4] = {0, 0, 0, 1}, B[4] = {0, 0, 0, 1}, d[3];
        for (int t = 0; t < TRIES; t++) {
            for (int i = 0; i < 3; i++)
                d[i] = tfs_rng_normal(&r);
            unit3(d);
            at(X0, d, tfs_rng_range(&r, -1.0, -0.3), d, 0.0, A);
            at(X0, d, tfs_rng_range(&r, 0.3, 1.0), d, 0.0, B);
            if (image_length(s, A, B) > 60.0)
                break;
        }
        set_segment(s, j, A, B);
    }
    project_all(s, seed);
    return 0;
}

int td_on_line(tfs_scene *s, size_t n, size_t m, unsigned long seed)
{
    const double A0[3] = {-0.9, 0.5, 4.4}, B0[3] = {0.8, -0.4, 5.7};
    double d[3];
    tfs_rng r;
    if (tfs_scene_random(s, n, m, seed))
        return -1;
    tfs_rng_seed(&r, seed);
    for (int i = 0; i < 3; i++)
        d[i] = B0[i] - A0[i];
    for (size_t i = 0; i < n; i++) {
        double X[3];
        at(A0, d, tfs_rng_range(&r, 0.0, 1.0), d, 0.0, X);
        set_point(s->X + 4 * i, X);
    }
    for (size_t j = 0; j < m; j++) {
        double t0 = tfs_rng_range(&r, 0.0, 0.6), A[3], B[3];
        at(A0, d, t0, d, 0.0, A);
        at(A0, d, t0 + tfs_rng_range(&r, 0.3, 0.4), d, 0.0, B);
        set_segment(s, j, A, B);
    }
    project_all(s, seed);
    return 0;
}

int td_duplicates(tfs_scene *s, size_t n, size_t n_distinct, size_t m,
                  size_t m_distinct, unsigned long seed)
{
    if (tfs_scene_random(s, n, m, seed))
        return -1;
    for (size_t i = n_distinct; i < n && n_distinct; i++)
        memcpy(s->X + 4 * i, s->X + 4 * (i % n_distinct), 4 * sizeof(double));
    for (size_t j = m_distinct; j < m && m_distinct; j++)
        memcpy(s->L + 8 * j, s->L + 8 * (j % m_distinct), 8 * sizeof(double));
    project_all(s, seed);
    return 0;
}
