/*
 * fuzz_parse.c - libFuzzer target: the input is correspondence text for
 * tft_add_text (not NUL-terminated, so ASan sees any over-read). Text that
 * parses is solved and refined (a few iterations) and every getter checked.
 * The options depend on the input length, so one corpus covers the camera
 * methods, the 4-equation form, line re-weighting and the robust losses.
 */
#include <stdint.h>
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void set_options(tft_problem *p, size_t size)
{
    static const struct { int key; double value; } table[][2] = {
        {{TFT_OPT_CAMERA_METHOD, TFT_CAMERAS_RECOMPUTE}, {0, 0}},
        {{TFT_OPT_CAMERA_METHOD, TFT_CAMERAS_CLOSED_FORM}, {0, 0}},
        {{TFT_OPT_CAMERA_METHOD, TFT_CAMERAS_DIRECT}, {0, 0}},
        {{TFT_OPT_EQUATIONS_PER_POINT, 4}, {0, 0}},
        {{TFT_OPT_LINE_REWEIGHT, 2}, {TFT_OPT_LOSS, TFT_LOSS_HUBER}},
        {{TFT_OPT_LOSS, TFT_LOSS_CAUCHY},
         {TFT_OPT_TRIANGULATION_ITERATIONS, 0}},
    };
    size_t row = size % (sizeof table / sizeof table[0]);
    for (int i = 0; i < 2; i++)
        if (table[row][i].key)
            FZ_REQUIRE(tft_set_option(p, table[row][i].key,
                                      table[row][i].value) == TFT_OK);
    fz_cap_iterations(p);
}

/* A parse failure adds nothing and names a line of the text. */
static void check_failed_parse(const tft_problem *p, int rc, size_t err_line,
                               const char *text, size_t size)
{
    size_t n = 1, m = 1;
    FZ_REQUIRE(rc == TFT_ERR_PARSE || rc == TFT_ERR_NONFINITE ||
               rc == TFT_ERR_ZERO_LENGTH || rc == TFT_ERR_OUT_OF_RANGE);
    FZ_REQUIRE(tft_point_count(p, &n) == TFT_OK && n == 0);
    FZ_REQUIRE(tft_line_count(p, &m) == TFT_OK && m == 0);
    FZ_REQUIRE(err_line >= 1 && err_line <= fz_count_lines(text, size));
}

static void solve_and_refine(tft_problem *p)
{
    fz_state st = {FZ_NO, FZ_NO, FZ_NO, NULL}; /* malloc: never refuses */
    int rc = tft_solve(p);
    fz_check_call(p, rc);
    FZ_REQUIRE(rc == TFT_OK || rc == TFT_ERR_TOO_FEW ||
               rc == TFT_ERR_COINCIDENT || rc == TFT_ERR_COLLINEAR ||
               rc == TFT_ERR_DEGENERATE || rc == TFT_ERR_LAPACK ||
               rc == TFT_ERR_PLANAR || rc == TFT_ERR_CONCURRENT ||
               rc == TFT_ERR_COINCIDENT_CENTRES);
    st.solved = st.has_linear = rc == TFT_OK ? FZ_YES : FZ_NO;
    fz_check_results(p, &st);
    if (rc != TFT_OK)
        return;
    rc = tft_refine(p);
    fz_check_call(p, rc);
    FZ_REQUIRE(rc == TFT_OK || rc == TFT_ERR_DEGENERATE ||
               rc == TFT_ERR_LAPACK);
    st.refined = rc == TFT_OK ? FZ_YES : FZ_NO;
    fz_check_results(p, &st);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *text = size ? (const char *)data : "";
    fz_alloc a;
    tft_problem *p = NULL;
    size_t err_line = 12345, n = 0, m = 0, np, nl;
    int rc;
    fz_alloc_init(&a, -1, 0);
    FZ_REQUIRE(tft_problem_create_with(fz_alloc_fn, &a, &p) == TFT_OK);
    set_options(p, size);
    rc = tft_add_text(p, text, size, &err_line);
    fz_check_call(p, rc);
    if (rc != TFT_OK) {
        check_failed_parse(p, rc, err_line, text, size);
    } else {
        fz_count_records(text, size, &np, &nl);
        FZ_REQUIRE(err_line == 0);
        FZ_REQUIRE(tft_point_count(p, &n) == TFT_OK && n == np);
        FZ_REQUIRE(tft_line_count(p, &m) == TFT_OK && m == nl);
        solve_and_refine(p);
    }
    tft_problem_destroy(p);
    FZ_REQUIRE(a.live == 0 && a.blocks == 0);
    return 0;
}
