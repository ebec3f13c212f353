/* options.c - options by enum key; bad values leave the option unchanged. */
#include <math.h>
#include "internal.h"

static int as_int(double v, int lo, int hi, int *out)
{
    if (v != floor(v) || v < lo || v > hi)
        return 0;
    *out = (int)v;
    return 1;
}

int tft_set_option(tft_problem *p, int key, double value)
{
    int rc = tfti_check(p), v = 0;
    if (rc)
        return rc;
    if (!isfinite(value))
        return tfti_fail(p, TFT_ERR_NONFINITE, "option value");
    switch (key) {
    case TFT_OPT_EQUATIONS_PER_POINT:
        if (value != 4.0 && value != 9.0)
            break;
        p->eq_per_point = (int)value;
        return TFT_OK;
    case TFT_OPT_CAMERA_METHOD:
        if (!as_int(value, 0, 2, &v))
            break;
        p->camera_method = v;
        return TFT_OK;
    case TFT_OPT_LINE_REWEIGHT:
        if (!as_int(value, 0, 100, &v))
            break;
        p->line_reweight = v;
        return TFT_OK;
    case TFT_OPT_TRIANGULATION_ITERATIONS:
        if (!as_int(value, 0, 1000, &v))
            break;
        p->tri_iters = v;
        return TFT_OK;
    default:
        return tfti_fail(p, TFT_ERR_INVALID_ARGUMENT, "unknown option key");
    }
    return tfti_fail(p, TFT_ERR_INVALID_ARGUMENT, "option value out of range");
}

int tft_get_option(const tft_problem *p, int key, double *value)
{
    int rc = tfti_check(p);
    if (rc)
        return rc;
    if (!value)
        return TFT_ERR_INVALID_ARGUMENT;
    switch (key) {
    case TFT_OPT_EQUATIONS_PER_POINT: *value = p->eq_per_point; break;
    case TFT_OPT_CAMERA_METHOD: *value = p->camera_method; break;
    case TFT_OPT_LINE_REWEIGHT: *value = p->line_reweight; break;
    case TFT_OPT_TRIANGULATION_ITERATIONS: *value = p->tri_iters; break;
    default: return TFT_ERR_INVALID_ARGUMENT;
    }
    return TFT_OK;
}
