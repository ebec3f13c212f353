/* status.c - the one table of status texts, and the families of the codes
 * that refine an older one (docs/ABI.md). */
#include "base/base.h"

static const char *const texts[] = {
    "success",
    "invalid argument",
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
    "no robust model",
    "coordinate out of range (beyond +-1e100 pixels)",
    "at infinity: no covariance in pixels or coordinates",
    "not in this build: the minimal core (TFT_MINIMAL) leaves it out",
};

const char *tfti_status_text(int code)
{
    if (code < 0 || code >= (int)(sizeof texts / sizeof texts[0]))
        return NULL;
    return texts[code];
}

/* Codes 14-16 and 19 name the cause of a DEGENERATE configuration; 17,
 * 18 and 20 are invalid argument values (docs/ABI.md). */
int tfti_status_family(int code)
{
    switch (code) {
    case TFT_ERR_PLANAR:
    case TFT_ERR_CONCURRENT:
    case TFT_ERR_COINCIDENT_CENTRES:
    case TFT_ERR_NO_GOOD_SAMPLE:
        return TFT_ERR_DEGENERATE;
    case TFT_ERR_BAD_THRESHOLD:
    case TFT_ERR_BAD_CONFIDENCE:
    case TFT_ERR_OUT_OF_RANGE:
        return TFT_ERR_INVALID_ARGUMENT;
    default:
        return code;
    }
}
