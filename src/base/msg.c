/* msg.c - failure messages, built without stdio (the core has no I/O). */
#include <string.h>
#include "base/base.h"

int tfti_fail(tfti_msg *m, int code, const char *what)
{
    const char *s = tfti_status_text(code);
    size_t at;
    if (!m)
        return code;
    at = tfti_text_put(m->text, TFTI_MSG_SIZE, 0, s ? s : "unknown status");
    if (what && *what) {
        at = tfti_text_put(m->text, TFTI_MSG_SIZE, at, ": ");
        tfti_text_put(m->text, TFTI_MSG_SIZE, at, what);
    }
    return code;
}

int tfti_fail_at(tfti_msg *m, int code, const char *what, const char *noun,
                 size_t index)
{
    size_t at;
    tfti_fail(m, code, what);
    if (!m)
        return code;
    at = strlen(m->text);
    at = tfti_text_put(m->text, TFTI_MSG_SIZE, at, " (");
    at = tfti_text_put(m->text, TFTI_MSG_SIZE, at, noun);
    at = tfti_text_put(m->text, TFTI_MSG_SIZE, at, " ");
    at = tfti_text_uint(m->text, TFTI_MSG_SIZE, at, index);
    tfti_text_put(m->text, TFTI_MSG_SIZE, at, ")");
    return code;
}
