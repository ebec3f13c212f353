/*
 * tfiles.h - file access for the data-driven tests (POSIX).
 */
#ifndef TFT_TEST_TFILES_H
#define TFT_TEST_TFILES_H

#include <stddef.h>
#include "trifocal.h"

/* Whole file in a malloc'd, NUL-terminated buffer (*len bytes without the
 * NUL), or NULL. */
char *tf_read_file(const char *path, size_t *len);
/* Correspondence text (DESIGN.md: "p" + 6 numbers, "l" + 12, '#'
 * comments) added to p through the array entry points, for a build
 * without tft_add_text (the minimal core); *line gets the 1-based line of
 * a failure. Returns the first failing code, TFT_ERR_PARSE for text it
 * cannot read. */
int tf_add_text(tft_problem *p, const char *text, size_t *line);
/* Make TFT_VECTORS_DIR absolute in the environment (a relative value is
 * taken relative to the project source tree, the clone, when it exists
 * there, else to the working directory), so forked tests agree on it. */
void tf_resolve_vectors_dir(void);
/* The vectors folder, or NULL (with a note on stdout) to skip. */
const char *tf_vectors_dir(void);

#endif
