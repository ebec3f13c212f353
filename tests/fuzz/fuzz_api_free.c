/* fuzz_api_free.c - fuzz_api's calls of the free functions (no handle)
 * and of every entry point with missing arguments. */
#include <stdlib.h>
#include "fuzz_api.h"

void fz_tensor_arg(fz_ctx *c, double T[27])
{
    unsigned mode = fz_u8(&c->s) % 3;
    if (mode == 1 && tft_get_tensor(c->p, T) == TFT_OK)
        return;
    if (mode == 2 && tft_get_tensor_linear(c->p, T) == TFT_OK)
        return;
    fz_fill(&c->s, T, 27);
}

/* Free functions: INVALID_ARGUMENT never (all pointers given), NONFINITE
 * exactly when an input is NaN/Inf; LAPACK is a documented status. */
static void check_free(int rc, int finite)
{
    fz_check_call(NULL, rc);
    FZ_REQUIRE(rc == TFT_OK || rc == TFT_ERR_NONFINITE ||
               rc == TFT_ERR_DEGENERATE || rc == TFT_ERR_LAPACK);
    FZ_REQUIRE((rc == TFT_ERR_NONFINITE) == !finite);
}

static void op_cameras(fz_ctx *c)
{
    double P[36], T[27];
    if (!(fz_u8(&c->s) & 1) || tft_get_cameras(c->p, P) != TFT_OK)
        fz_fill(&c->s, P, 36);
    int rc = tft_tensor_from_cameras(P, P + 12, P + 24, T);
    check_free(rc, fz_all_finite(P, 36));
    FZ_REQUIRE(rc != TFT_OK || fz_is_unit_sign(T, 27));
}

static void op_transfer_point(fz_ctx *c)
{
    double T[27], x[4], x3[2];
    fz_tensor_arg(c, T);
    fz_fill(&c->s, x, 4);
    int rc = tft_transfer_point(T, x, x + 2, x3);
    check_free(rc, fz_all_finite(T, 27) && fz_all_finite(x, 4));
    FZ_REQUIRE(rc != TFT_OK || fz_all_finite(x3, 2));
}

static void op_transfer_line(fz_ctx *c)
{
    double T[27], l[6], l1[3];
    fz_tensor_arg(c, T);
    fz_fill(&c->s, l, 6);
    int rc = tft_transfer_line(T, l, l + 3, l1);
    check_free(rc, fz_all_finite(T, 27) && fz_all_finite(l, 6));
    FZ_REQUIRE(rc != TFT_OK || fz_is_unit(l1, 3));
}

static void op_transform(fz_ctx *c)
{
    double T[27], H[27], out[27];
    fz_tensor_arg(c, T);
    fz_fill(&c->s, H, 27);
    int rc = tft_tensor_transform(T, H, H + 9, H + 18, out);
    check_free(rc, fz_all_finite(T, 27) && fz_all_finite(H, 27));
    FZ_REQUIRE(rc != TFT_OK || fz_is_unit_sign(out, 27));
}

static void op_epipolar(fz_ctx *c)
{
    double T[27], e21[3], e31[3], F21[9], F31[9];
    fz_tensor_arg(c, T);
    int rc = tft_epipoles_from_tensor(T, e21, e31);
    check_free(rc, fz_all_finite(T, 27));
    FZ_REQUIRE(rc != TFT_OK || (fz_is_epipole(e21) && fz_is_epipole(e31)));
    rc = tft_fundamental_from_tensor(T, F21, F31);
    check_free(rc, fz_all_finite(T, 27));
    FZ_REQUIRE(rc != TFT_OK || (fz_is_unit(F21, 9) && fz_is_unit(F31, 9)));
}

static void op_strerror(fz_ctx *c)
{
    int code = (int)fz_u8(&c->s) - 128;
    const char *s = tft_strerror(code);
    FZ_REQUIRE(s != NULL && s[0] != '\0');
}

void fz_op_free(fz_ctx *c, unsigned op)
{
    switch (op % FZ_FREE_OPS) {
    case 0: op_cameras(c); break;
    case 1: op_transfer_point(c); break;
    case 2: op_transfer_line(c); break;
    case 3: op_transform(c); break;
    case 4: op_epipolar(c); break;
    default: op_strerror(c); break;
    }
}

#define FZ_INVALID(call) FZ_REQUIRE((call) == TFT_ERR_INVALID_ARGUMENT)

void fz_op_nulls(fz_ctx *c)
{
    tft_problem *p = c->p, *q = p;
    double x[36] = {0}, y[27] = {0};
    size_t n[3] = {2, 2, 2}, short_view[3] = {1, 2, 2}, line = 7;
    x[2] = x[3] = y[0] = 1.0; /* so that only the missing pointer is bad */
    FZ_INVALID(tft_add_point(p, NULL));
    FZ_INVALID(tft_add_points(p, NULL, 3));
    FZ_INVALID(tft_add_lines(p, NULL, 3));
    FZ_INVALID(tft_add_line_points(p, NULL, n));
    FZ_INVALID(tft_add_line_points(p, x, NULL));
    FZ_INVALID(tft_add_line_points(p, x, short_view));
    FZ_INVALID(tft_add_text(p, NULL, 4, &line));
    FZ_INVALID(tft_set_cameras(p, NULL));
    FZ_INVALID(tft_get_option(p, TFT_OPT_LOSS, NULL));
    FZ_INVALID(tft_solve(NULL));
    FZ_INVALID(tft_refine(NULL));
    FZ_INVALID(tft_problem_clear(NULL));
    FZ_INVALID(tft_problem_create_with(NULL, NULL, &q));
    FZ_REQUIRE(q == NULL);
    FZ_INVALID(tft_problem_create_with(fz_alloc_fn, &c->a, NULL));
    FZ_INVALID(tft_tensor_from_cameras(x, NULL, x, y));
    FZ_INVALID(tft_transfer_point(y, x, x, NULL));
    FZ_INVALID(tft_transfer_line(NULL, x, x, y));
    FZ_INVALID(tft_tensor_transform(y, x, x, NULL, y));
    FZ_INVALID(tft_epipoles_from_tensor(NULL, x, x));
    FZ_INVALID(tft_fundamental_from_tensor(y, x, NULL));
    FZ_REQUIRE(tft_errmsg(NULL) != NULL);
    fz_check_call(p, TFT_OK);
}
