/*
 * cov_maps.h - first-order maps for the covariances (tft_get_covariance):
 * derivatives of the tensor of two cameras (eq. 3), of an epipole, of the
 * point transfer (eq. 7), and of the returned pixel cameras with respect
 * to the refinement's 18 camera coordinates in the minimum-norm gauge.
 */
#ifndef TFT_GEOM_COV_MAPS_H
#define TFT_GEOM_COV_MAPS_H

#include "geom/geom.h"

/* out (27 x n) = d T / d(P2, P3) D for D (24 x n; rows the 12 entries
 * of P2, then those of P3), all row-major, with T of eq. 3 (P1 = [I | 0],
 * not normalised). Each entry of T depends on four camera entries. */
void tfti_tensor_jac_apply(const double P2[12], const double P3[12],
                           const double *D, int n, double *out);

/* d e / d P (2 x 12 row-major) of the epipole e = P[:, 3] / P[2][3] in
 * pixels; 0 when that is at infinity (the rule of tft_get_epipoles). */
int tfti_epipole_jac(const double P[12], double J[2 * 12]);

/* Eq. 7 with derivatives: x3 (pixels) of x1, x2 (pixels) by T, and
 * d x3 / d T (2 x 27) and d x3 / d(x1, y1, x2, y2) (2 x 4), row-major.
 * The line through x2 is tfti_transfer_point_raw's. 0 when the transfer
 * is undefined or at infinity (the rule of tft_transfer_point). */
int tfti_transfer_point_jac(const double T[27], const double x1[2],
                            const double x2[2], double x3[2],
                            double JT[2 * 27], double Jx[2 * 4]);

/*
 * The returned pixel cameras P2, P3 (P: P1, P2, P3; P2 and P3 of unit
 * norm) move by Jp c (Jp: 24 x 18 row-major) when the cameras of the
 * normalised frames f (Section 4: N_v P_v diag(N_1, 1)^-1, unit norm)
 * move by Bc c (Bc: 24 x 18 column-major, lm/gauge.c), the pixel cameras
 * kept at unit norm. With Bc orthogonal there to the six directions that
 * leave the tensor unchanged, this is the refinement's gauge: the
 * minimum-norm gauge of the normalised frames.
 */
void tfti_camera_cov_map(const tfti_frames *f, const double P[36],
                         const double *Bc, double Jp[24 * 18]);

#endif
