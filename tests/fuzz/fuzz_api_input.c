/* fuzz_api_input.c - fuzz_api's input calls: all or nothing, exact
 * status codes for non-finite and zero-length input, results discarded on
 * success (include/trifocal.h, "input"). */
#include <math.h>
#include <stdlib.h>
#include "fuzz_api.h"

typedef struct before {
    size_t n, m;
    long refused;
} before;

static before snapshot(const fz_ctx *c)
{
    before b;
    FZ_REQUIRE(tft_point_count(c->p, &b.n) == TFT_OK);
    FZ_REQUIRE(tft_line_count(c->p, &b.m) == TFT_OK);
    b.refused = c->a.refused;
    return b;
}

/* Counts grew by (dn, dm) on success and not at all on failure. */
static void after_input(fz_ctx *c, const before *b, int rc, size_t dn,
                        size_t dm)
{
    size_t n, m;
    fz_check_call(c->p, rc);
    FZ_REQUIRE(rc != TFT_ERR_NOMEM || c->a.refused > b->refused);
    FZ_REQUIRE(tft_point_count(c->p, &n) == TFT_OK);
    FZ_REQUIRE(tft_line_count(c->p, &m) == TFT_OK);
    if (rc == TFT_OK) {
        FZ_REQUIRE(n == b->n + dn && m == b->m + dm);
        if (dn + dm > 0) /* text without records adds nothing */
            c->st.solved = c->st.refined = c->st.has_linear = FZ_NO;
    } else {
        FZ_REQUIRE(n == b->n && m == b->m);
    }
}

/* Every value within the library's coordinate range (+-1e100, finite). */
static int in_range(const double *x, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!(fabs(x[i]) <= 1e100))
            return 0;
    return 1;
}

/* The code of the first of k rows of width values that is not finite
 * (NONFINITE) or out of range (OUT_OF_RANGE); TFT_OK if none is. */
static int first_bad_row(const double *x, size_t k, size_t width)
{
    for (size_t i = 0; i < k; i++) {
        if (!fz_all_finite(x + width * i, width))
            return TFT_ERR_NONFINITE;
        if (!in_range(x + width * i, width))
            return TFT_ERR_OUT_OF_RANGE;
    }
    return TFT_OK;
}

static void op_points(fz_ctx *c, int one)
{
    double xy[6 * FZ_MAX_FEATURES];
    size_t k = one ? 1 : fz_count(&c->s, FZ_MAX_FEATURES);
    before b = snapshot(c);
    fz_fill(&c->s, xy, 6 * k);
    int rc = one ? tft_add_point(c->p, xy) : tft_add_points(c->p, xy, k);
    after_input(c, &b, rc, k, 0);
    if (k == 0) /* an empty array adds nothing */
        FZ_REQUIRE(rc == TFT_OK);
    else if (first_bad_row(xy, k, 6) != TFT_OK)
        FZ_REQUIRE(rc == first_bad_row(xy, k, 6));
    else
        FZ_REQUIRE(rc == TFT_OK || rc == TFT_ERR_NOMEM);
}

/* Some segment has two identical endpoints in some view. */
static int has_point_segment(const double *seg, size_t k)
{
    for (size_t i = 0; i < 3 * k; i++)
        if (seg[4 * i] == seg[4 * i + 2] && seg[4 * i + 1] == seg[4 * i + 3])
            return 1;
    return 0;
}

static void op_lines(fz_ctx *c, int one)
{
    double seg[12 * FZ_MAX_FEATURES];
    size_t k = one ? 1 : fz_count(&c->s, FZ_MAX_FEATURES);
    before b = snapshot(c);
    fz_fill(&c->s, seg, 12 * k);
    int rc = one ? tft_add_line(c->p, seg) : tft_add_lines(c->p, seg, k);
    int finite = fz_all_finite(seg, 12 * k);
    after_input(c, &b, rc, 0, k);
    if (k == 0) /* an empty array adds nothing */
        FZ_REQUIRE(rc == TFT_OK);
    else if (!finite || !in_range(seg, 12 * k)) /* the first bad line's */
        FZ_REQUIRE(rc == TFT_ERR_NONFINITE || rc == TFT_ERR_OUT_OF_RANGE ||
                   rc == TFT_ERR_ZERO_LENGTH);
    else if (has_point_segment(seg, k))
        FZ_REQUIRE(rc == TFT_ERR_ZERO_LENGTH);
    else
        FZ_REQUIRE(rc == TFT_OK || rc == TFT_ERR_NOMEM ||
                   rc == TFT_ERR_ZERO_LENGTH);
}

static void op_line_points(fz_ctx *c)
{
    double buf[3 * 2 * FZ_MAX_LINE_POINTS]; /* the views end to end */
    size_t n[3], used = 0;
    before b = snapshot(c);
    for (int v = 0; v < 3; v++) {
        n[v] = fz_count(&c->s, FZ_MAX_LINE_POINTS);
        fz_fill(&c->s, buf + used, 2 * n[v]);
        used += 2 * n[v];
    }
    int rc = tft_add_line_points(c->p, buf, n);
    after_input(c, &b, rc, 0, 1);
    FZ_REQUIRE(rc == TFT_OK || rc == TFT_ERR_INVALID_ARGUMENT ||
               rc == TFT_ERR_NONFINITE || rc == TFT_ERR_ZERO_LENGTH ||
               rc == TFT_ERR_OUT_OF_RANGE || rc == TFT_ERR_NOMEM);
    if (n[0] < 2)
        FZ_REQUIRE(rc == TFT_ERR_INVALID_ARGUMENT);
}

/* Up to 255 raw bytes as correspondence text. */
static void op_text(fz_ctx *c)
{
    size_t len = fz_count(&c->s, 255), np, nl, line = 12345;
    const char *text = (const char *)c->s.data + c->s.at;
    before b = snapshot(c);
    if (len > c->s.size - c->s.at)
        len = c->s.size - c->s.at;
    c->s.at += len;
    fz_count_records(text, len, &np, &nl);
    int rc = tft_add_text(c->p, text, len, &line);
    after_input(c, &b, rc, np, nl);
    FZ_REQUIRE(rc == TFT_OK || rc == TFT_ERR_PARSE ||
               rc == TFT_ERR_NONFINITE || rc == TFT_ERR_ZERO_LENGTH ||
               rc == TFT_ERR_OUT_OF_RANGE || rc == TFT_ERR_NOMEM);
    if (rc == TFT_OK)
        FZ_REQUIRE(line == 0);
    else if (rc != TFT_ERR_NOMEM)
        FZ_REQUIRE(line >= 1 && line <= fz_count_lines(text, len));
    if (rc != TFT_OK) /* a failure may still have dropped the results */
        c->st.solved = c->st.refined = c->st.has_linear = FZ_UNKNOWN;
}

void fz_op_input(fz_ctx *c, unsigned op)
{
    switch (op % FZ_INPUT_OPS) {
    case 0: op_points(c, 1); break;
    case 1: op_points(c, 0); break;
    case 2: op_lines(c, 1); break;
    case 3: op_lines(c, 0); break;
    case 4: op_line_points(c); break;
    default: op_text(c); break;
    }
}
