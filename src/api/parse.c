/*
 * parse.c - correspondence text (DESIGN.md): "p" + 6 numbers or "l" + 12
 * numbers per line, '#' comments. Parsed from memory (no I/O): the whole
 * text is checked before anything is added.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "internal.h"

typedef struct cursor {
    const char *s, *end;
    size_t line;
} cursor;

static int is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/* Next token on the current line; 0 at end of line/comment. */
static size_t next_token(cursor *c, const char **tok)
{
    while (c->s < c->end && is_space(*c->s))
        c->s++;
    if (c->s >= c->end || *c->s == '\n' || *c->s == '#')
        return 0;
    *tok = c->s;
    while (c->s < c->end && !is_space(*c->s) && *c->s != '\n' &&
           *c->s != '#')
        c->s++;
    return (size_t)(c->s - *tok);
}

static void skip_line(cursor *c)
{
    while (c->s < c->end && *c->s != '\n')
        c->s++;
    if (c->s < c->end)
        c->s++;
    c->line++;
}

static int parse_number(const char *tok, size_t len, double *out)
{
    char buf[64];
    char *endp = NULL;
    if (len >= sizeof buf)
        return 0;
    memcpy(buf, tok, len);
    buf[len] = '\0';
    *out = strtod(buf, &endp);
    return endp == buf + len;
}

/* Parse one record's numbers; returns a status, fills vals[0..count). */
static int parse_values(cursor *c, double *vals, int count)
{
    const char *tok = NULL;
    size_t len;
    for (int i = 0; i < count; i++) {
        if (!(len = next_token(c, &tok)) || !parse_number(tok, len, &vals[i]))
            return TFT_ERR_PARSE;
    }
    if (next_token(c, &tok))
        return TFT_ERR_PARSE; /* trailing token */
    return tfti_all_finite(vals, (size_t)count) ? TFT_OK : TFT_ERR_NONFINITE;
}

/* The rule of tft_add_lines (input.c), so that every segment it would
 * reject is reported here with its line number. */
static int short_segment(const double s[4])
{
    double d = hypot(s[2] - s[0], s[3] - s[1]);
    double mag = fabs(s[0]) + fabs(s[1]) + fabs(s[2]) + fabs(s[3]);
    return !(d > 1e-13 * mag);
}

typedef struct records {
    double *pts, *segs;
    size_t np, nl, cap_p, cap_l;
} records;

/* One pass: count (r->pts == NULL) or fill. kind: 'p' or 'l' per record. */
static int scan(tft_problem *p, const char *text, size_t len, records *r,
                size_t *err_line)
{
    cursor c = {text, text + len, 1};
    r->np = r->nl = 0;
    while (c.s < c.end) {
        const char *tok = NULL;
        size_t tl = next_token(&c, &tok);
        double vals[12];
        int rc = TFT_OK, isp = tl == 1 && tok[0] == 'p';
        if (tl == 0) {
            skip_line(&c);
            continue;
        }
        if (!isp && !(tl == 1 && tok[0] == 'l'))
            rc = TFT_ERR_PARSE;
        else
            rc = parse_values(&c, vals, isp ? 6 : 12);
        if (rc == TFT_OK && !isp)
            for (int v = 0; v < 3; v++)
                if (short_segment(vals + 4 * v))
                    rc = TFT_ERR_ZERO_LENGTH;
        if (rc != TFT_OK) {
            if (err_line)
                *err_line = c.line;
            return tfti_fail(p, rc,
                             rc == TFT_ERR_PARSE
                                 ? "expected 'p' + 6 numbers or 'l' + 12"
                                 : "bad value");
        }
        if (isp && r->pts)
            memcpy(r->pts + 6 * r->np, vals, 6 * sizeof(double));
        if (!isp && r->segs)
            memcpy(r->segs + 12 * r->nl, vals, 12 * sizeof(double));
        r->np += isp;
        r->nl += !isp;
        skip_line(&c);
    }
    return TFT_OK;
}

static int add_records(tft_problem *p, records *r)
{
    size_t n0 = p->n_points;
    int rc = TFT_OK;
    if (r->np && (rc = tft_add_points(p, r->pts, r->np)) != TFT_OK)
        return rc;
    if (r->nl && (rc = tft_add_lines(p, r->segs, r->nl)) != TFT_OK)
        p->n_points = n0; /* all or nothing */
    return rc;
}

int tft_add_text(tft_problem *p, const char *text, size_t len,
                 size_t *err_line)
{
    records r = {0};
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (err_line)
        *err_line = 0;
    if (!text)
        return tfti_fail(p, TFT_ERR_INVALID_ARGUMENT, "text");
    if ((rc = scan(p, text, len, &r, err_line)) != TFT_OK)
        return rc;
    r.cap_p = r.np;
    r.cap_l = r.nl;
    r.pts = tfti_alloc(p, tfti_mul(r.np, 6 * sizeof(double)));
    r.segs = tfti_alloc(p, tfti_mul(r.nl, 12 * sizeof(double)));
    if ((r.np && !r.pts) || (r.nl && !r.segs))
        rc = tfti_fail(p, TFT_ERR_NOMEM, "parsing");
    else if ((rc = scan(p, text, len, &r, err_line)) == TFT_OK)
        rc = add_records(p, &r);
    tfti_free(p, r.pts, r.cap_p * 6 * sizeof(double));
    tfti_free(p, r.segs, r.cap_l * 12 * sizeof(double));
    return rc;
}
