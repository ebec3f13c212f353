/* status.c - the public face of the status table (base/status.c) and of
 * the per-handle message. */
#include "api/handle.h"

const char *tft_strerror(int code)
{
    const char *s = tfti_status_text(code);
    return s ? s : "unknown status code";
}

int tft_status_base(int code)
{
    return tfti_status_family(code);
}

const char *tft_errmsg(const tft_problem *p)
{
    if (!p)
        return "no handle (NULL)";
    if (p->magic != TFTI_MAGIC)
        return tfti_status_text(TFT_ERR_MISUSE);
    return p->msg.text;
}
