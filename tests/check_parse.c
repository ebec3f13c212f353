/*
 * check_parse.c - tft_add_text: the DESIGN.md correspondence format, exact
 * values, all-or-nothing on error, and the right 1-based line number.
 */
#include <locale.h>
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
    int code;        /* expected status */
    size_t line;
    const char *why; /* in the message, or NULL */
} bad_text;

static const bad_text bad_texts[] = {
    {"p 1 2 3 4 5 6\np 1 2 3 x 5 6\n", TFT_ERR_PARSE, 2,
     "not a decimal number"},
    {"p 1 2 3 4 5\n", TFT_ERR_PARSE, 1, "too few numbers: 'p' takes 6"},
    {"\n\np 1 2 3 4 5 6 7\n", TFT_ERR_PARSE, 3,
     "too many numbers: 'p' takes 6"},
    {"# c\nq 1 2 3 4 5 6\n", TFT_ERR_PARSE, 2, "expected 'p'"},
    {"p 1 2 3 4 5 6\nl 1 2 3 4 5 6 7 8 9 10 11\n", TFT_ERR_PARSE, 2,
     "'l' takes 12"},
    {"l 1 2 3 4 5 6 7 8 9 10 11 12 13\n", TFT_ERR_PARSE, 1, "'l' takes 12"},
    {"p 1 2 3 4 5 6junk\n", TFT_ERR_PARSE, 1, "not a decimal number"},
    {"p1 2 3 4 5 6 7\n", TFT_ERR_PARSE, 1, NULL},
    {"p 1 2 3 4 5 6\n# x\n\nP 1 2 3 4 5 6\n", TFT_ERR_PARSE, 4, NULL},
    {"p 1 2 3 4 5 6\nl 1 1 1 1 5 6 7 8 9 10 11 12\n", TFT_ERR_ZERO_LENGTH, 2,
     "segment endpoints coincide"},
    {"p 1 2 3 4 5 6\n\n\np 1 2 nan 4 5 6\n", TFT_ERR_PARSE, 4,
     "not a decimal number"},
    {"p 1 2 3 4 5 6\np 1 2 3 4 5 inf\n", TFT_ERR_PARSE, 2,
     "not a decimal number"},
    /* hex floats are not the format's numbers (strtod would read 8) */
    {"p 0x1p3 2 3 4 5 6\n", TFT_ERR_PARSE, 1, "not a decimal number"},
    {"p 0x10 2 3 4 5 6\n", TFT_ERR_PARSE, 1, "not a decimal number"},
    /* values a double cannot hold, not silently Inf or 0 */
    {"p 1 2 3 4 5 6\np 1e400 2 3 4 5 6\n", TFT_ERR_PARSE, 2,
     "number too large for a double"},
    {"p 1 -2e999 3 4 5 6\n", TFT_ERR_PARSE, 1, "too large"},
    {"p 1e-400 2 3 4 5 6\n", TFT_ERR_PARSE, 1,
     "number too small for a double"},
    {"p 1e-310 2 3 4 5 6\n", TFT_ERR_PARSE, 1, "too small"},
    /* a double, but beyond the coordinates the pipeline can take */
    {"p 1 2 3 4 5 6\np 1e200 2 3 4 5 6\n", TFT_ERR_OUT_OF_RANGE, 2,
     "coordinate beyond +-1e100 px"},
    /* locale separators and stray signs */
    {"p 1,5 2 3 4 5 6\n", TFT_ERR_PARSE, 1, "not a decimal number"},
    {"p . 2 3 4 5 6\n", TFT_ERR_PARSE, 1, "not a decimal number"},
    {"p 1e 2 3 4 5 6\n", TFT_ERR_PARSE, 1, "not a decimal number"},
    {"p +-1 2 3 4 5 6\n", TFT_ERR_PARSE, 1, "not a decimal number"},
    /* CR-only line endings count lines too */
    {"p 1 2 3 4 5 6\rp 1 2 3 4 5\r", TFT_ERR_PARSE, 2, "too few"},
    {"p 1 2 3 4 5 6\r\n\r\np 1 2 3 x 5 6\r\n", TFT_ERR_PARSE, 3, NULL},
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
    ck_assert_msg(rc == b->code, "'%s': %d, want %d", b->text, rc, b->code);
    ck_assert_msg(line == b->line, "'%s': line %zu, want %zu", b->text, line,
                  b->line);
    ck_assert(tft_errmsg(p)[0] != '\0');
    ck_assert_msg(!b->why || strstr(tft_errmsg(p), b->why),
                  "'%s': message '%s' lacks '%s'", b->text, tft_errmsg(p),
                  b->why);
    assert_counts(p, 1, 0);
    /* err_line may be NULL */
    ck_assert_int_eq(tft_add_text(p, b->text, strlen(b->text), NULL), rc);
    assert_counts(p, 1, 0);
    tft_problem_destroy(p);
}
END_TEST

/* Files written on old Macs end lines with CR alone; CR LF and LF mix. */
START_TEST(test_line_endings)
{
    static const char cr[] = "# cr only\rp 1 2 3 4 5 6\rp 7 8 9 10 11 12\r"
                             "l 1 2 3 4 5 6 7 8 9 10 11 12";
    static const char mixed[] = "p 1 2 3 4 5 6\r\np 7 8 9 10 11 12\n"
                                "\r\rl 1 2 3 4 5 6 7 8 9 10 11 12\r\n";
    tft_problem *p = fresh();
    ck_assert_int_eq(tft_add_text(p, cr, sizeof cr - 1, NULL), TFT_OK);
    assert_counts(p, 2, 1);
    ck_assert(p->pts[11] == 12.0 && p->lines[0].ends[2][3] == 12.0);
    ck_assert_int_eq(tft_add_text(p, mixed, sizeof mixed - 1, NULL), TFT_OK);
    assert_counts(p, 4, 2);
    tft_problem_destroy(p);
}
END_TEST

/* Numbers in the format's one notation: every spelling strtod reads in
 * the C locale and the format allows, exactly as strtod reads it. */
START_TEST(test_number_forms)
{
    static const char t[] = "p 1. .5 -0.25 +3 1E2 -4.5e-1\n";
    tft_problem *p = fresh();
    ck_assert_int_eq(tft_add_text(p, t, sizeof t - 1, NULL), TFT_OK);
    ck_assert(p->pts[0] == 1.0 && p->pts[1] == 0.5 && p->pts[2] == -0.25 &&
              p->pts[3] == 3.0 && p->pts[4] == 100.0 && p->pts[5] == -0.45);
    tft_problem_destroy(p);
}
END_TEST

/* A caller whose locale writes decimal commas (LC_NUMERIC de_DE) still
 * reads the format's decimal points, bit for bit as in the C locale. CI
 * installs the locale (.ci/setup); without it the test says so, and fails
 * when TFT_REQUIRE_LOCALE is set. */
START_TEST(test_decimal_comma_locale)
{
    static const char t[] = "p 0.1 1234.5678 3.25e-3 4 5.5 6\n"
                            "l 0.5 1.5 2.5 3.5 4.5 5.5 6.5 7.5 8.5 9.5 10.5 "
                            "11.75\n";
    tft_problem *c = fresh(), *d = fresh();
    ck_assert_int_eq(tft_add_text(c, t, sizeof t - 1, NULL), TFT_OK);
    if (!setlocale(LC_ALL, "de_DE.UTF-8") && !setlocale(LC_ALL, "de_DE.utf8")) {
        ck_assert_msg(!getenv("TFT_REQUIRE_LOCALE"),
                      "locale de_DE.UTF-8 missing (TFT_REQUIRE_LOCALE set)");
        printf("NOTE: locale de_DE.UTF-8 missing: decimal-comma test "
               "skipped\n");
    } else {
        ck_assert_str_eq(localeconv()->decimal_point, ",");
        ck_assert_int_eq(tft_add_text(d, t, sizeof t - 1, NULL), TFT_OK);
        ck_assert(memcmp(c->pts, d->pts, 6 * sizeof(double)) == 0);
        ck_assert(memcmp(c->lines, d->lines, sizeof(tfti_line)) == 0);
        /* and the comma form is not silently half-read */
        ck_assert_int_eq(tft_add_text(d, "p 0,1 2 3 4 5 6\n", 16, NULL),
                         TFT_ERR_PARSE);
        setlocale(LC_ALL, "C");
    }
    tft_problem_destroy(c);
    tft_problem_destroy(d);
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
    tcase_add_test(tc, test_line_endings);
    tcase_add_test(tc, test_number_forms);
    tcase_add_test(tc, test_decimal_comma_locale);
    tcase_add_loop_test(tc, test_bad_text, 0,
                        (int)(sizeof bad_texts / sizeof bad_texts[0]));
    suite_add_tcase(s, tc);
    return s;
}
