/* fuzz_check.c - the header's promises about status codes, messages and
 * results, checked after every call the fuzzers make. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fuzz_common.h"

#define FZ_UNIT_TOL 1e-9

void fz_fail(const char *file, int line, const char *what)
{
    fprintf(stderr, "fuzz: contract broken at %s:%d: %s\n", file, line, what);
    __builtin_trap();
}

void fz_check_call(const tft_problem *p, int rc)
{
    const char *msg = tft_errmsg(p);
    /* a code the library knows (its text is not the unknown code's) */
    FZ_REQUIRE(rc >= TFT_OK);
    FZ_REQUIRE(strcmp(tft_strerror(rc), tft_strerror(-1)) != 0);
    FZ_REQUIRE(msg != NULL);
    FZ_REQUIRE(memchr(msg, '\0', 4096) != NULL);
}

void fz_cap_iterations(tft_problem *p)
{
    static const struct { int key; double cap; } caps[] = {
        {TFT_OPT_MAX_ITERATIONS, FZ_MAX_LM_ITERATIONS},
        {TFT_OPT_TRIANGULATION_ITERATIONS, FZ_MAX_TRI_ITERATIONS},
        {TFT_OPT_LINE_REWEIGHT, FZ_MAX_LINE_REWEIGHT},
    };
    for (size_t i = 0; i < sizeof caps / sizeof caps[0]; i++) {
        double v = 0.0;
        FZ_REQUIRE(tft_get_option(p, caps[i].key, &v) == TFT_OK);
        if (v > caps[i].cap)
            FZ_REQUIRE(tft_set_option(p, caps[i].key, caps[i].cap) == TFT_OK);
    }
}

int fz_all_finite(const double *x, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i]))
            return 0;
    return 1;
}

static double norm(const double *x, size_t n)
{
    double s = 0.0;
    for (size_t i = 0; i < n; i++)
        s += x[i] * x[i];
    return sqrt(s);
}

int fz_is_unit(const double *x, size_t n)
{
    return fz_all_finite(x, n) && fabs(norm(x, n) - 1.0) <= FZ_UNIT_TOL;
}

/* Unit norm and the entry of largest magnitude positive (DESIGN.md); of
 * two entries equal up to rounding either may be the positive one. */
int fz_is_unit_sign(const double *x, size_t n)
{
    double big = 0.0, pos = 0.0;
    for (size_t i = 0; i < n; i++) {
        big = fmax(big, fabs(x[i]));
        pos = fmax(pos, x[i]);
    }
    return fz_is_unit(x, n) && pos >= big * (1.0 - 1e-12);
}

/* Third coordinate 1, or unit norm for an epipole at infinity. */
int fz_is_epipole(const double e[3])
{
    return fz_all_finite(e, 3) &&
           (fabs(e[2] - 1.0) <= 1e-12 || fz_is_unit(e, 3));
}

int fz_is_rms(double r) { return !isnan(r) && r >= 0.0; }

typedef struct bufs {
    size_t n, m;
    double *xyz, *X, *seg, *segh, *pres, *lres;
    unsigned char *finite;
} bufs;

static void bufs_alloc(bufs *b, const tft_problem *p)
{
    FZ_REQUIRE(tft_point_count(p, &b->n) == TFT_OK);
    FZ_REQUIRE(tft_line_count(p, &b->m) == TFT_OK);
    b->xyz = malloc((3 * b->n + 1) * sizeof(double));
    b->X = malloc((4 * b->n + 1) * sizeof(double));
    b->pres = malloc((b->n + 1) * sizeof(double));
    b->finite = malloc(b->n + 1);
    b->seg = malloc((6 * b->m + 1) * sizeof(double));
    b->segh = malloc((8 * b->m + 1) * sizeof(double));
    b->lres = malloc((b->m + 1) * sizeof(double));
    FZ_REQUIRE(b->xyz && b->X && b->pres && b->finite && b->seg && b->segh &&
               b->lres);
}

static void bufs_free(bufs *b)
{
    free(b->xyz);
    free(b->X);
    free(b->pres);
    free(b->finite);
    free(b->seg);
    free(b->segh);
    free(b->lres);
}

/* A NULL output of zero length is accepted (OK, or NOT_SOLVED before a
 * solve); of nonzero length it is INVALID_ARGUMENT. */
static int null_ok(int rc, size_t len)
{
    return len ? rc == TFT_ERR_INVALID_ARGUMENT
               : rc == TFT_OK || rc == TFT_ERR_NOT_SOLVED;
}

/* Missing output pointers are INVALID_ARGUMENT whatever the state. */
static void check_null_outputs(const tft_problem *p)
{
    double a[27], b[27];
    size_t n = 0, m = 0;
    FZ_REQUIRE(tft_point_count(p, &n) == TFT_OK &&
               tft_line_count(p, &m) == TFT_OK);
    FZ_REQUIRE(tft_get_tensor(p, NULL) == TFT_ERR_INVALID_ARGUMENT);
    FZ_REQUIRE(tft_get_cameras(p, NULL) == TFT_ERR_INVALID_ARGUMENT);
    FZ_REQUIRE(tft_get_epipoles(p, a, NULL) == TFT_ERR_INVALID_ARGUMENT ||
               tft_get_epipoles(p, a, NULL) == TFT_ERR_NOT_SOLVED);
    FZ_REQUIRE(tft_get_fundamental(p, NULL, b) == TFT_ERR_INVALID_ARGUMENT);
    FZ_REQUIRE(null_ok(tft_get_points(p, NULL, NULL), n));
    FZ_REQUIRE(null_ok(tft_get_lines_h(p, NULL), m));
    FZ_REQUIRE(null_ok(tft_get_feature_residuals(p, NULL, NULL), n + m));
    FZ_REQUIRE(tft_get_refine_count(p, TFT_INFO_ITERATIONS, NULL) ==
               TFT_ERR_INVALID_ARGUMENT);
    FZ_REQUIRE(tft_point_count(p, NULL) == TFT_ERR_INVALID_ARGUMENT);
}

/* Every getter agrees: no results. */
static void check_unsolved(const tft_problem *p, bufs *b)
{
    double a[36], c[27], r1, r2;
    const int nsol = TFT_ERR_NOT_SOLVED;
    FZ_REQUIRE(tft_get_tensor_linear(p, c) == nsol);
    FZ_REQUIRE(tft_get_singular_values(p, c) == nsol);
    FZ_REQUIRE(tft_get_cameras(p, a) == nsol);
    FZ_REQUIRE(tft_get_epipoles(p, a, c) == nsol);
    FZ_REQUIRE(tft_get_fundamental(p, a, c) == nsol);
    FZ_REQUIRE(tft_get_points(p, b->xyz, b->finite) == nsol);
    FZ_REQUIRE(tft_get_points_h(p, b->X) == nsol);
    FZ_REQUIRE(tft_get_lines(p, b->seg) == nsol);
    FZ_REQUIRE(tft_get_lines_h(p, b->segh) == nsol);
    FZ_REQUIRE(tft_get_residuals(p, TFT_RESIDUALS_LINEAR, &r1, &r2) == nsol);
    FZ_REQUIRE(tft_get_residuals(p, TFT_RESIDUALS_REFINED, &r1, &r2) == nsol);
    FZ_REQUIRE(tft_get_feature_residuals(p, b->pres, b->lres) == nsol);
    FZ_REQUIRE(tft_get_refine_info(p, TFT_INFO_FINAL_COST, &r1) == nsol);
}

/* Cameras P1 = [I | 0], unit P2 and P3, whose tensor is T. */
static void check_cameras(const tft_problem *p, const double T[27])
{
    double P[36], Tc[27];
    static const double I0[12] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
    FZ_REQUIRE(tft_get_cameras(p, P) == TFT_OK);
    FZ_REQUIRE(memcmp(P, I0, sizeof I0) == 0);
    FZ_REQUIRE(fz_is_unit(P + 12, 12) && fz_is_unit(P + 24, 12));
    FZ_REQUIRE(tft_tensor_from_cameras(P, P + 12, P + 24, Tc) == TFT_OK);
    for (int i = 0; i < 27; i++)
        FZ_REQUIRE(fabs(Tc[i] - T[i]) <= 1e-6);
}

static void check_geometry(const tft_problem *p, const fz_state *st)
{
    double T[27], Tl[27], sv[27], e21[3], e31[3], F21[9], F31[9];
    FZ_REQUIRE(tft_get_tensor(p, T) == TFT_OK && fz_is_unit_sign(T, 27));
    FZ_REQUIRE(tft_get_tensor_linear(p, Tl) == TFT_OK);
    FZ_REQUIRE(fz_all_finite(Tl, 27));
    if (st->has_linear == FZ_YES)
        FZ_REQUIRE(fz_is_unit_sign(Tl, 27));
    FZ_REQUIRE(tft_get_singular_values(p, sv) == TFT_OK);
    FZ_REQUIRE(fz_all_finite(sv, 27));
    for (int i = 0; i < 27; i++)
        FZ_REQUIRE(sv[i] >= 0.0 && (i == 0 || sv[i] <= sv[i - 1]));
    check_cameras(p, T);
    FZ_REQUIRE(tft_get_epipoles(p, e21, e31) == TFT_OK);
    FZ_REQUIRE(fz_is_epipole(e21) && fz_is_epipole(e31));
    FZ_REQUIRE(tft_get_fundamental(p, F21, F31) == TFT_OK);
    FZ_REQUIRE(fz_is_unit_sign(F21, 9) && fz_is_unit_sign(F31, 9));
}

static void check_structure(const tft_problem *p, bufs *b)
{
    FZ_REQUIRE(tft_get_points(p, b->xyz, b->finite) == TFT_OK);
    FZ_REQUIRE(fz_all_finite(b->xyz, 3 * b->n));
    for (size_t i = 0; i < b->n; i++)
        FZ_REQUIRE(b->finite[i] == 1 || b->finite[i] == 0);
    FZ_REQUIRE(tft_get_points(p, b->xyz, NULL) == TFT_OK);
    FZ_REQUIRE(tft_get_points_h(p, b->X) == TFT_OK);
    for (size_t i = 0; i < b->n; i++)
        FZ_REQUIRE(fz_is_unit(b->X + 4 * i, 4) && b->X[4 * i + 3] >= 0.0);
    FZ_REQUIRE(tft_get_lines(p, b->seg) == TFT_OK);
    FZ_REQUIRE(fz_all_finite(b->seg, 6 * b->m));
    FZ_REQUIRE(tft_get_lines_h(p, b->segh) == TFT_OK);
    for (size_t i = 0; i < 2 * b->m; i++)
        FZ_REQUIRE(fz_is_unit(b->segh + 4 * i, 4));
}

/* RMS figures; points_rms^2 is the mean of the per-point RMS^2 (over the
 * inliers after a robust solve). */
static void check_residuals(const tft_problem *p, bufs *b, int refined)
{
    double pr, lr, rp, rl, s = 0.0;
    size_t used = 0;
    unsigned char *mask = malloc(b->n + b->m + 1);
    FZ_REQUIRE(mask != NULL);
    int robust = tft_get_inliers(p, mask) == TFT_OK;
    int kind = refined ? TFT_RESIDUALS_REFINED : TFT_RESIDUALS_LINEAR;
    FZ_REQUIRE(tft_get_residuals(p, TFT_RESIDUALS_LINEAR, &pr, &lr) == TFT_OK);
    FZ_REQUIRE(fz_is_rms(pr) && fz_is_rms(lr));
    FZ_REQUIRE((b->n || pr == 0.0) && (b->m || lr == 0.0));
    FZ_REQUIRE(tft_get_residuals(p, 7, &pr, &lr) == TFT_ERR_INVALID_ARGUMENT);
    FZ_REQUIRE(tft_get_residuals(p, kind, &rp, &rl) == TFT_OK);
    FZ_REQUIRE(fz_is_rms(rp) && fz_is_rms(rl));
    FZ_REQUIRE(tft_get_feature_residuals(p, b->pres, b->lres) == TFT_OK);
    FZ_REQUIRE(tft_get_feature_residuals(p, b->pres, NULL) == TFT_OK);
    FZ_REQUIRE(tft_get_feature_residuals(p, NULL, b->lres) == TFT_OK);
    for (size_t i = 0; i < b->n; i++) {
        FZ_REQUIRE(fz_is_rms(b->pres[i]));
        if (!robust || mask[i]) {
            s += b->pres[i] * b->pres[i];
            used++;
        }
    }
    for (size_t i = 0; i < b->m; i++)
        FZ_REQUIRE(fz_is_rms(b->lres[i]));
    if (used && isfinite(s) && isfinite(rp))
        FZ_REQUIRE(fabs(sqrt(s / (double)used) - rp) <= 1e-6 * (rp + 1e-300));
    free(mask);
}

static void check_refine_info(const tft_problem *p)
{
    int it, ok, bad, term, fe, je;
    double c0, c1, x;
    FZ_REQUIRE(tft_get_refine_count(p, TFT_INFO_ITERATIONS, &it) == TFT_OK);
    FZ_REQUIRE(tft_get_refine_count(p, TFT_INFO_SUCCESSFUL_STEPS, &ok) == 0);
    FZ_REQUIRE(tft_get_refine_count(p, TFT_INFO_UNSUCCESSFUL_STEPS, &bad) ==
               TFT_OK);
    FZ_REQUIRE(tft_get_refine_info(p, TFT_INFO_INITIAL_COST, &c0) == TFT_OK);
    FZ_REQUIRE(tft_get_refine_info(p, TFT_INFO_FINAL_COST, &c1) == TFT_OK);
    FZ_REQUIRE(tft_get_refine_count(p, TFT_INFO_TERMINATION, &term) ==
               TFT_OK);
    FZ_REQUIRE(tft_get_refine_count(p, TFT_INFO_COST_EVALUATIONS, &fe) == 0);
    FZ_REQUIRE(tft_get_refine_count(p, TFT_INFO_JACOBIAN_EVALUATIONS, &je) ==
               TFT_OK);
    FZ_REQUIRE(tft_get_refine_count(p, 0, &it) == TFT_ERR_INVALID_ARGUMENT);
    FZ_REQUIRE(tft_get_refine_info(p, TFT_INFO_ITERATIONS, &x) ==
               TFT_ERR_INVALID_ARGUMENT); /* a count, not a cost */
    /* the counts add up every descent: the first and up to four others */
    FZ_REQUIRE(it >= 0 && it <= 5 * FZ_MAX_LM_ITERATIONS && ok >= 0 &&
               bad >= 0 && fe >= 0 && je >= 0);
    FZ_REQUIRE(term == TFT_TERM_CONVERGENCE ||
               term == TFT_TERM_NO_CONVERGENCE || term == TFT_TERM_FAILURE);
    FZ_REQUIRE(fz_is_rms(c0) && fz_is_rms(c1));
    FZ_REQUIRE(!isfinite(c0) || c1 <= c0 * (1.0 + 1e-9)); /* LM descends */
}

/* Diagnostics, when measured, are >= 0 and never NaN; those a solve did
 * not need are measured on the first call, which may meet a refusing
 * allocator (TFT_ERR_NOMEM, documented) but no other failure; a robust
 * solve's figures are sane. */
static void check_diagnostics(const tft_problem *p, const fz_alloc *a)
{
    double v;
    for (int k = TFT_DIAG_NULL_GAP; k <= TFT_DIAG_IMAGE_COLLINEARITY; k++) {
        long refused = a ? a->refused : 0;
        int rc = tft_get_diagnostic(p, k, &v);
        FZ_REQUIRE(rc == TFT_OK || rc == TFT_ERR_NOT_SOLVED ||
                   (rc == TFT_ERR_NOMEM && a && a->refused > refused));
        FZ_REQUIRE(rc != TFT_OK || v >= 0.0);
    }
    FZ_REQUIRE(tft_get_diagnostic(p, 0, &v) == TFT_ERR_INVALID_ARGUMENT ||
               tft_get_diagnostic(p, 0, &v) == TFT_ERR_NOT_SOLVED);
    for (int k = TFT_RINFO_SAMPLES; k <= TFT_RINFO_REQUIRED_SAMPLES; k++) {
        size_t count;
        int rc = k == TFT_RINFO_SCORE ? tft_get_robust_info(p, k, &v)
                                      : tft_get_robust_count(p, k, &count);
        FZ_REQUIRE(rc == TFT_OK || rc == TFT_ERR_NOT_SOLVED);
        FZ_REQUIRE(rc != TFT_OK || k != TFT_RINFO_SCORE || v >= 0.0);
    }
}

void fz_check_results(const tft_problem *p, fz_state *st)
{
    bufs b;
    double T[27], r1, r2;
    int rc = tft_get_tensor(p, T), refined;
    check_null_outputs(p);
    FZ_REQUIRE(rc == TFT_OK || rc == TFT_ERR_NOT_SOLVED);
    if (st->solved != FZ_UNKNOWN)
        FZ_REQUIRE((rc == TFT_OK) == (st->solved == FZ_YES));
    st->solved = rc == TFT_OK ? FZ_YES : FZ_NO; /* resolve an unknown */
    bufs_alloc(&b, p);
    if (rc != TFT_OK) {
        check_unsolved(p, &b);
        st->refined = st->has_linear = FZ_NO;
        bufs_free(&b);
        return;
    }
    rc = tft_get_residuals(p, TFT_RESIDUALS_REFINED, &r1, &r2);
    FZ_REQUIRE(rc == TFT_OK || rc == TFT_ERR_NOT_SOLVED);
    refined = rc == TFT_OK;
    if (st->refined != FZ_UNKNOWN)
        FZ_REQUIRE(refined == (st->refined == FZ_YES));
    st->refined = refined ? FZ_YES : FZ_NO;
    check_geometry(p, st);
    check_structure(p, &b);
    check_residuals(p, &b, refined);
    if (refined)
        check_refine_info(p);
    else
        FZ_REQUIRE(tft_get_refine_info(p, TFT_INFO_FINAL_COST, &r1) ==
                   TFT_ERR_NOT_SOLVED);
    check_diagnostics(p, st->alloc);
    bufs_free(&b);
}
