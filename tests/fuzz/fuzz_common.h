/*
 * fuzz_common.h - shared by the libFuzzer targets: a checking allocator and
 * the contract checks of include/trifocal.h. A broken promise traps, so
 * libFuzzer reports it as a crash with the input that caused it.
 */
#ifndef TFT_FUZZ_COMMON_H
#define TFT_FUZZ_COMMON_H

#include <stddef.h>
#include "trifocal.h"

#define FZ_REQUIRE(cond)                                                    \
    do {                                                                    \
        if (!(cond))                                                        \
            fz_fail(__FILE__, __LINE__, #cond);                             \
    } while (0)

/* Prints the broken promise and traps (never returns). */
void fz_fail(const char *file, int line, const char *what)
    __attribute__((noreturn));

/* Iteration caps that keep one input in the millisecond range. */
#define FZ_MAX_LM_ITERATIONS 8
#define FZ_MAX_TRI_ITERATIONS 30
#define FZ_MAX_LINE_REWEIGHT 3

/* tft_alloc_fn that checks the old_size the library passes back (trap on a
 * mismatch) and refuses request fail_at (0-based), or every request from
 * fail_at on when fail_all is set; fail_at < 0 never refuses. */
typedef struct fz_alloc {
    long fail_at;
    int fail_all;
    long requests;
    long refused;
    size_t live;
    long blocks;
} fz_alloc;

void fz_alloc_init(fz_alloc *a, long fail_at, int fail_all);
void *fz_alloc_fn(void *ud, void *ptr, size_t old_size, size_t new_size);

/* What the caller knows about the handle's results. */
enum { FZ_NO = 0, FZ_YES = 1, FZ_UNKNOWN = -1 };

typedef struct fz_state {
    int solved;      /* FZ_NO / FZ_YES / FZ_UNKNOWN */
    int refined;     /* a refinement report is held */
    int has_linear;  /* the results came from tft_solve (T_lin is set) */
    const fz_alloc *alloc; /* the handle's allocator, or NULL (malloc) */
} fz_state;

/* rc is a tft_status value; tft_errmsg(p) is a terminated string. */
void fz_check_call(const tft_problem *p, int rc);
/* Every getter, with buffers sized by the handle's counts; the results
 * must agree with st where st is known (an unknown is then resolved) and
 * keep the header's promises. */
void fz_check_results(const tft_problem *p, fz_state *st);
/* Promises on returned arrays (DESIGN.md). */
int fz_all_finite(const double *x, size_t n);
int fz_is_unit(const double *x, size_t n);
int fz_is_unit_sign(const double *x, size_t n); /* largest entry > 0 */
int fz_is_epipole(const double e[3]); /* e[2] == 1 or unit norm */
int fz_is_rms(double r);               /* not NaN, >= 0 */

/* Independent count of the records of a text that parsed: lines whose
 * first non-blank character is 'p' or 'l'; and the number of lines. */
void fz_count_records(const char *text, size_t len, size_t *np, size_t *nl);
size_t fz_count_lines(const char *text, size_t len);

/* Lower the iteration options to the caps above (they may be fuzzed). */
void fz_cap_iterations(tft_problem *p);

#endif
