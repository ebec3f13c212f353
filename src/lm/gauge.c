/*
 * gauge.c - the projective gauge left once P1 = [I | 0] is fixed: the
 * scale of P2, the scale of P3, and H = [I 0; w^T 1], which moves
 * P_v -> P_v + P_v[:, 3] w^T in both cameras at once (4 directions). The
 * camera update is confined to the orthogonal complement of these six
 * directions, so the reduced camera system is not singular.
 */
#include "lm/lm.h"

/* Bc: the complement of G's columns from G's QR (the basis the full U
 * of G's SVD holds after its first 6 columns, without the 24 x 24 U on
 * the stack); the rank test on the singular values of R (those of G). */
int tfti_lm_gauge_basis(const double P2[12], const double P3[12],
                        double Bc[24 * 18])
{
    double G[24 * 6] = {0.0}, R[6 * 6], s[6];
    for (int k = 0; k < 12; k++) {
        G[k] = P2[k];            /* column 0: scale of P2 */
        G[24 + 12 + k] = P3[k];  /* column 1: scale of P3 */
    }
    for (int j = 0; j < 4; j++)
        for (int r = 0; r < 3; r++) {
            G[24 * (2 + j) + 4 * r + j] = P2[4 * r + 3];
            G[24 * (2 + j) + 12 + 4 * r + j] = P3[4 * r + 3];
        }
    int rc = tfti_qr_complement(24, 6, G, Bc);
    for (int c = 0; c < 6; c++)
        for (int r = 0; r < 6; r++)
            R[r + 6 * c] = r <= c ? G[r + 24 * c] : 0.0;
    if (!rc)
        rc = tfti_svd_small(6, 6, R, s, NULL, NULL);
    if (rc)
        return rc;
    if (!(s[5] > 1e-12 * s[0]))
        return TFT_ERR_DEGENERATE; /* e.g. a camera centre at P1's */
    return TFT_OK;
}
