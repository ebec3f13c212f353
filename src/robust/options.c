/* options.c - the robust estimation options (keys 12-14). */
#include <math.h>
#include "internal.h"

int tfti_set_robust_option(tft_problem *p, int key, double value)
{
    tfti_robust_options *o = &p->ransac;
    if (value != floor(value))
        return TFT_ERR_INVALID_ARGUMENT;
    switch (key) {
    case TFT_OPT_RANSAC_MAX_SAMPLES:
        if (value < 1.0 || value > 1e9)
            return TFT_ERR_INVALID_ARGUMENT;
        o->max_samples = (long)value;
        return TFT_OK;
    case TFT_OPT_RANSAC_SAMPLER:
        if (value < 0.0 || value > 2.0)
            return TFT_ERR_INVALID_ARGUMENT;
        o->sampler = (int)value;
        return TFT_OK;
    case TFT_OPT_RANSAC_LOCAL_ROUNDS:
        if (value < 0.0 || value > 100.0)
            return TFT_ERR_INVALID_ARGUMENT;
        o->local_rounds = (int)value;
        return TFT_OK;
    default:
        return -1; /* not a robust option */
    }
}

int tfti_get_robust_option(const tft_problem *p, int key, double *value)
{
    switch (key) {
    case TFT_OPT_RANSAC_MAX_SAMPLES: *value = (double)p->ransac.max_samples; break;
    case TFT_OPT_RANSAC_SAMPLER: *value = p->ransac.sampler; break;
    case TFT_OPT_RANSAC_LOCAL_ROUNDS: *value = p->ransac.local_rounds; break;
    default: return -1;
    }
    return TFT_OK;
}
