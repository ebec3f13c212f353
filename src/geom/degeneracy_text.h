/* degeneracy_text.h - bounded message building without stdio. */
#ifndef TFT_GEOM_DEGENERACY_TEXT_H
#define TFT_GEOM_DEGENERACY_TEXT_H

#include <stddef.h>

/* Append s / the number v (3 significant digits, "1.23e-04") to buf of
 * cap bytes at offset at; returns the new offset, buf stays terminated. */
size_t tfti_text_put(char *buf, size_t cap, size_t at, const char *s);
size_t tfti_text_num(char *buf, size_t cap, size_t at, double v);

#endif
