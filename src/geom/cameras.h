/*
 * cameras.h - camera matrices from the tensor (Section 5), normalised
 * frame, P1 = [I | 0]. The unknowns are y (18): y[3i + j] = a_i^j =
 * P2[j][i] and y[9 + 3i + k] = b_i^k = P3[k][i] for i < 3; a4 = e21 and
 * b4 = e31 are the epipoles, so that t = H y by eq. (3).
 */
#ifndef TFT_GEOM_CAMERAS_H
#define TFT_GEOM_CAMERAS_H

#include "geom/system.h"

void tfti_h_apply(const double a4[3], const double b4[3], const double y[18],
                  double t[27]);
void tfti_cameras_from_y(const double a4[3], const double b4[3],
                         const double y[18], double P2[12], double P3[12]);
/* V' (18 x 15, column-major): basis of {y : sum_j a_i^j a_4^j = 0}
 * (direct.c; not in the minimal core). */
int tfti_constraint_basis(const double a4[3], double Vp[18 * 15]);

/* Section 5.2 on the system s (its triangle R, refined against the
 * equations when s holds the normal matrix): cameras of the valid tensor
 * nearest the equations for the epipoles a4, b4 (unit length). svd: NULL,
 * or the SVD of R H V' at a4, b4 that tfti_recompute_small left (below):
 * then no SVD is computed, and c is not used. */
int tfti_cameras_recompute(const tfti_ctx *c, const tfti_sys *s,
                           const double a4[3], const double b4[3],
                           const double *svd, double P2[12], double P3[12]);
/* Bytes tfti_cameras_recompute holds. */
void tfti_recompute_workspace(tfti_wsum *w);
/* Section 5.2 on a 27 x 27 R (column-major, |R t| = |A t|: a QR
 * triangle, or one with its columns permuted back), stack memory only:
 * the unit-norm valid tensor t(a4, b4) minimising |R t| (unit epipoles)
 * and the cameras' coefficients y, t = H y (tfti_h_apply); the solution
 * of tfti_cameras_recompute without its refinement against the
 * equations. scratch holds TFTI_RECOMPUTE_SMALL_SCRATCH doubles. */
#define TFTI_RECOMPUTE_SMALL_SCRATCH (27 * 15 + 15 * 15 + 120 + 15 * 15 + 15)
int tfti_recompute_small(const double R[27 * 27], const double a4[3],
                         const double b4[3], double *scratch, double t[27],
                         double y[18]);
/* tfti_recompute_small leaves the SVD of R H V' in its scratch from
 * TFTI_RECOMPUTE_SMALL_VT on (V^T, 15 x 15, then the singular values:
 * TFTI_RECOMPUTE_SMALL_SVD doubles), for tfti_cameras_recompute. */
#define TFTI_RECOMPUTE_SMALL_VT (27 * 15 + 15 * 15 + 120)
#define TFTI_RECOMPUTE_SMALL_SVD (15 * 15 + 15)
/* Hartley & Zisserman Algorithm 16.2: a4, b4 (Proposition 2's on entry)
 * replaced by the epipoles minimising the algebraic error |A t| of the
 * tensor t recomputed from them (Section 5.2) over the system s. The
 * error never increases. TFT_OK, or TFT_ERR_NOMEM. *moved says whether
 * the epipoles moved; with start_svd non-NULL (TFTI_RECOMPUTE_SMALL_SVD
 * doubles) it gets the SVD of the minimisation's first recomputation, at
 * the entry epipoles (for tfti_cameras_recompute). The _err variant also
 * gives err, |A t| of the pipeline's tensor before and after (two more
 * recomputations: for tests), and their codes. */
int tfti_algebraic_epipoles(const tfti_ctx *c, const tfti_sys *s,
                            double a4[3], double b4[3], double *start_svd,
                            int *moved);
int tfti_algebraic_epipoles_err(const tfti_ctx *c, const tfti_sys *s,
                                double a4[3], double b4[3], double err[2]);
/* Bytes tfti_algebraic_epipoles holds (freed before its recomputations). */
void tfti_algebraic_epipoles_workspace(tfti_wsum *w);
int tfti_cameras_closed_form(const double t[27], const double a4[3],
                             const double b4[3], double P2[12],
                             double P3[12]);
int tfti_cameras_direct(const double t[27], const double a4[3],
                        const double b4[3], double P2[12], double P3[12]);
/* Not from the tensor: P2 = [I | t2], P3 = [I | t3] (normalised frames)
 * of views that do not rotate there, fitted to every correspondence
 * (translation.c); a start for the refinement. TFT_ERR_DEGENERATE when
 * (t2, t3) is not determined or two centres coincide. */
int tfti_cameras_translation(const tfti_input *in, const tfti_frames *f,
                             double P2[12], double P3[12]);

#endif
