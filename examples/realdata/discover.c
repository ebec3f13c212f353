/*
 * discover.c - find the sets of a data folder by their files, so that any
 * set in VGG format is read, whatever its name: a set is a folder holding
 * PREFIX + NNN.P cameras and PREFIX + NNN.corners (NNN three digits; the
 * prefix is "house.", "bt.", "" ... as the files say).
 */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "dataset.h"

static int is_file(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

static int is_dir(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

/* PREFIX of a file name PREFIX + NNN.P into prefix; 0 if not one. */
static int camera_prefix(const char *name, char *prefix, size_t size)
{
    size_t n = strlen(name);
    if (n < 5 || strcmp(name + n - 2, ".P") != 0 || n - 5 >= size)
        return 0;
    for (size_t k = n - 5; k < n - 2; k++)
        if (name[k] < '0' || name[k] > '9')
            return 0;
    memcpy(prefix, name, n - 5);
    prefix[n - 5] = '\0';
    return 1;
}

/* The set of folder (below dir), if it is one: its prefix from a camera
 * file that has a corners file beside it. */
static int set_of(const char *dir, const char *folder, vgg_set_info *out)
{
    char path[4096];
    struct dirent *e;
    int found = 0;
    snprintf(path, sizeof path, "%s/%s", dir, folder);
    DIR *d = opendir(path);
    if (!d)
        return 0;
    while (!found && (e = readdir(d)) != NULL) {
        char corners[8192];
        size_t n = strlen(e->d_name);
        if (!camera_prefix(e->d_name, out->prefix, sizeof out->prefix))
            continue;
        snprintf(corners, sizeof corners, "%s/%.*s.corners", path,
                 (int)(n - 2), e->d_name);
        found = is_file(corners);
    }
    closedir(d);
    return found;
}

static int by_name(const void *a, const void *b)
{
    return strcmp(((const vgg_set_info *)a)->name,
                  ((const vgg_set_info *)b)->name);
}

/* The last path component of dir, for the name of a set that is dir. */
static void base_name(const char *dir, char *out, size_t size)
{
    size_t n = strlen(dir);
    while (n > 1 && dir[n - 1] == '/')
        n--;
    size_t k = n;
    while (k > 0 && dir[k - 1] != '/')
        k--;
    snprintf(out, size, "%.*s", (int)(n - k), dir + k);
}

int vgg_find_sets(const char *dir, vgg_set_info *out, int max)
{
    struct dirent *e;
    int n = 0;
    if (!is_dir(dir))
        return -1;
    if (max > 0 && set_of(dir, ".", &out[0])) {
        snprintf(out[0].folder, sizeof out[0].folder, ".");
        base_name(dir, out[0].name, sizeof out[0].name);
        return 1;
    }
    DIR *d = opendir(dir);
    if (!d)
        return -1;
    while (n < max && (e = readdir(d)) != NULL) {
        if (e->d_name[0] == '.' || strlen(e->d_name) >= sizeof out->folder)
            continue;
        if (!set_of(dir, e->d_name, &out[n]))
            continue;
        snprintf(out[n].folder, sizeof out[n].folder, "%s", e->d_name);
        snprintf(out[n].name, sizeof out[n].name, "%s", e->d_name);
        n++;
    }
    closedir(d);
    qsort(out, (size_t)n, sizeof *out, by_name);
    return n;
}
