/*
 * output.c - closing output streams so that a full disk or a closed pipe
 * is an error (exit 1), not a silently truncated result.
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"

int cli_close(FILE *f)
{
    int bad = ferror(f);
    int e = errno;
    if (fclose(f) != 0)
        return -1;
    if (bad) {
        errno = e ? e : EIO;
        return -1;
    }
    return 0;
}

int cli_finish_stdout(void)
{
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "tft: writing standard output: %s\n",
                strerror(errno ? errno : EIO));
        return CLI_FAIL;
    }
    return CLI_OK;
}
