/*
 * six_point_cubic.c - the cubic det F = 0 on the pencil of dual
 * fundamental matrices (Hartley & Zisserman, 2nd ed., Section 20.2.4).
 *
 * The pencil is parametrised by an angle, F(t) = cos t F1 + sin t F2, so a
 * solution "at infinity" (F2 alone) is an ordinary root. h(t) =
 * det F(t) is odd under t -> t + pi, hence h(0) and h(pi) have opposite
 * signs: one root is bracketed and found by safeguarded Newton; the other
 * two come from the quadratic left after rotating that root to t = 0,
 * solved in homogeneous form (no division that a tiny leading coefficient
 * could spoil), then polished by Newton on h itself.
 */
#include <math.h>
#include "geom/six_point.h"

#define PI 3.14159265358979323846

/* k += coefficients of (a0 x + b0 y)(a1 x + b1 y)(a2 x + b2 y) in the
 * monomials x^3, x^2 y, x y^2, y^3. */
static void add_triple(double a0, double b0, double a1, double b1,
                       double a2, double b2, double k[4])
{
    k[0] += a0 * a1 * a2;
    k[1] += a0 * a1 * b2 + a0 * b1 * a2 + b0 * a1 * a2;
    k[2] += a0 * b1 * b2 + b0 * a1 * b2 + b0 * b1 * a2;
    k[3] += b0 * b1 * b2;
}

/* det(x A + y B) for zero-diagonal A, B: F01 F12 F20 + F02 F10 F21. */
static void cubic_of(const double A[6], const double B[6], double k[4])
{
    k[0] = k[1] = k[2] = k[3] = 0.0;
    add_triple(A[0], B[0], A[3], B[3], A[4], B[4], k);
    add_triple(A[1], B[1], A[2], B[2], A[5], B[5], k);
}

/* h(t) and h'(t). */
static double eval(const double k[4], double t, double *dh)
{
    double c = cos(t), s = sin(t);
    double hx = 3.0 * k[0] * c * c + 2.0 * k[1] * c * s + k[2] * s * s;
    double hy = k[1] * c * c + 2.0 * k[2] * c * s + 3.0 * k[3] * s * s;
    *dh = -s * hx + c * hy;
    return ((k[0] * c + k[1] * s) * c + k[2] * s * s) * c + k[3] * s * s * s;
}

/* A root in [0, pi]: h(0) = k0 = -h(pi) brackets one. */
static double bracketed_root(const double k[4])
{
    double lo = 0.0, hi = PI, t = 0.5 * PI;
    int pos_lo = k[0] > 0.0;
    if (k[0] == 0.0)
        return 0.0;
    for (int it = 0; it < 200; it++) {
        double dh, h = eval(k, t, &dh), tn;
        if (h == 0.0)
            return t;
        if ((h > 0.0) == pos_lo)
            lo = t;
        else
            hi = t;
        tn = dh != 0.0 ? t - h / dh : lo;
        if (!(tn > lo && tn < hi)) /* Newton left the bracket: bisect */
            tn = 0.5 * (lo + hi);
        if (fabs(tn - t) <= 1e-15 || hi - lo <= 1e-15)
            return tn;
        t = tn;
    }
    return t;
}

/* A few Newton steps, each kept only if it lowers |h|. */
static double polish(const double k[4], double t)
{
    double dh, h = eval(k, t, &dh);
    for (int it = 0; it < 8 && h != 0.0 && dh != 0.0; it++) {
        double tn = t - h / dh, dn, hn = eval(k, tn, &dn);
        if (!(fabs(hn) < fabs(h)))
            break;
        t = tn, h = hn, dh = dn;
    }
    return t;
}

/* Roots of A x^2 + B x y + C y^2 as directions (x, y) in the frame whose
 * x axis is the first root t0; appended to t as angles. */
static int quadratic_roots(const double q[3], double t0, const double k[4],
                           double *t)
{
    double A = q[0], B = q[1], C = q[2], D = B * B - 4.0 * A * C;
    double r, dir[2][2];
    int n = 0;
    if (!(D >= 0.0))
        return 0;
    r = -0.5 * (B + copysign(sqrt(D), B));
    dir[0][0] = r, dir[0][1] = A; /* x / y = r / A */
    dir[1][0] = C, dir[1][1] = r; /* x / y = C / r */
    for (int i = 0; i < 2; i++) {
        double x = dir[i][0], y = dir[i][1];
        if (x == 0.0 && y == 0.0)
            continue;
        t[n++] = polish(k, t0 + atan2(y, x));
    }
    return n;
}

int tfti_six_roots(const double F1[6], const double F2[6], double t[3])
{
    double k[4], kr[4], G1[6], G2[6], c, s, big = 0.0;
    int n = 1;
    cubic_of(F1, F2, k);
    for (int i = 0; i < 4; i++)
        big = fmax(big, fabs(k[i]));
    if (!(big > 1e-14)) /* F1, F2 are unit: the whole pencil is singular */
        return 0;
    t[0] = polish(k, bracketed_root(k));
    c = cos(t[0]), s = sin(t[0]);
    for (int i = 0; i < 6; i++) { /* rotate the root to (1, 0) */
        G1[i] = c * F1[i] + s * F2[i];
        G2[i] = -s * F1[i] + c * F2[i];
    }
    cubic_of(G1, G2, kr); /* kr[0] = h(t0) ~ 0: h = y (kr1 x^2 + ...) */
    n += quadratic_roots(kr + 1, t[0], k, t + 1);
    return n;
}
