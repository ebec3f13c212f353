/* fuzz_text.c - what a correspondence text that parsed must have held,
 * counted without the library's parser. */
#include "fuzz_common.h"

void fz_count_records(const char *text, size_t len, size_t *np, size_t *nl)
{
    int first = 1; /* no non-blank character yet on this line */
    *np = *nl = 0;
    for (size_t i = 0; i < len; i++) {
        char c = text[i];
        if (c == '\n' || c == '\r') { /* LF, CRLF or CR ends a line */
            first = 1;
        } else if (first && c != ' ' && c != '\t') {
            *np += c == 'p';
            *nl += c == 'l';
            first = 0;
        }
    }
}

size_t fz_count_lines(const char *text, size_t len)
{
    size_t n = 1;
    for (size_t i = 0; i < len; i++) /* LF, CRLF (once) or CR */
        n += text[i] == '\n' ||
             (text[i] == '\r' && (i + 1 == len || text[i + 1] != '\n'));
    return n;
}
