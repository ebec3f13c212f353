/* loss.c - robust losses on a squared residual s (pixels^2): the cost is
 * rho(s) and the iteratively re-weighted step uses the weight rho'(s). */
#include <math.h>
#include "lm/lm.h"

void tfti_loss(const tfti_lm_options *o, double s, double *rho, double *w)
{
    double c2 = o->loss_scale * o->loss_scale;
    if (o->loss == TFT_LOSS_HUBER && s > c2) {
        double r = sqrt(s);
        *rho = 2.0 * o->loss_scale * r - c2;
        *w = o->loss_scale / r;
    } else if (o->loss == TFT_LOSS_CAUCHY) {
        *rho = c2 * log1p(s / c2);
        *w = 1.0 / (1.0 + s / c2);
    } else {
        *rho = s;
        *w = 1.0;
    }
}
