/* version.c - lets callers check that header and library match. */
#include "api/handle.h"

const char *tft_version(void) { return TFT_VERSION_STRING; }

int tft_version_number(void) { return TFT_VERSION_NUMBER; }

int tft_abi_version(void) { return TFT_ABI_VERSION; }
