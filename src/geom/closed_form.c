/* closed_form.c - Appendix B, eq. (16), with |a4| = |b4| = 1:
 * b_i = -T_i^T a4, a_i = (I - a4 a4^T) T_i b4. Unstable with noise (the
 * paper says so); kept to reproduce the paper's comparison. */
#include "geom/cameras.h"

int tfti_cameras_closed_form(const double t[27], const double a4[3],
                             const double b4[3], double P2[12],
                             double P3[12])
{
    double y[18];
    for (int i = 0; i < 3; i++) {
        double tb[3], ta[3];
        for (int j = 0; j < 3; j++) {
            tb[j] = ta[j] = 0.0;
            for (int k = 0; k < 3; k++) {
                tb[j] += t[9 * i + 3 * j + k] * b4[k];
                ta[j] += t[9 * i + 3 * k + j] * a4[k];
            }
        }
        double d = tfti_dot3(a4, tb);
        for (int j = 0; j < 3; j++) {
            y[3 * i + j] = tb[j] - a4[j] * d;
            y[9 + 3 * i + j] = -ta[j];
        }
    }
    tfti_cameras_from_y(a4, b4, y, P2, P3);
    return TFT_OK;
}
