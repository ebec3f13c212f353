/* status.c - status texts (static table) and per-handle messages. */
#include <string.h>
#include "internal.h"

static const char *const texts[] = {
    "success",
    "invalid argument (NULL pointer, zero count or value out of range)",
    "non-finite value (NaN or Inf) in the input",
    "zero-length segment (its endpoints coincide)",
    "too few correspondences: need 2*lines + 4*points >= 26",
    "all points of an image coincide",
    "all points and lines of an image lie on one line",
    "degenerate configuration: tensor or cameras not determined",
    "an iteration did not converge",
    "out of memory",
    "LAPACK reported a failure",
    "misuse: not a live tft_problem handle",
    "no results yet: call tft_solve() first",
    "malformed correspondence text",
    "degenerate: all points lie on one plane and no line leaves it",
    "degenerate: all lines pass through one 3D point",
    "degenerate: two camera centres coincide",
    "robust threshold must be a finite number > 0 (pixels)",
    "robust confidence must lie strictly between 0 and 1",
    "no robust model: every sample was degenerate or too few inliers remained",
};

const char *tft_strerror(int code)
{
    if (code < 0 || code >= (int)(sizeof texts / sizeof texts[0]))
        return "unknown status code";
    return texts[code];
}

const char *tft_errmsg(const tft_problem *p)
{
    if (!p)
        return "no handle (NULL)";
    if (p->magic != TFTI_MAGIC)
        return texts[TFT_ERR_MISUSE];
    return p->msg;
}

/* Bounded append without stdio (the core has no I/O). */
static size_t append(char *dst, size_t at, const char *s)
{
    while (*s && at + 1 < TFTI_MSG_SIZE)
        dst[at++] = *s++;
    dst[at] = '\0';
    return at;
}

static size_t append_index(char *dst, size_t at, size_t v)
{
    char buf[24];
    int k = 0;
    do {
        buf[k++] = (char)('0' + v % 10);
        v /= 10;
    } while (v && k < 23);
    while (k > 0 && at + 1 < TFTI_MSG_SIZE)
        dst[at++] = buf[--k];
    dst[at] = '\0';
    return at;
}

int tfti_fail(tft_problem *p, int code, const char *what)
{
    size_t at = append(p->msg, 0, tft_strerror(code));
    if (what && *what) {
        at = append(p->msg, at, ": ");
        append(p->msg, at, what);
    }
    return code;
}

int tfti_fail_at(tft_problem *p, int code, const char *what,
                 const char *noun, size_t index)
{
    tfti_fail(p, code, what);
    size_t at = strlen(p->msg);
    at = append(p->msg, at, " (");
    at = append(p->msg, at, noun);
    at = append(p->msg, at, " ");
    at = append_index(p->msg, at, index);
    append(p->msg, at, ")");
    return code;
}
