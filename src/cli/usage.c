/*
 * usage.c - the usage and help texts. The library options' lines are
 * generated from the library's option table, so they cannot drift from
 * what tft_set_option accepts.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"

/* "N", "X" or "a|b|c": the argument an option takes. */
static void argument(int key, char *buf, size_t size)
{
    int type = 0;
    double lo = 0, hi = 0;
    size_t at = 0;
    tft_option_info(key, NULL, &type, NULL, &lo, &hi, NULL);
    if (type == TFT_OPTION_INT) {
        snprintf(buf, size, "N");
        return;
    }
    if (type == TFT_OPTION_REAL) {
        snprintf(buf, size, "X");
        return;
    }
    buf[0] = '\0';
    for (int v = (int)lo; v <= (int)hi && at < size; v++)
        at += (size_t)snprintf(buf + at, size - at, "%s%s", v > lo ? "|" : "",
                               tft_option_value_name(key, v));
}

/* "4", "1e-12" or "recompute": the default as the user would type it. */
static void default_text(int key, char *buf, size_t size)
{
    int type = 0;
    double d = 0;
    tft_option_info(key, NULL, &type, NULL, NULL, NULL, &d);
    if (type == TFT_OPTION_ENUM)
        snprintf(buf, size, "%s", tft_option_value_name(key, (int)d));
    else
        snprintf(buf, size, "%.6g", d);
}

#define LEFT 29  /* column of the help text */
#define WIDTH 78 /* right margin */

/* text from column LEFT, wrapped at WIDTH; col is where the cursor is. */
static void wrapped(FILE *f, const char *text, int col)
{
    while (*text) {
        const char *end = text;
        while (*end && *end != ' ')
            end++;
        int len = (int)(end - text);
        if (col > LEFT && col + 1 + len > WIDTH) {
            fprintf(f, "\n%*s", LEFT, "");
            col = LEFT;
        } else if (col > LEFT) {
            fputc(' ', f);
            col++;
        }
        fprintf(f, "%.*s", len, text);
        col += len;
        text = *end ? end + 1 : end;
    }
    fputc('\n', f);
}

void cli_print_options(FILE *f, int robust)
{
    for (int key = 1; key <= tft_option_count(); key++) {
        const char *name = NULL;
        char flag[64], arg[64], def[32], left[140], help[400];
        tft_option_info(key, &name, NULL, NULL, NULL, NULL, NULL);
        if ((strncmp(name, "ransac_", 7) == 0) != robust)
            continue;
        cli_option_flag(key, flag, sizeof flag);
        argument(key, arg, sizeof arg);
        default_text(key, def, sizeof def);
        int col = snprintf(left, sizeof left, "  %s %s", flag, arg);
        fputs(left, f);
        if (col >= LEFT - 1) {
            fprintf(f, "\n%*s", LEFT, "");
        } else {
            fprintf(f, "%*s", LEFT - col, "");
        }
        snprintf(help, sizeof help, "%s (default %s)", tft_option_help(key),
                 def);
        wrapped(f, help, LEFT);
    }
}
