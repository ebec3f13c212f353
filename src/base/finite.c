/* finite.c - every input and result check of the core starts here. */
#include <math.h>
#include "base/base.h"

int tfti_all_finite(const double *x, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i]))
            return 0;
    return 1;
}
