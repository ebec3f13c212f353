/*
 * vgg_triples.c - libtrifocal on real data: every triple of consecutive
 * views of the Oxford VGG multi-view sets, linear and refined residuals
 * against the residual of the reference cameras and structure.
 *
 *   vgg_triples [options] [DATA_DIR [SET...]]   (default: $TFT_DATA_DIR)
 *
 * The sets are found by their files (discover.c): every folder in VGG
 * format, whatever its name. Exit status: 0 all triples pass, 1 some
 * triple fails, 2 no set found or unreadable data, 64 bad usage.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "report.h"

static void usage(FILE *f, const char *argv0)
{
    fprintf(f,
        "usage: %s [options] [DATA_DIR [SET...]]\n\n"
        "Runs libtrifocal (linear solution, then refinement) on every triple\n"
        "of consecutive views of each set in DATA_DIR (default: the\n"
        "environment's TFT_DATA_DIR; every set in VGG format found there\n"
        "or in its folders, or the SETs named) on the points and lines\n"
        "matched in all three views, and prints the point and line RMS\n"
        "residuals next to those of the reference cameras and 3D structure.\n"
        "Fails if a solve or refinement fails or a refined cost (sum of\n"
        "squares over points and line endpoints) exceeds the reference's.\n\n"
        "  --max-iterations N  refinement iteration limit (default: the\n"
        "                      library's, 100)\n"
        "  --linear-factor F   also fail if the linear combined RMS exceeds\n"
        "                      F times the refined one\n"
        "  --from-reference    also refine from the reference solution\n"
        "  --per-view          reference residuals of each view\n"
        "  --lines-only        the lines alone, without the points (triples\n"
        "                      with at least 14 lines; 13 give no redundancy)\n\n"
        "Data: Visual Geometry Group, University of Oxford, VGG Multiview\n"
        "Dataset, http://www.robots.ox.ac.uk/~vgg/data/data-mview.html\n"
        "(not distributed with libtrifocal).\n", argv0);
}

/* Options into o; returns the index of DATA_DIR (argc if absent), 0 for
 * --help, -1 bad. */
static int parse_args(int argc, char **argv, vgg_options *o)
{
    int i;
    memset(o, 0, sizeof *o);
    for (i = 1; i < argc && strncmp(argv[i], "--", 2) == 0; i++) {
        if (strcmp(argv[i], "--help") == 0)
            return 0;
        else if (strcmp(argv[i], "--from-reference") == 0)
            o->from_reference = 1;
        else if (strcmp(argv[i], "--per-view") == 0)
            o->per_view = 1;
        else if (strcmp(argv[i], "--lines-only") == 0)
            o->lines_only = 1;
        else if (strcmp(argv[i], "--linear-factor") == 0 && i + 1 < argc &&
                 (o->linear_factor = atof(argv[i + 1])) > 0)
            i++;
        else if (strcmp(argv[i], "--max-iterations") == 0 && i + 1 < argc &&
                 (o->max_iterations = atoi(argv[i + 1])) > 0)
            i++;
        else
            return -1;
    }
    return i;
}

/* Every consecutive triple of s; returns the number that failed. */
static int run_set(const vgg_set *s, const vgg_options *o, vgg_summary *sum)
{
    int failed = 0;
    for (int v0 = 0; v0 + 2 < s->nviews; v0++) {
        vgg_triple t;
        vgg_result r;
        if (vgg_triple_build(s, v0, &t) != 0) {
            fprintf(stderr, "%s: out of memory\n", s->info->name);
            return failed + 1;
        }
        if (o->lines_only && t.m < 14) {
            vgg_triple_free(&t);
            continue;
        }
        if (o->lines_only)
            t.n = 0; /* the arrays stay; vgg_triple_free needs no count */
        vgg_run_triple(&t, o, &r);
        failed += !vgg_report_row(s, &t, &r, o, sum);
        if (o->per_view)
            vgg_report_views(s, &t);
        vgg_triple_free(&t);
    }
    return failed;
}

/* The sets named after DATA_DIR among those found, or all of them; -1
 * for a name that is not a set there. */
static int select_sets(int argc, char **argv, int first,
                       const vgg_set_info *found, int count,
                       const vgg_set_info **info)
{
    int n = 0;
    for (int i = first + 1; i < argc && n < VGG_MAX_SETS; i++) {
        int k = 0;
        while (k < count && strcmp(found[k].name, argv[i]) != 0)
            k++;
        if (k == count) {
            fprintf(stderr, "no set %s in VGG format in the data folder\n",
                    argv[i]);
            return -1;
        }
        info[n++] = &found[k];
    }
    for (int k = 0; n == 0 && k < count; k++)
        info[k] = &found[k];
    return n ? n : count;
}

/* Load every set first; the number unreadable. */
static int load_all(const char *dir, const vgg_set_info **info, int n,
                    vgg_set *sets)
{
    static char err[VGG_MAX_SETS][4352];
    int bad = 0;
    for (int i = 0; i < n; i++)
        if (vgg_set_load(dir, info[i], &sets[i], err[i], sizeof err[i])) {
            fprintf(stderr, "%s: %s\n", info[i]->name, err[i]);
            bad++;
        }
    return bad;
}

/* The sets of dir; 0 after saying why there are none. */
static int find(const char *dir, vgg_set_info *found)
{
    int count = vgg_find_sets(dir, found, VGG_MAX_SETS);
    if (count < 0)
        fprintf(stderr, "data folder %s cannot be read\n", dir);
    else if (count == 0)
        fprintf(stderr, "no set in VGG format (NNN.P and NNN.corners files) "
                "in %s or its folders\n", dir);
    return count > 0 ? count : 0;
}

int main(int argc, char **argv)
{
    static vgg_set_info found[VGG_MAX_SETS];
    const vgg_set_info *info[VGG_MAX_SETS];
    static vgg_set sets[VGG_MAX_SETS];
    vgg_options o;
    vgg_summary sum = {0};
    int first = parse_args(argc, argv, &o), n, failed = 0, bad;
    const char *dir = first > 0 && first < argc ? argv[first]
                                                : getenv("TFT_DATA_DIR");

    if (first <= 0 || !dir) {
        usage(first ? stderr : stdout, argv[0]);
        return first ? 64 : 0;
    }
    int count = find(dir, found);
    if (count == 0)
        return 2;
    if ((n = select_sets(argc, argv, first, found, count, info)) < 0)
        return 64;
    if ((bad = load_all(dir, info, n, sets)) == n)
        return 2;
    vgg_report_header(&o);
    for (int i = 0; i < n; i++)
        if (sets[i].nviews)
            failed += run_set(&sets[i], &o, &sum);
    vgg_report_summary(&sum);
    for (int i = 0; i < n; i++)
        vgg_set_free(&sets[i]);
    return bad ? 2 : failed ? 1 : 0;
}
