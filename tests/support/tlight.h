/*
 * tlight.h - the suite's light mode for slow instrumented runs (valgrind
 * memcheck in CI sets TFT_TEST_LIGHT=1): statistical tests run fewer
 * trials with tolerances widened by the square root of the reduction, and
 * exhaustive sweeps take a stride. Every test still runs every code path.
 */
#ifndef TFT_TEST_TLIGHT_H
#define TFT_TEST_TLIGHT_H

/* 1 when TFT_TEST_LIGHT is set to a non-empty value other than "0". */
int tl_light(void);
/* full, or about full / 25 (at least 2) in light mode. */
int tl_trials(int full);
/* Tolerance of a mean over tl_trials(full) trials given the one for
 * full trials. */
double tl_tolerance(double tol, int full);
/* Stride of an exhaustive sweep: 1, or 7 in light mode. */
long tl_stride(void);

#endif
