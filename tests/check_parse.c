/*
 * check_parse.c - tft_add_text: the DESIGN.md correspondence format, exact
 * values, all-or-nothing on error, and the right 1-based line number.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "suites.h"
#include "api/handle.h"
#include "tscene.h"

static tft_problem *fresh(void)
{
    tft_problem *p;
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    return p;
}

static void assert_counts(const tft_problem *p, size_t n, size_t m)
{
    size_t a, b;
    ck_assert_int_eq(tft_point_count(p, &a), TFT_OK);
    ck_assert_int_eq(tft_line_count(p, &b), TFT_OK);
    ck_assert_uint_eq(a, n);
    ck_assert_uint_eq(b, m);
}

START_TEST(test_comments_and_blanks)
{
    static const char t[] =
        "# header comment\n"
        "\n"
        "   \t\n"
        "p 1 2 3 4 5 6\n"
        "  p\t1.5 -2e1  3 4 5 6   # trailing comment\n"
        "# l 1 2 3 4 5 6 7 8 9 10 11 12 (commented out)\n"
        "l 1 2 3 4 5 6 7 8 9 10 11 12\n"
        "p 7 8 9 10 11 12"; /* no final newline */
    tft_problem *p = fresh();
    size_t line = 77;
    ck_assert_int_eq(tft_add_text(p, t, sizeof t - 1, &line), TFT_OK);
    assert_counts(p, 3, 1);
    ck_assert(p->pts[6] == 1.5 && p->pts[7] == -20.0 && p->pts[17] == 12.0);
    ck_assert(p->lines[0].ends[2][3] == 12.0);
    tft_problem_destroy(p);
}
END_TEST

/* len bounds the text: bytes after it are never read. */
START_TEST(test_length_bounds_text)
{
    static const char t[] = "p 1 2 3 4 5 67\np 1 2 3";
    tft_problem *p = fresh();
    ck_assert_int_eq(tft_add_text(p, t, 13, NULL), TFT_OK);
    assert_counts(p, 1, 0);
    ck_assert(p->pts[5] == 6.0);
    tft_problem_destroy(p);
}
END_TEST

/* Scene written with %.17g, parsed, solved: the same bits as adding the
 * arrays directly. */
START_TEST(test_round_trip)
{
    tfs_scene s;
    tft_problem *a, *b;
    char *text = malloc(200000), *w;
    double Ta[27], Tb[27];
    size_t i, k, line;
    ck_assert_ptr_nonnull(text);
    ts_scene(&s, 20, 10, 88);
    w = text;
    for (i = 0; i < s.n_points; i++) {
        w += sprintf(w, "p");
        for (k = 0; k < 6; k++)
            w += sprintf(w, " %.17g", s.pts[6 * i + k]);
        w += sprintf(w, "\n");
    }
    for (i = 0; i < s.n_lines; i++) {
        w += sprintf(w, "l");
        for (k = 0; k < 12; k++)
            w += sprintf(w, " %.17g", s.segs[12 * i + k]);
        w += sprintf(w, "\n");
    }
    a = ts_problem(&s);
    b = fresh();
    ck_assert_int_eq(tft_add_text(b, text, (size_t)(w - text), &line),
                     TFT_OK);
    ck_assert(memcmp(a->pts, b->pts, 120 * sizeof(double)) == 0);
    ts_solve(a);
    ts_solve(b);
    ck_assert_int_eq(tft_get_tensor(a, Ta), TFT_OK);
    ck_assert_int_eq(tft_get_tensor(b, Tb), TFT_OK);
    ck_assert(memcmp(Ta, Tb, sizeof Ta) == 0);
    tft_problem_destroy(a);
    tft_problem_destroy(b);
    tfs_scene_free(&s);
    free(text);
}
END_TEST

typedef struct bad_text {
    const char *text;
    int code;   /* expected status (-1: PARSE or NONFINITE) */
    size_t line;
} bad_text;

static const bad_text bad_texts[] = {
    {"p 1 2 3 4 5 6\np 1 2 3 x 5 6\n", TFT_ERR_PARSE, 2},
    {"p 1 2 3 4 5\n", TFT_ERR_PARSE, 1},
    {"\n\np 1 2 3 4 5 6 7\n", TFT_ERR_PARSE, 3},
    {"# c\nq 1 2 3 4 5 6\n", TFT_ERR_PARSE, 2},
    {"p 1 2 3 4 5 6\nl 1 2 3 4 5 6 7 8 9 10 11\n", TFT_ERR_PARSE, 2},
    {"l 1 2 3 4 5 6 7 8 9 10 11 12 13\n", TFT_ERR_PARSE, 1},
    {"p 1 2 3 4 5 6junk\n", TFT_ERR_PARSE, 1},
    {"p1 2 3 4 5 6 7\n", TFT_ERR_PARSE, 1},
    {"p 1 2 3 4 5 6\n# x\n\nP 1 2 3 4 5 6\n", TFT_ERR_PARSE, 4},
    {"p 1 2 3 4 5 6\nl 1 1 1 1 5 6 7 8 9 10 11 12\n", TFT_ERR_ZERO_LENGTH, 2},
    {"p 1 2 3 4 5 6\n\n\np 1 2 nan 4 5 6\n", -1, 4},
    {"p 1 2 3 4 5 6\np 1 2 3 4 5 inf\n", -1, 2},
};

/* Loop over bad_texts: the code, the line, and nothing added even though
 * earlier lines were valid. */
START_TEST(test_bad_text)
{
    const bad_text *b = &bad_texts[_i];
    tft_problem *p = fresh();
    size_t line = 0;
    int rc;
    ck_assert_int_eq(tft_add_point(p, (const double[6]){1, 2, 3, 4, 5, 6}),
                     TFT_OK);
    rc = tft_add_text(p, b->text, strlen(b->text), &line);
    if (b->code < 0)
        ck_assert_msg(rc == TFT_ERR_PARSE || rc == TFT_ERR_NONFINITE,
                      "'%s': %d", b->text, rc);
    else
        ck_assert_msg(rc == b->code, "'%s': %d, want %d", b->text, rc,
                      b->code);
    ck_assert_msg(line == b->line, "'%s': line %zu, want %zu", b->text, line,
                  b->line);
    ck_assert(tft_errmsg(p)[0] != '\0');
    assert_counts(p, 1, 0);
    /* err_line may be NULL */
    ck_assert_int_eq(tft_add_text(p, b->text, strlen(b->text), NULL), rc);
    assert_counts(p, 1, 0);
    tft_problem_destroy(p);
}
END_TEST

Suite *parse_suite(void)
{
    Suite *s = suite_create("parse");
    TCase *tc = tcase_create("text");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_test(tc, test_comments_and_blanks);
    tcase_add_test(tc, test_length_bounds_text);
    tcase_add_test(tc, test_round_trip);
    tcase_add_loop_test(tc, test_bad_text, 0,
                        (int)(sizeof bad_texts / sizeof bad_texts[0]));
    suite_add_tcase(s, tc);
    return s;
}
