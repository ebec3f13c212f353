/* option_table.h - the one table of the options (option_table.c): key,
 * name, type, range, default, where the value lives, value names, help.
 * tft_set_option / tft_get_option, the tft_option_* functions (and
 * through them the CLI and the bindings) and the defaults of a new
 * handle all read it. */
#ifndef TFT_API_OPTION_TABLE_H
#define TFT_API_OPTION_TABLE_H

#include "api/handle.h"

typedef struct tfti_option_def {
    int key;
    const char *name;
    int type;                  /* TFT_OPTION_* */
    int flags;                 /* TFT_OPTION_MIN_EXCLUDED, _MIN_OR_MAX,
                                  TFTI_OPTION_FULL */
    double min, max, def;
    size_t offset;             /* of the int or double in tft_problem */
    const char *const *values; /* enum: names of min .. max, else NULL */
    const char *help;
} tfti_option_def;

/* The option's feature is left out of the minimal core (src/minimal.txt),
 * which takes its default value only (TFT_OPTION_DEFAULT_ONLY there). */
#define TFTI_OPTION_FULL 0x100

/* The entry of key, or NULL. */
const tfti_option_def *tfti_option_find(int key);
int tfti_option_count(void);

#endif
