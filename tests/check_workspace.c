/*
 * check_workspace.c - caller-owned memory: tft_workspace_size bytes suffice
 * for create + any mix of input calls + solve + refine + the diagnostics
 * under every option
 * setting, and give results bit-identical to a heap handle; one byte less
 * than the measured peak fails cleanly with TFT_ERR_NOMEM; bad buffers
 * and arguments are refused; a buffer can be reused after destroy; the
 * TFT_WORK_ROBUST size serves tft_solve_robust.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "suites.h"
#include "tscene.h"
#include "api/handle.h"
#include "mem/arena.h"

/* The grid: the minimum inputs (7 points, 13 lines, 3 + 7, 5 + 3), small,
 * medium and large mixes. */
static const size_t grid[][2] = {{7, 0},   {0, 13},  {3, 7},     {5, 3},
                                 {12, 6},  {60, 25}, {0, 140},   {300, 0},
                                 {1000, 200}};
#define N_GRID (int)(sizeof grid / sizeof grid[0])

/* Option settings (key, value pairs, 0-terminated), explicit so that both
 * equation modes and both epipole methods are covered whatever the
 * defaults; every key is set on both handles. */
#if TS_FULL
static const double opt_sets[][14] = {
    {0},
    {TFT_OPT_EQUATIONS_PER_POINT, 9, TFT_OPT_EPIPOLES, TFT_EPIPOLES_PAPER,
     TFT_OPT_CAMERA_METHOD, TFT_CAMERAS_CLOSED_FORM,
     TFT_OPT_TRIANGULATION_ITERATIONS, 0, 0},
    {TFT_OPT_EQUATIONS_PER_POINT, 4, TFT_OPT_CAMERA_METHOD,
     TFT_CAMERAS_DIRECT, TFT_OPT_LINE_REWEIGHT, 2, TFT_OPT_LOSS,
     TFT_LOSS_HUBER, 0},
    {TFT_OPT_EQUATIONS_PER_POINT, 9, TFT_OPT_EPIPOLES,
     TFT_EPIPOLES_ALGEBRAIC, TFT_OPT_POINT_REWEIGHT, 2,
     TFT_OPT_LINE_REWEIGHT, 1, TFT_OPT_LOSS, TFT_LOSS_CAUCHY, 0},
};
#else /* the minimal core: one camera method, no re-weighting */
static const double opt_sets[][14] = {
    {0},
    {TFT_OPT_EQUATIONS_PER_POINT, 9, TFT_OPT_EPIPOLES, TFT_EPIPOLES_PAPER,
     TFT_OPT_TRIANGULATION_ITERATIONS, 0, 0},
    {TFT_OPT_EQUATIONS_PER_POINT, 4, TFT_OPT_LOSS, TFT_LOSS_HUBER, 0},
    {TFT_OPT_EQUATIONS_PER_POINT, 9, TFT_OPT_EPIPOLES,
     TFT_EPIPOLES_ALGEBRAIC, TFT_OPT_LOSS, TFT_LOSS_CAUCHY, 0},
};
#endif
#define N_OPTS (int)(sizeof opt_sets / sizeof opt_sets[0])

/* Aligned view of a malloc'd block: exactly size usable bytes at buf. */
typedef struct abuf {
    unsigned char *raw, *buf;
    size_t size;
} abuf;

static void abuf_make(abuf *b, size_t size)
{
    b->raw = malloc(size + 32);
    ck_assert_ptr_nonnull(b->raw);
    b->buf = (unsigned char *)(((uintptr_t)b->raw + 15) & ~(uintptr_t)15);
    b->size = size;
}

static size_t ws(size_t n, size_t m, unsigned flags)
{
    size_t bytes = 0;
    ck_assert_int_eq(tft_workspace_size(n, m, flags, &bytes), TFT_OK);
    ck_assert_uint_gt(bytes, 0);
    return bytes;
}

static void set_options(tft_problem *p, int which)
{
    const double *o = opt_sets[which];
    for (; o[0] != 0; o += 2)
        ts_option(p, (int)o[0], o[1]);
}

/* Line j given by 4 points per view on its segments. */
static int add_points_line(tft_problem *p, const double seg[12])
{
    double xy[3][8];
    const double *pts[3];
    const size_t n[3] = {4, 4, 4};
    for (int v = 0; v < 3; v++) {
        for (int k = 0; k < 4; k++) {
            double t = k / 3.0;
            const double *s = seg + 4 * v;
            xy[v][2 * k] = s[0] + t * (s[2] - s[0]);
            xy[v][2 * k + 1] = s[1] + t * (s[3] - s[1]);
        }
        pts[v] = xy[v];
    }
    return ts_add_line_points(p, pts, n);
}

/* Points [i, i + k) and line j (if j < m) as correspondence text, the
 * way tft_add_text takes a file. */
static int add_as_text(tft_problem *p, const tfs_scene *s, size_t i,
                       size_t k, size_t j)
{
    char *text = malloc(64 * 13 * (k + 1) + 1), *w = text;
    int rc;
    ck_assert_ptr_nonnull(text);
    for (size_t q = i; q < i + k; q++) {
        w += sprintf(w, "p");
        for (int c = 0; c < 6; c++)
            w += sprintf(w, " %.17g", s->pts[6 * q + c]);
        w += sprintf(w, "\n");
    }
    if (j < s->n_lines) {
        w += sprintf(w, "l");
        for (int c = 0; c < 12; c++)
            w += sprintf(w, " %.17g", s->segs[12 * j + c]);
        w += sprintf(w, "\n");
    }
    rc = tft_add_text(p, text, (size_t)(w - text), NULL);
    free(text);
    return rc;
}

/* What add_as_text adds, by arrays. */
static int add_as_arrays(tft_problem *p, const tfs_scene *s, size_t i,
                         size_t k, size_t j)
{
    int rc = tft_add_points(p, s->pts + 6 * i, k);
    if (!rc && j < s->n_lines)
        rc = tft_add_line(p, s->segs + 12 * j);
    return rc;
}

/* Every kind of input call, interleaved: a bulk third of the points, a
 * text of up to 20 more and one line, then single points and lines
 * alternately, lines 1 and 2 by points, the rest of the lines in bulk.
 * Returns the first failure. */
static int add_mixed(tft_problem *p, const tfs_scene *s)
{
    size_t n = s->n_points, m = s->n_lines, i = n / 3, j = 0;
    size_t k = n - i < 20 ? n - i : 20;
    int rc = i ? tft_add_points(p, s->pts, i) : TFT_OK;
    if (!rc && (k || m > 3)) { /* no text in the minimal core */
        rc = TS_FULL ? add_as_text(p, s, i, k, m > 3 ? m - 1 : m)
                     : add_as_arrays(p, s, i, k, m > 3 ? m - 1 : m);
        i += k;
        m -= m > 3;
    }
    while (!rc && (i < n || j < m / 2)) {
        if (i < n)
            rc = tft_add_point(p, s->pts + 6 * i++);
        if (!rc && j < m / 2)
            rc = (j == 1 || j == 2) && TS_FULL
                     ? add_points_line(p, s->segs + 12 * j)
                     : tft_add_line(p, s->segs + 12 * j);
        j += j < m / 2;
    }
    if (!rc && j < m)
        rc = tft_add_lines(p, s->segs + 12 * j, m - j);
    return rc;
}

/* Codes of the three steps and every result, for comparisons. */
typedef struct outcome {
    int rc[3]; /* input, solve, refine */
    double T_solve[27]; /* the tensor before refine */
    double *v;
    size_t nv;
} outcome;

/* Everything returned, the covariances of a refinement included (they
 * allocate nothing: the handle holds their blocks). */
static void collect(tft_problem *p, size_t n, size_t m, outcome *o)
{
    double *v;
    o->nv = 27 + 27 + 36 + 4 * n + 8 * m + n + m + 4 + 729 + 9 + 7;
    o->v = v = calloc(o->nv, sizeof(double));
    ck_assert_ptr_nonnull(v);
    if (o->rc[1] != TFT_OK)
        return;
    ck_assert_int_eq(tft_get_tensor(p, v), TFT_OK);
    ck_assert_int_eq(tft_get_singular_values(p, v + 27), TFT_OK);
    ck_assert_int_eq(tft_get_cameras(p, v + 54), TFT_OK);
    v += 90;
    if (n)
        ck_assert_int_eq(tft_get_points_h(p, v), TFT_OK);
    if (m)
        ck_assert_int_eq(tft_get_lines_h(p, v + 4 * n), TFT_OK);
    v += 4 * n + 8 * m;
    ck_assert_int_eq(tft_get_feature_residuals(p, n ? v : NULL,
                                               m ? v + n : NULL), TFT_OK);
    v += n + m;
    ck_assert_int_eq(tft_get_residuals(p, TFT_RESIDUALS_LINEAR, v, v + 1),
                     TFT_OK);
    if (o->rc[2] == TFT_OK) {
        ck_assert_int_eq(tft_get_refine_info(p, TFT_INFO_FINAL_COST, v + 2),
                         TFT_OK);
        ck_assert_int_eq(tft_get_covariance(p, TFT_COV_TENSOR, 0, v + 4),
                         TS_LEFT_OUT(TFT_OK));
        if (n)
            ck_assert_int_eq(tft_get_covariance(p, TFT_COV_POINT, 0, v + 733),
                             TS_LEFT_OUT(TFT_OK));
    }
    /* On top of the covariance blocks: the bound's worst case. */
    v += 742;
    for (int k = TFT_DIAG_NULL_GAP; k <= TFT_DIAG_IMAGE_COLLINEARITY; k++)
        ck_assert_int_eq(tft_get_diagnostic(p, k, v++),
                         k <= TFT_DIAG_SV_RATIO ? TFT_OK
                                                : TS_LEFT_OUT(TFT_OK));
}

/* Options, mixed input, solve, refine on p; a failed step stops. */
static void run(tft_problem *p, const tfs_scene *s, int opts, outcome *o)
{
    set_options(p, opts);
    o->rc[0] = add_mixed(p, s);
    o->rc[1] = o->rc[0] ? -1 : tft_solve(p);
    memset(o->T_solve, 0, sizeof o->T_solve);
    if (o->rc[1] == TFT_OK)
        ck_assert_int_eq(tft_get_tensor(p, o->T_solve), TFT_OK);
    o->rc[2] = o->rc[1] ? -1 : tft_refine(p);
    collect(p, s->n_points, s->n_lines, o);
}

static void scene_for(tfs_scene *s, int which)
{
    ts_scene(s, grid[which][0], grid[which][1], 900 + (unsigned long)which);
    tfs_scene_add_noise(s, 0.5, 950 + (unsigned long)which);
}

static void heap_run(const tfs_scene *s, int opts, outcome *o)
{
    tft_problem *p = NULL;
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    ck_assert_uint_eq(tfti_arena_peak(&p->ctx.mem), 0); /* not an arena handle */
    run(p, s, opts, o);
    tft_problem_destroy(p);
}

static void check_same(const outcome *a, const outcome *b, const char *what)
{
    for (int k = 0; k < 3; k++)
        ck_assert_msg(a->rc[k] == b->rc[k], "%s: step %d gave %d, heap %d",
                      what, k, a->rc[k], b->rc[k]);
    ck_assert(memcmp(a->T_solve, b->T_solve, sizeof a->T_solve) == 0);
    ck_assert_msg(memcmp(a->v, b->v, a->nv * sizeof(double)) == 0,
                  "%s: results differ from the heap handle's", what);
}

/* Bytes of the blocks an input array of count entries of elem bytes
 * passes through before its final capacity (16, doubling): the bound's
 * allowance for holes left by growth. */
static size_t growth_allowance(size_t count, size_t elem)
{
    size_t sum = 0;
    for (size_t cap = 16; cap < count; cap *= 2)
        sum += tfti_arena_block(cap * elem);
    return sum;
}

/* Input in one call per kind leaves no hole: the bound less its growth
 * allowance must still hold (this keeps every other term honest). */
static void check_bulk(const tfs_scene *s, int opts, size_t bytes)
{
    size_t n = s->n_points, m = s->n_lines, peak;
    size_t tight = bytes - growth_allowance(n, 6 * sizeof(double)) -
                   growth_allowance(m, sizeof(tfti_line));
    abuf b;
    tft_problem *p = NULL;
    abuf_make(&b, bytes);
    ck_assert_int_eq(tft_problem_create_in(b.buf, bytes, &p), TFT_OK);
    set_options(p, opts);
    if (n)
        ck_assert_int_eq(tft_add_points(p, s->pts, n), TFT_OK);
    if (m)
        ck_assert_int_eq(tft_add_lines(p, s->segs, m), TFT_OK);
    if (tft_solve(p) == TFT_OK)
        tft_refine(p);
    peak = tfti_arena_peak(&p->ctx.mem);
    ck_assert_msg(peak <= tight, "bulk peak %zu > bound %zu less growth %zu",
                  peak, bytes, bytes - tight);
    tft_problem_destroy(p);
    free(b.raw);
}

/* Loop index: grid case x option setting. Exactly tft_workspace_size
 * bytes: every step as on the heap, bit for bit; the measured peak fits
 * the bound, and the bound stays within 3x of it. */
START_TEST(test_exact_size_matches_heap)
{
    int which = _i / N_OPTS, opts = _i % N_OPTS;
    size_t n = grid[which][0], m = grid[which][1];
    size_t bytes = ws(n, m, TFT_WORK_REFINE), peak;
    tfs_scene s;
    outcome h, a;
    abuf b;
    tft_problem *p = NULL;
    scene_for(&s, which);
    heap_run(&s, opts, &h);
    if (opts == 0) /* the defaults must work on every case */
        ck_assert_msg(h.rc[1] == TFT_OK && h.rc[2] == TFT_OK,
                      "case %d: %d %d", which, h.rc[1], h.rc[2]);
    abuf_make(&b, bytes);
    ck_assert_int_eq(tft_problem_create_in(b.buf, bytes, &p), TFT_OK);
    ck_assert_ptr_eq(p, b.buf); /* the handle opens the buffer */
    run(p, &s, opts, &a);
    check_same(&a, &h, "exact size");
    peak = tfti_arena_peak(&p->ctx.mem);
    ck_assert_uint_le(peak, bytes);
    ck_assert_msg(bytes < 3 * peak, "bound %zu vs peak %zu", bytes, peak);
    check_bulk(&s, opts, bytes);
    printf("workspace: %zu points %zu lines, options %d: bound %zu B, "
           "peak %zu B (x%.3f)\n", n, m, opts, bytes, peak,
           (double)bytes / (double)peak);
    fflush(stdout);
    tft_problem_destroy(p);
    free(b.raw);
    free(a.v);
    free(h.v);
    tfs_scene_free(&s);
}
END_TEST

/* The run in a buffer of size bytes: each step succeeds as on the heap or
 * fails with NOMEM, freeing what it took; returns the failed step or -1. */
static int short_run(const tfs_scene *s, int opts, size_t size,
                     const outcome *h)
{
    abuf b;
    tft_problem *p = NULL;
    double T[27];
    size_t live, np = 0;
    int failed = -1, rc;
    abuf_make(&b, size);
    ck_assert_int_eq(tft_problem_create_in(b.buf, size, &p), TFT_OK);
    set_options(p, opts);
    rc = add_mixed(p, s);
    if (rc)
        failed = 0;
    live = tfti_arena_live(&p->ctx.mem);
    if (!rc && (rc = tft_solve(p)) != TFT_OK) {
        failed = 1;
        ck_assert_int_eq(tft_get_tensor(p, T), TFT_ERR_NOT_SOLVED);
    }
    if (!rc) {
        live = tfti_arena_live(&p->ctx.mem);
        if ((rc = tft_refine(p)) != TFT_OK)
            failed = 2;
    }
    if (rc) {
        ck_assert_msg(rc == TFT_ERR_NOMEM, "step %d: %d (%s)", failed, rc,
                      tft_errmsg(p));
        ck_assert_str_ne(tft_errmsg(p), "");
        ck_assert_uint_eq(tfti_arena_live(&p->ctx.mem), live); /* nothing leaked */
        ck_assert_int_eq(tft_point_count(p, &np), TFT_OK); /* usable */
        if (failed == 2) { /* the solution survives a failed refine */
            ck_assert_int_eq(tft_get_tensor(p, T), TFT_OK);
            ck_assert(memcmp(T, h->T_solve, sizeof T) == 0);
        }
    } else {
        ck_assert_int_eq(tft_get_tensor(p, T), TFT_OK);
        ck_assert(memcmp(T, h->v, sizeof T) == 0);
    }
    ck_assert_int_eq(tft_problem_clear(p), TFT_OK);
    ck_assert_uint_eq(tfti_arena_live(&p->ctx.mem), 0);
    tft_problem_destroy(p);
    free(b.raw);
    return failed;
}

static size_t measured_peak(const tfs_scene *s, int opts)
{
    size_t bytes = ws(s->n_points, s->n_lines, TFT_WORK_REFINE), peak;
    abuf b;
    tft_problem *p = NULL;
    outcome o;
    abuf_make(&b, bytes);
    ck_assert_int_eq(tft_problem_create_in(b.buf, bytes, &p), TFT_OK);
    run(p, s, opts, &o);
    peak = tfti_arena_peak(&p->ctx.mem);
    tft_problem_destroy(p);
    free(b.raw);
    free(o.v);
    return peak;
}

/* Loop index: grid case (option setting rotating). The measured peak is
 * exact: that many bytes run everything, one byte less fails with NOMEM
 * at some step, cleanly. */
START_TEST(test_one_byte_short)
{
    int which = _i, opts = _i % N_OPTS;
    tfs_scene s;
    outcome h;
    size_t peak;
    scene_for(&s, which);
    heap_run(&s, opts, &h);
    peak = measured_peak(&s, opts);
    ck_assert_int_eq(short_run(&s, opts, peak, &h), -1);
    ck_assert_int_ne(short_run(&s, opts, peak - 1, &h), -1);
    free(h.v);
    tfs_scene_free(&s);
}
END_TEST

/* Buffers from the bare handle up to the peak, in 97 steps: failures can
 * hit every allocation of every step; each must be clean. */
START_TEST(test_size_sweep)
{
    tfs_scene s;
    outcome h;
    size_t lo = tfti_arena_overhead(sizeof(tft_problem)), peak;
    int fails[3] = {0, 0, 0};
    scene_for(&s, 5); /* refine needs more than solve */
    heap_run(&s, 0, &h);
    peak = measured_peak(&s, 0);
    for (int k = 0; k < 97; k++) {
        int f = short_run(&s, 0, lo + (peak - lo) * (size_t)k / 97, &h);
        ck_assert_int_ge(f, 0);
        fails[f]++;
    }
    ck_assert(fails[0] > 0 && fails[1] > 0 && fails[2] > 0);
    free(h.v);
    tfs_scene_free(&s);
}
END_TEST

START_TEST(test_bad_buffers)
{
    abuf b;
    tft_problem *p = (tft_problem *)&b, *q = NULL;
    size_t over = tfti_arena_overhead(sizeof(tft_problem)), np = 0;
    const double xy[6] = {1, 2, 3, 4, 5, 6};
    abuf_make(&b, over + 4096); /* the handle alone may exceed 4096 */
    ck_assert_int_eq(tft_problem_create_in(NULL, 4096, &p),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_ptr_null(p);
    ck_assert_int_eq(tft_problem_create_in(b.buf, 4096, NULL),
                     TFT_ERR_INVALID_ARGUMENT);
    for (int off = 1; off < 16; off++) {
        p = (tft_problem *)&b;
        ck_assert_int_eq(tft_problem_create_in(b.buf + off, 4000, &p),
                         TFT_ERR_INVALID_ARGUMENT);
        ck_assert_ptr_null(p);
    }
    p = (tft_problem *)&b;
    ck_assert_int_eq(tft_problem_create_in(b.buf, 0, &p), TFT_ERR_NOMEM);
    ck_assert_ptr_null(p);
    ck_assert_int_eq(tft_problem_create_in(b.buf, over - 1, &p),
                     TFT_ERR_NOMEM);
    /* Room for the handle only: it works, every allocation fails. */
    ck_assert_int_eq(tft_problem_create_in(b.buf, over, &q), TFT_OK);
    ck_assert_int_eq(tft_add_point(q, xy), TFT_ERR_NOMEM);
    ck_assert_int_eq(tft_point_count(q, &np), TFT_OK);
    ck_assert_uint_eq(np, 0);
    ck_assert_int_eq(tft_set_option(q, TFT_OPT_LOSS, 1), TFT_OK);
    tft_problem_destroy(q);
    free(b.raw);
}
END_TEST

/* The bound the header documents: 7 points, solve and refine, in 48 KiB,
 * which serves them. */
START_TEST(test_documented_bound)
{
    tfs_scene s;
    abuf b;
    tft_problem *p = NULL;
    ck_assert_uint_le(ws(7, 0, 0), 48 * 1024);
    ck_assert_uint_le(ws(7, 0, TFT_WORK_REFINE), 48 * 1024);
    ts_scene(&s, 7, 0, 77);
    tfs_scene_add_noise(&s, 0.5, 78);
    abuf_make(&b, 48 * 1024);
    ck_assert_int_eq(tft_problem_create_in(b.buf, b.size, &p), TFT_OK);
    ck_assert_int_eq(tft_add_points(p, s.pts, 7), TFT_OK);
    ck_assert_int_eq(tft_solve(p), TFT_OK);
    ck_assert_int_eq(tft_refine(p), TFT_OK);
    tft_problem_destroy(p);
    free(b.raw);
    tfs_scene_free(&s);
}
END_TEST

START_TEST(test_size_arguments)
{
    size_t bytes = 1, prev = 0;
    ck_assert_int_eq(tft_workspace_size(10, 10, 0, NULL),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_workspace_size(10, 10, 4, &bytes),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_uint_eq(bytes, 0);
    bytes = 1;
    ck_assert_int_eq(tft_workspace_size(SIZE_MAX / 8, 0, 0, &bytes),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_uint_eq(bytes, 0);
    ck_assert_int_eq(tft_workspace_size(0, SIZE_MAX / 200, 1, &bytes),
                     TFT_ERR_INVALID_ARGUMENT);
    ck_assert_int_eq(tft_workspace_size(SIZE_MAX / 600, 1, 1, &bytes),
                     TFT_ERR_INVALID_ARGUMENT);
    /* More input or more work never needs less. */
    for (size_t n = 0; n < 300; n += 7) {
        size_t s = ws(n, n / 3, 0), r = ws(n, n / 3, TFT_WORK_REFINE);
        ck_assert_uint_ge(s, prev);
        ck_assert_uint_ge(r, s);
        if (TS_FULL) {
            ck_assert_uint_ge(ws(n, n / 3, TFT_WORK_ROBUST), r);
            ck_assert_uint_ge(ws(n, n / 3, 3), r);
        } else { /* no robust solve in the minimal core */
            size_t b = 1;
            ck_assert_int_eq(tft_workspace_size(n, n / 3, TFT_WORK_ROBUST,
                                                &b), TFT_ERR_UNSUPPORTED);
            ck_assert_uint_eq(b, 0);
        }
        prev = s;
    }
}
END_TEST

/* Destroy, then a new handle in the same buffer: the same results and the
 * same peak; tft_problem_clear brings the arena back to empty. */
START_TEST(test_reuse_buffer)
{
    tfs_scene s;
    outcome o[3];
    size_t bytes, peak[3];
    abuf b;
    tft_problem *p = NULL;
    scene_for(&s, 5);
    bytes = ws(s.n_points, s.n_lines, TFT_WORK_REFINE);
    abuf_make(&b, bytes);
    for (int k = 0; k < 2; k++) {
        ck_assert_int_eq(tft_problem_create_in(b.buf, bytes, &p), TFT_OK);
        run(p, &s, 1, &o[k]);
        ck_assert_int_eq(o[k].rc[2], TFT_OK);
        peak[k] = tfti_arena_peak(&p->ctx.mem);
        tft_problem_destroy(p);
        ck_assert_int_eq(tft_solve(p), TFT_ERR_MISUSE); /* dead, ours */
    }
    check_same(&o[1], &o[0], "second handle");
    ck_assert_uint_eq(peak[1], peak[0]);
    ck_assert_int_eq(tft_problem_create_in(b.buf, bytes, &p), TFT_OK);
    run(p, &s, 1, &o[2]);
    ck_assert_int_eq(tft_problem_clear(p), TFT_OK);
    ck_assert_uint_eq(tfti_arena_live(&p->ctx.mem), 0);
    free(o[2].v);
    run(p, &s, 1, &o[2]); /* clear, then everything again: same layout */
    check_same(&o[2], &o[0], "after clear");
    ck_assert_uint_eq(tfti_arena_peak(&p->ctx.mem), peak[0]);
    tft_problem_destroy(p);
    for (int k = 0; k < 3; k++)
        free(o[k].v);
    free(b.raw);
    tfs_scene_free(&s);
}
END_TEST

/* The arena alone: the slot, 16-byte payloads, growth in place, sliding
 * into a free predecessor, moving, contents kept, exhaustion leaving the
 * block intact, and full coalescing (the whole region allocatable after
 * everything is freed, whatever the order). */
START_TEST(test_arena_blocks)
{
    abuf b;
    size_t region, over = tfti_arena_overhead(sizeof(tft_problem));
    tfti_arena *a;
    unsigned char *x, *y, *z, *w;
    abuf_make(&b, 65536);
    region = b.size - over;
    a = tfti_arena_init(b.buf, b.size, sizeof(tft_problem));
    ck_assert_ptr_nonnull(a);
    ck_assert_ptr_eq(tfti_arena_fn(a, NULL, 0, 8), b.buf); /* the slot */
    x = tfti_arena_fn(a, NULL, 0, 100);
    y = tfti_arena_fn(a, NULL, 0, 200);
    z = tfti_arena_fn(a, NULL, 0, 50);
    ck_assert_ptr_eq(x, b.buf + over + TFTI_ARENA_HDR);
    ck_assert_ptr_eq(y, x + 112 + TFTI_ARENA_HDR); /* 100 -> 112 */
    ck_assert(((uintptr_t)z & 15) == 0);
    ck_assert_ptr_eq(tfti_arena_fn(a, z, 50, 5000), z); /* tail: in place */
    memset(y, 0xab, 200);
    tfti_arena_fn(a, x, 100, 0);
    w = tfti_arena_fn(a, y, 200, 300); /* x's block + y's: slides down */
    ck_assert_ptr_eq(w, x);
    for (int k = 0; k < 200; k++)
        ck_assert_uint_eq(w[k], 0xab);
    y = tfti_arena_fn(a, w, 300, 1000); /* no room around: moves */
    ck_assert_ptr_ne(y, w);
    ck_assert(y > z);
    for (int k = 0; k < 200; k++)
        ck_assert_uint_eq(y[k], 0xab);
    ck_assert_ptr_null(tfti_arena_fn(a, y, 1000, region)); /* too big */
    ck_assert_uint_eq(y[199], 0xab);
    ck_assert_ptr_null(tfti_arena_fn(a, NULL, 0, SIZE_MAX - 8));
    w = tfti_arena_fn(a, NULL, 0, 64); /* first fit: the freed space */
    ck_assert_ptr_eq(w, x);
    tfti_arena_fn(a, z, 5000, 0); /* free neighbours on both sides */
    tfti_arena_fn(a, w, 64, 0);
    tfti_arena_fn(a, y, 1000, 0);
    ck_assert_ptr_null(tfti_arena_fn(a, NULL, 0, region));
    ck_assert_ptr_eq(tfti_arena_fn(a, NULL, 0, region - TFTI_ARENA_HDR), x);
    free(b.raw);
}
END_TEST

/* Robust solve + refine on the handle: codes, tensor, inlier mask and the
 * inliers' tensor covariance. */
static void robust_run(tft_problem *p, const tfs_scene *s, outcome *o)
{
    size_t k = s->n_points + s->n_lines;
    o->nv = 27 + k + 729;
    o->v = calloc(o->nv, sizeof(double));
    ck_assert_ptr_nonnull(o->v);
    o->rc[0] = add_mixed(p, s);
    o->rc[1] = o->rc[0] ? -1 : tft_solve_robust(p, 3.0, 0.99, 17);
    memset(o->T_solve, 0, sizeof o->T_solve);
    if (o->rc[1] == TFT_OK) { /* the mask, before refine ends it */
        unsigned char *mask = malloc(k);
        ck_assert_ptr_nonnull(mask);
        ck_assert_int_eq(tft_get_inliers(p, mask), TFT_OK);
        for (size_t i = 0; i < k; i++)
            o->v[27 + i] = mask[i];
        free(mask);
        ck_assert_int_eq(tft_get_covariance(p, TFT_COV_TENSOR, 0,
                                            o->v + 27 + k), TFT_OK);
    }
    o->rc[2] = o->rc[1] ? -1 : tft_refine(p);
    if (o->rc[1] == TFT_OK)
        ck_assert_int_eq(tft_get_tensor(p, o->v), TFT_OK);
}

/* Loop index: a scene with 20 % outliers. TFT_WORK_ROBUST bytes serve
 * tft_solve_robust and a refine after it, as on the heap. */
START_TEST(test_robust_in_buffer)
{
    static const size_t nm[3][2] = {{20, 6}, {60, 25}, {0, 40}};
    size_t n = nm[_i][0], m = nm[_i][1], bytes = ws(n, m, TFT_WORK_ROBUST);
    tfs_scene s;
    outcome h, a;
    abuf b;
    tft_problem *p = NULL;
    ts_scene(&s, n, m, 970 + (unsigned long)_i);
    tfs_scene_add_noise(&s, 0.5, 980 + (unsigned long)_i);
    for (size_t i = 0; i < n; i += 5)
        s.pts[6 * i + 4] += 40.0;
    for (size_t j = 0; j < m; j += 5)
        s.segs[12 * j + 9] += 40.0;
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    robust_run(p, &s, &h);
    tft_problem_destroy(p);
    ck_assert_int_eq(h.rc[2], TFT_OK);
    abuf_make(&b, bytes);
    ck_assert_int_eq(tft_problem_create_in(b.buf, bytes, &p), TFT_OK);
    robust_run(p, &s, &a);
    check_same(&a, &h, "robust");
    printf("workspace: robust, %zu points %zu lines: bound %zu B, peak %zu B "
           "(x%.3f)\n", n, m, bytes, tfti_arena_peak(&p->ctx.mem),
           (double)bytes / (double)tfti_arena_peak(&p->ctx.mem));
    fflush(stdout);
    tft_problem_destroy(p);
    free(b.raw);
    free(a.v);
    free(h.v);
    tfs_scene_free(&s);
}
END_TEST

/* An allocator that refuses any block over 1 MiB (so that a huge
 * request never reaches malloc, which sanitizers would report) and counts
 * what it refused. */
static void *small_blocks(void *ud, void *ptr, size_t old_size,
                          size_t new_size)
{
    (void)old_size;
    if (new_size == 0) {
        free(ptr);
        return NULL;
    }
    if (new_size > (size_t)1 << 20) {
        ++*(int *)ud;
        return NULL;
    }
    return realloc(ptr, new_size);
}

/* Input reservations near the size_t limit (on 32-bit targets SIZE_MAX /
 * 12 / sizeof(double) points already overflow the bytes of 6 doubles
 * each): TFT_ERR_NOMEM, and the correspondences already there stay. */
START_TEST(test_reserve_overflow)
{
    const size_t huge[] = {SIZE_MAX / 12 / sizeof(double),
                           SIZE_MAX / (6 * sizeof(double)) + 1,
                           SIZE_MAX / sizeof(tfti_line) + 1, SIZE_MAX / 2,
                           SIZE_MAX};
    const double xy[6] = {1, 2, 3, 4, 5, 6};
    const double seg[12] = {0, 0, 1, 1, 0, 0, 2, 1, 0, 0, 1, 3};
    int refused = 0;
    size_t n = 0, m = 0;
    tft_problem *p = NULL;
    ck_assert_int_eq(tft_problem_create_with(small_blocks, &refused, &p),
                     TFT_OK);
    ck_assert_int_eq(tft_add_point(p, xy), TFT_OK);
    ck_assert_int_eq(tft_add_line(p, seg), TFT_OK);
    for (size_t k = 0; k < sizeof huge / sizeof huge[0]; k++) {
        ck_assert_int_eq(tfti_reserve_points(p, huge[k]), TFT_ERR_NOMEM);
        ck_assert_int_eq(tfti_reserve_lines(p, huge[k]), TFT_ERR_NOMEM);
    }
    ck_assert_int_eq(tft_point_count(p, &n), TFT_OK);
    ck_assert_int_eq(tft_line_count(p, &m), TFT_OK);
    ck_assert_uint_eq(n, 1);
    ck_assert_uint_eq(m, 1);
    ck_assert_int_eq(tft_add_point(p, xy), TFT_OK); /* still usable */
    tft_problem_destroy(p);
}
END_TEST

Suite *workspace_suite(void)
{
    Suite *s = suite_create("workspace");
    TCase *tc = tcase_create("caller-owned memory");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_loop_test(tc, test_exact_size_matches_heap, 0,
                        N_GRID * N_OPTS);
    tcase_add_loop_test(tc, test_one_byte_short, 0, N_GRID);
    tcase_add_test(tc, test_size_sweep);
    tcase_add_test(tc, test_bad_buffers);
    tcase_add_test(tc, test_size_arguments);
    tcase_add_test(tc, test_reserve_overflow);
    tcase_add_test(tc, test_documented_bound);
    tcase_add_test(tc, test_reuse_buffer);
    tcase_add_test(tc, test_arena_blocks);
    if (TS_FULL) /* robust estimation */
        tcase_add_loop_test(tc, test_robust_in_buffer, 0, 3);
    suite_add_tcase(s, tc);
    return s;
}
