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

/* Pointer to a positive real refinement option, or NULL. */
static double *lm_real(tft_problem *p, int key)
{
    switch (key) {
    case TFT_OPT_FUNCTION_TOLERANCE: return &p->lm.ftol;
    case TFT_OPT_PARAMETER_TOLERANCE: return &p->lm.ptol;
    case TFT_OPT_GRADIENT_TOLERANCE: return &p->lm.gtol;
    case TFT_OPT_INITIAL_DAMPING: return &p->lm.damping;
    case TFT_OPT_LOSS_SCALE: return &p->lm.loss_scale;
    default: return NULL;
    }
}

static int set_lm_option(tft_problem *p, int key, double value)
{
    double *real = lm_real(p, key);
    int v = 0;
    if (real) {
        if (!(value > 0.0) && !(value == 0.0 && key != TFT_OPT_LOSS_SCALE &&
                                key != TFT_OPT_INITIAL_DAMPING))
            return tfti_fail(p, TFT_ERR_INVALID_ARGUMENT,
                             "option value out of range");
        *real = value;
        return TFT_OK;
    }
    if (key == TFT_OPT_MAX_ITERATIONS && as_int(value, 0, 1000000, &v)) {
        p->lm.max_iterations = v;
        return TFT_OK;
    }
    if (key == TFT_OPT_LOSS && as_int(value, 0, 2, &v)) {
        p->lm.loss = v;
        return TFT_OK;
    }
    if (key == TFT_OPT_MAX_ITERATIONS || key == TFT_OPT_LOSS)
        return tfti_fail(p, TFT_ERR_INVALID_ARGUMENT,
                         "option value out of range");
    if ((v = tfti_set_robust_option(p, key, value)) >= 0)
        return v ? tfti_fail(p, v, "option value out of range") : TFT_OK;
    return tfti_fail(p, TFT_ERR_INVALID_ARGUMENT, "unknown option key");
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
    case TFT_OPT_EPIPOLES:
        if (!as_int(value, TFT_EPIPOLES_PAPER, TFT_EPIPOLES_ALGEBRAIC, &v))
            break;
        p->epipole_method = v;
        return TFT_OK;
    case TFT_OPT_POINT_REWEIGHT:
        if (!as_int(value, 0, 100, &v))
            break;
        p->point_reweight = v;
        return TFT_OK;
    default:
        return set_lm_option(p, key, value);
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
    case TFT_OPT_EPIPOLES: *value = p->epipole_method; break;
    case TFT_OPT_POINT_REWEIGHT: *value = p->point_reweight; break;
    case TFT_OPT_MAX_ITERATIONS: *value = p->lm.max_iterations; break;
    case TFT_OPT_LOSS: *value = p->lm.loss; break;
    default: {
        const double *real = lm_real((tft_problem *)p, key);
        if (!real)
            return tfti_get_robust_option(p, key, value) == TFT_OK
                       ? TFT_OK : TFT_ERR_INVALID_ARGUMENT;
        *value = *real;
    }
    }
    return TFT_OK;
}
