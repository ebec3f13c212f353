/*
 * parse.c - correspondence text (DESIGN.md): "p" + 6 numbers or "l" + 12
 * numbers per line, '#' comments, lines ended by LF, CRLF or CR. Parsed
 * from memory (no I/O) straight into the input arrays: a record is
 * appended past the current counts, which move only when the whole text
 * is good, so an error adds nothing (and tft_workspace_size covers it).
 * Numbers are decimal in the C locale's form, whatever LC_NUMERIC says;
 * hex floats, inf, nan and values a double cannot hold are refused.
 */
#include <errno.h>
#include <float.h>
#include <locale.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "api/handle.h"

#define TOKEN_MAX 64

typedef struct cursor {
    const char *s, *end;
    size_t line;
} cursor;

static int is_space(char c) { return c == ' ' || c == '\t'; }
static int is_break(char c) { return c == '\n' || c == '\r'; }

/* Next token on the current line; 0 at end of line/comment. */
static size_t next_token(cursor *c, const char **tok)
{
    while (c->s < c->end && is_space(*c->s))
        c->s++;
    if (c->s >= c->end || is_break(*c->s) || *c->s == '#')
        return 0;
    *tok = c->s;
    while (c->s < c->end && !is_space(*c->s) && !is_break(*c->s) &&
           *c->s != '#')
        c->s++;
    return (size_t)(c->s - *tok);
}

/* Past the end of the line: LF, CR LF or a lone CR. */
static void skip_line(cursor *c)
{
    while (c->s < c->end && !is_break(*c->s))
        c->s++;
    if (c->s < c->end && *c->s++ == '\r' && c->s < c->end && *c->s == '\n')
        c->s++;
    c->line++;
}

static int digits(const char *s, size_t len, size_t *at)
{
    size_t k = *at;
    while (*at < len && s[*at] >= '0' && s[*at] <= '9')
        (*at)++;
    return *at > k;
}

/* [+-] digits [. digits] [(e|E) [+-] digits], at least one digit before
 * the exponent: nothing else (no hex, inf, nan, locale separators). */
static int decimal_syntax(const char *s, size_t len)
{
    size_t at = 0;
    int mant;
    if (at < len && (s[at] == '+' || s[at] == '-'))
        at++;
    mant = digits(s, len, &at);
    if (at < len && s[at] == '.') {
        at++;
        mant |= digits(s, len, &at);
    }
    if (!mant)
        return 0;
    if (at < len && (s[at] == 'e' || s[at] == 'E')) {
        at++;
        if (at < len && (s[at] == '+' || s[at] == '-'))
            at++;
        if (!digits(s, len, &at))
            return 0;
    }
    return at == len;
}

/* strtod reads the locale's decimal point: put it in place of '.'. */
static size_t localise(const char *tok, size_t len, char *buf, size_t cap)
{
    const char *dp = localeconv()->decimal_point;
    size_t dl = dp && *dp ? strlen(dp) : 1, k = 0;
    for (size_t i = 0; i < len; i++) {
        if (tok[i] == '.' && dp && *dp) {
            if (k + dl >= cap)
                return 0;
            memcpy(buf + k, dp, dl);
            k += dl;
        } else {
            if (k + 1 >= cap)
                return 0;
            buf[k++] = tok[i];
        }
    }
    buf[k] = '\0';
    return k;
}

/* Status of one number: TFT_OK, or TFT_ERR_PARSE with why set. */
static int parse_number(const char *tok, size_t len, double *out,
                        const char **why)
{
    char buf[TOKEN_MAX + 8], *endp = NULL;
    size_t k;
    *why = "not a decimal number";
    if (len > TOKEN_MAX || !decimal_syntax(tok, len) ||
        !(k = localise(tok, len, buf, sizeof buf)))
        return TFT_ERR_PARSE;
    errno = 0;
    *out = strtod(buf, &endp);
    if (endp != buf + k)
        return TFT_ERR_PARSE;
    if (errno == ERANGE || fabs(*out) > DBL_MAX ||
        (*out != 0.0 && fabs(*out) < DBL_MIN)) {
        *why = fabs(*out) > 1.0 ? "number too large for a double"
                                : "number too small for a double";
        return TFT_ERR_PARSE;
    }
    return TFT_OK;
}

/* A record's numbers: exactly count of them, each good. */
static int parse_values(cursor *c, double *vals, int count, const char **why)
{
    const char *tok = NULL;
    size_t len;
    for (int i = 0; i < count; i++) {
        if (!(len = next_token(c, &tok))) {
            *why = count == 6 ? "too few numbers: 'p' takes 6"
                              : "too few numbers: 'l' takes 12";
            return TFT_ERR_PARSE;
        }
        if (parse_number(tok, len, &vals[i], why) != TFT_OK)
            return TFT_ERR_PARSE;
    }
    if (next_token(c, &tok)) {
        *why = count == 6 ? "too many numbers: 'p' takes 6"
                          : "too many numbers: 'l' takes 12";
        return TFT_ERR_PARSE;
    }
    return TFT_OK;
}

/* The value rules of tft_add_points / tft_add_lines (input.c), so that
 * every record they would refuse is reported with its line. */
static int check_values(const double *vals, int count, const char **why)
{
    int rc = tfti_coordinates_ok(vals, (size_t)count);
    if (rc == TFT_ERR_OUT_OF_RANGE)
        *why = "coordinate beyond +-1e100 px";
    for (int v = 0; !rc && count == 12 && v < 3; v++)
        if (tfti_zero_length(vals + 4 * v)) {
            rc = TFT_ERR_ZERO_LENGTH;
            *why = "segment endpoints coincide";
        }
    return rc;
}

/* One record into the arrays past the counts (index k of its kind). */
static int append(tft_problem *p, int isp, const double *vals, size_t k)
{
    size_t n0 = p->job.in.n, m0 = p->job.in.m;
    int rc = isp ? tfti_reserve_points(p, k + 1)
                 : tfti_reserve_lines(p, k + 1);
    if (rc)
        return rc;
    if (isp)
        memcpy(p->pts + 6 * (n0 + k), vals, 6 * sizeof(double));
    else
        tfti_line_from_segment(vals, &p->lines[m0 + k]);
    return TFT_OK;
}

/* Parse everything past the counts; np, nl: records appended. */
static int scan(tft_problem *p, cursor *c, size_t *np, size_t *nl)
{
    while (c->s < c->end) {
        const char *tok = NULL, *why = "expected 'p' + 6 numbers or 'l' + 12";
        size_t tl = next_token(c, &tok);
        double vals[12];
        int rc, isp = tl == 1 && tok[0] == 'p';
        if (tl == 0) {
            skip_line(c);
            continue;
        }
        if (!isp && !(tl == 1 && tok[0] == 'l'))
            rc = TFT_ERR_PARSE;
        else if (!(rc = parse_values(c, vals, isp ? 6 : 12, &why)))
            rc = check_values(vals, isp ? 6 : 12, &why);
        if (!rc)
            rc = append(p, isp, vals, isp ? *np : *nl);
        if (rc)
            return rc == TFT_ERR_NOMEM ? rc : tfti_api_fail(p, rc, why);
        *(isp ? np : nl) += 1;
        skip_line(c);
    }
    return TFT_OK;
}

int tft_add_text(tft_problem *p, const char *text, size_t len,
                 size_t *err_line)
{
    cursor c;
    size_t np = 0, nl = 0;
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (err_line)
        *err_line = 0;
    if (!text && len == 0)
        return TFT_OK; /* nothing to add, as tft_add_points(p, NULL, 0) */
    if (!text)
        return tfti_api_fail(p, TFT_ERR_INVALID_ARGUMENT, "text");
    c.s = text;
    c.end = text + len;
    c.line = 1;
    if ((rc = scan(p, &c, &np, &nl)) != TFT_OK) {
        if (err_line && rc != TFT_ERR_NOMEM)
            *err_line = c.line;
        return rc; /* the counts did not move: nothing was added */
    }
    if (np + nl > 0) {
        tfti_input_changed(p);
        p->job.in.n += np;
        p->job.in.m += nl;
    }
    return TFT_OK;
}
