/*
 * tfiles.h - file access for the data-driven tests (POSIX).
 */
#ifndef TFT_TEST_TFILES_H
#define TFT_TEST_TFILES_H

#include <stddef.h>

/* Whole file in a malloc'd, NUL-terminated buffer (*len bytes without the
 * NUL), or NULL. */
char *tf_read_file(const char *path, size_t *len);
/* Make TFT_VECTORS_DIR absolute in the environment (a relative value is
 * taken relative to the project source tree, the clone, when it exists
 * there, else to the working directory), so forked tests agree on it. */
void tf_resolve_vectors_dir(void);
/* The vectors folder, or NULL (with a note on stdout) to skip. */
const char *tf_vectors_dir(void);

#endif
