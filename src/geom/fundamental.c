/* fundamental.c - eq. (15): F21 = [a4 x T_i b4]_i, F31 = -[b4 x T_i^T a4]_i
 * (columns i), with a4 = e21 and b4 = e31; x2^T F21 x1 = 0. */
#include "geom/geom.h"

void tfti_fundamental(const double T[27], const double e21[3],
                      const double e31[3], double F21[9], double F31[9])
{
    for (int i = 0; i < 3; i++) {
        double tb[3], ta[3], c2[3], c3[3];
        for (int j = 0; j < 3; j++) {
            tb[j] = 0.0;
            ta[j] = 0.0;
            for (int k = 0; k < 3; k++) {
                tb[j] += T[9 * i + 3 * j + k] * e31[k]; /* T_i b4 */
                ta[j] += T[9 * i + 3 * k + j] * e21[k]; /* T_i^T a4 */
            }
        }
        tfti_cross(e21, tb, c2);
        tfti_cross(e31, ta, c3);
        for (int r = 0; r < 3; r++) {
            F21[3 * r + i] = c2[r];
            F31[3 * r + i] = -c3[r];
        }
    }
}
