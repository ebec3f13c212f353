/*
 * check_files.c - large-file support of the test programs (the top
 * CMakeLists.txt compiles everything with _FILE_OFFSET_BITS=64). An input
 * file over 2 GiB (sparse: a correspondence file followed by a hole) is
 * listed with readdir, measured with stat and fseeko/ftello, and its
 * first bytes are read back, parsed and solved. On a 32-bit target built
 * without large-file support, readdir fails with EOVERFLOW where the
 * directory offsets are 64-bit (ext4 read through qemu-user on a 64-bit
 * host, XFS, NFS), and stat and ftello fail with EOVERFLOW on the file.
 * The file lives in a new folder under $TMPDIR (else /tmp); the hole
 * takes no disk space on the usual file systems (ext4, tmpfs, XFS, btrfs).
 */
#include <dirent.h>
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>
#include "suites.h"
#include "tscene.h"
#include "trifocal.h"

#define N_POINTS 12
/* 2 GiB + 64 KiB: past what a 32-bit off_t holds. */
#define BIG_SIZE (((int64_t)1 << 31) + 65536)

/* The correspondence file of a 12-point exact scene into f; its length. */
static long write_points(FILE *f)
{
    tfs_scene s;
    long len = 0;
    ts_scene(&s, N_POINTS, 0, 31);
    for (size_t i = 0; i < s.n_points; i++) {
        const double *x = s.pts + 6 * i;
        int w = fprintf(f, "p %.17g %.17g %.17g %.17g %.17g %.17g\n", x[0],
                        x[1], x[2], x[3], x[4], x[5]);
        if (w < 0) {
            len = -1;
            break;
        }
        len += w;
    }
    tfs_scene_free(&s);
    return len;
}

/* Whether readdir lists name in dir; *err: errno of a failed listing. */
static int listed(const char *dir, const char *name, int *err)
{
    DIR *dp = opendir(dir);
    struct dirent *d;
    int found = 0;
    *err = 0;
    if (!dp) {
        *err = errno;
        return 0;
    }
    errno = 0;
    while ((d = readdir(dp)) != NULL)
        if (!strcmp(d->d_name, name))
            found = 1;
    *err = errno;
    closedir(dp);
    return found;
}

START_TEST(test_large_input_file)
{
    const char *tmp = getenv("TMPDIR");
    char dir[4096], path[4096 + 16], *text = NULL;
    int found = 0, list_err = 0, stat_err = 0, tell_err = 0, big = 0, rc;
    long len = -1;
    off_t end = -1;
    struct stat st;
    size_t got = 0, n = 0, line = 0;
    tft_problem *p = NULL;
    FILE *f;

    if (!tmp || !*tmp)
        tmp = "/tmp";
    snprintf(dir, sizeof dir, "%s/tftfiles.XXXXXX", tmp);
    ck_assert_msg(mkdtemp(dir) != NULL, "mkdtemp %s: %s", dir,
                  strerror(errno));
    snprintf(path, sizeof path, "%s/big.txt", dir);
    f = fopen(path, "w+b");
    if (f && (len = write_points(f)) > 0 && fflush(f) == 0) {
        /* the folder, then (where off_t can hold it) the 2 GiB file */
        found = listed(dir, "big.txt", &list_err);
        big = sizeof(off_t) >= 8 &&
              ftruncate(fileno(f), (off_t)BIG_SIZE) == 0;
    }
    if (big) {
        if (stat(path, &st) != 0)
            stat_err = errno;
        errno = 0;
        if (fseeko(f, 0, SEEK_END) != 0 || (end = ftello(f)) < 0)
            tell_err = errno;
        text = malloc((size_t)len + 1);
        if (text && fseeko(f, 0, SEEK_SET) == 0)
            got = fread(text, 1, (size_t)len, f);
    }
    if (f)
        fclose(f);
    remove(path);
    rmdir(dir);

    ck_assert_msg(len > 0, "cannot write %s", path);
    ck_assert_msg(found && list_err == 0, "readdir %s: big.txt %s (%s)", dir,
                  found ? "listed" : "not listed", strerror(list_err));
    ck_assert_msg(sizeof(off_t) >= 8,
                  "off_t has %zu bytes: built without _FILE_OFFSET_BITS=64",
                  sizeof(off_t));
    ck_assert_msg(big, "cannot extend %s to %lld bytes", path,
                  (long long)BIG_SIZE);
    ck_assert_msg(stat_err == 0, "stat %s: %s", path, strerror(stat_err));
    ck_assert_msg((int64_t)st.st_size == BIG_SIZE, "stat: size %lld",
                  (long long)st.st_size);
    ck_assert_msg(tell_err == 0 && (int64_t)end == BIG_SIZE,
                  "fseeko/ftello to the end: %lld (%s)", (long long)end,
                  strerror(tell_err));
    ck_assert_msg(text && got == (size_t)len, "read back %zu of %ld bytes",
                  got, len);

    /* The head of the file is a correspondence file like any other (the
     * minimal core has no text parser). */
    ck_assert_int_eq(tft_problem_create(&p), TFT_OK);
    rc = tft_add_text(p, text, got, &line);
    if (!TS_FULL) {
        ck_assert_int_eq(rc, TFT_ERR_UNSUPPORTED);
        tft_problem_destroy(p);
        free(text);
        return;
    }
    ck_assert_msg(rc == TFT_OK, "add_text, line %zu: %s", line,
                  tft_errmsg(p));
    ck_assert_int_eq(tft_point_count(p, &n), TFT_OK);
    ck_assert_uint_eq(n, N_POINTS);
    ts_solve(p);
    tft_problem_destroy(p);
    free(text);
}
END_TEST

Suite *files_suite(void)
{
    Suite *s = suite_create("files");
    TCase *tc = tcase_create("large files");
    tcase_set_timeout(tc, TFT_TEST_TIMEOUT);
    tcase_add_test(tc, test_large_input_file);
    suite_add_tcase(s, tc);
    return s;
}
