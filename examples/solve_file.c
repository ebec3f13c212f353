/*
 * solve_file.c - solve a correspondence file (DESIGN.md format) and print
 * the three cameras. The library does no I/O: the program reads the file
 * and hands the text to tft_add_text(), which reports the line of an error.
 *
 *   solve_file FILE
 */
#include <stdio.h>
#include <stdlib.h>
#include <trifocal.h>

/* The whole file in a malloc'ed buffer, or NULL. */
static char *read_all(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    char *buf = NULL;
    size_t cap = 0;
    int failed = 0;
    *len = 0;
    if (!f)
        return NULL;
    for (;;) {
        if (*len == cap) {
            size_t ncap = cap ? 2 * cap : 4096;
            char *nb = realloc(buf, ncap);
            if ((failed = !nb))
                break;
            buf = nb;
            cap = ncap;
        }
        *len += fread(buf + *len, 1, cap - *len, f);
        if (*len < cap)
            break;
    }
    if (failed || ferror(f)) {
        free(buf);
        buf = NULL;
    }
    fclose(f);
    return buf;
}

static void print_cameras(const double P[36])
{
    for (int v = 0; v < 3; v++) {
        printf("P%d =\n", v + 1);
        for (int r = 0; r < 3; r++)
            printf("  % .9e % .9e % .9e % .9e\n", P[12 * v + 4 * r],
                   P[12 * v + 4 * r + 1], P[12 * v + 4 * r + 2],
                   P[12 * v + 4 * r + 3]);
    }
}

int main(int argc, char **argv)
{
    tft_problem *p = NULL;
    double P[36];
    size_t len, line = 0;
    char *text;
    int st;

    if (argc != 2) {
        fprintf(stderr, "usage: %s FILE\n", argv[0]);
        return 64;
    }
    if (!(text = read_all(argv[1], &len))) {
        perror(argv[1]);
        return 2;
    }
    st = tft_problem_create(&p);
    if (st == TFT_OK)
        st = tft_add_text(p, text, len, &line);
    if (st == TFT_OK)
        st = tft_solve(p);
    if (st == TFT_OK)
        st = tft_get_cameras(p, P);
    free(text);
    if (st == TFT_OK)
        print_cameras(P);
    else if (line)
        fprintf(stderr, "%s:%zu: %s\n", argv[1], line, tft_errmsg(p));
    else
        fprintf(stderr, "%s: %s\n", argv[1],
                p ? tft_errmsg(p) : tft_strerror(st));
    tft_problem_destroy(p);
    return st == TFT_OK ? 0 : 1;
}
