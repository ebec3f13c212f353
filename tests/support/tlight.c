/*
 * tlight.c - light mode (see tlight.h).
 */
#include <math.h>
#include <stdlib.h>
#include "tlight.h"

int tl_light(void)
{
    const char *v = getenv("TFT_TEST_LIGHT");
    return v && v[0] && !(v[0] == '0' && v[1] == '\0');
}

int tl_trials(int full)
{
    if (!tl_light())
        return full;
    return full / 25 < 2 ? 2 : full / 25;
}

double tl_tolerance(double tol, int full)
{
    return tol * sqrt((double)full / (double)tl_trials(full));
}

long tl_stride(void) { return tl_light() ? 7 : 1; }
