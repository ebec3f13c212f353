/*
 * first_order.h - the geometric error of a correspondence under fixed
 * cameras to first order (Sampson's approximation, Hartley & Zisserman
 * Section 4.2.6): the squared distance from the measurements to the set of
 * measurements the cameras can explain, with the constraints linearised at
 * the measurements. No triangulation: a few 3x3 products per
 * correspondence, for scoring many models against many correspondences.
 */
#ifndef TFT_GEOM_FIRST_ORDER_H
#define TFT_GEOM_FIRST_ORDER_H

#include "geom/geom.h"

/* F with xb^T F xa = 0 for the images xa = Pa X, xb = Pb X of every X:
 * F_ji = (-1)^(i+j) det[Pa without row i; Pb without row j] (H&Z eq.
 * 17.3), so any two cameras (not only P1 = [I | 0]). */
void tfti_fundamental_of(const double Pa[12], const double Pb[12],
                         double F[9]);

/* The fundamental matrices F21, F31, F32 (x2^T F21 x1 = 0, ...) of three
 * cameras, and the tensor of P1 = [I | 0] (eq. 3) for the lines. */
typedef struct tfti_first_order {
    double F[3][9];
    double T[27];
} tfti_first_order;
/* From three cameras P (3 x 12, row-major 3 x 4 each) with the first
 * [I | 0] (only P[12..35] are read; any scale of each). */
void tfti_first_order_init(const double *P, tfti_first_order *m);

/* First-order sum over the six image coordinates of the squared pixel
 * distances that move the point triplet u (x1 y1 x2 y2 x3 y3, the third
 * homogeneous coordinate 1, in frames where k[v] units are one pixel) onto
 * the three epipolar constraints. It equals the reprojection error of the
 * optimal 3D point up to terms of higher order in that error wherever the
 * epipolar constraints determine the point (off the trifocal plane).
 * Once a lower bound of it exceeds stop, that bound is returned instead
 * (callers that only compare with stop; HUGE_VAL: the value). Negative
 * when the linearisation is singular (no estimate). */
double tfti_point_first_order(const tfti_first_order *m, const double u[6],
                              const double k[3], double stop);

/* The same for a line: q[v][e] (v = 0..2, e = 0..1) are the two weighted
 * points of each view (tfti_line) in the frames of k. The constraint is
 * that view 1's two points lie on the line transferred from views 2 and 3
 * (eq. 4), so the value is first-order exact for lines off the epipolar
 * planes of views 2 and 3 (where the transfer vanishes and the value
 * falls to 0). q is flat: q[6 v + 3 e + c]. Returns the squared distances
 * of the points (the xi0 terms of tfti_line excluded); negative when the
 * linearisation is singular. */
double tfti_line_first_order(const tfti_first_order *m, const double *q,
                             const double k[3]);

#endif
