/*
 * demo.c - 'tft demo': build the synthetic scene, solve it, print it.
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include "demo.h"

static int make_scene(tfs_scene *s, const demo_opts *o)
{
    int rc;
    memset(s, 0, sizeof *s);
    if (o->house)
        rc = tfs_scene_house(s, (uint64_t)o->seed);
    else
        rc = tfs_scene_random(s, (size_t)o->points, (size_t)o->lines,
                              (uint64_t)o->seed);
    if (rc != 0) {
        fputs("tft: demo: cannot generate the scene (out of memory)\n",
              stderr);
        return CLI_FAIL;
    }
    if (o->noise > 0)
        tfs_scene_add_noise(s, o->noise, (uint64_t)o->seed);
    return CLI_OK;
}

static int add_scene(tft_problem *p, const tfs_scene *s)
{
    int st = tft_add_points(p, s->pts, s->n_points);
    if (st == TFT_OK)
        st = tft_add_lines(p, s->segs, s->n_lines);
    return st == TFT_OK ? CLI_OK : cli_report(p, "demo", st);
}

static int show(const tft_problem *p, const demo_opts *o,
                const tfs_scene *s, const cli_result *r, const char *desc)
{
    if (o->solve.ply && cli_write_ply(o->solve.ply, r) != 0) {
        fprintf(stderr, "tft: %s: %s\n", o->solve.ply, strerror(errno));
        return CLI_FAIL;
    }
    if (o->json)
        cli_json_result(stdout, p, r, desc, &o->solve);
    else
        demo_print(stdout, p, s, r, desc);
    return cli_finish_stdout();
}

static int solve_scene(const demo_opts *o, const tfs_scene *s,
                       const char *desc)
{
    cli_result r;
    int code;
    tft_problem *p = cli_problem_new(&o->solve, &code);
    if (!p)
        return code;
    code = add_scene(p, s);
    if (code == CLI_OK)
        code = cli_solve_and_get(p, "demo", o->solve.refine, &r);
    if (code == CLI_OK && o->solve.covariance)
        code = cli_covariance_get(p, "demo", &r);
    if (code == CLI_OK) {
        code = show(p, o, s, &r, desc);
        cli_result_free(&r);
    }
    tft_problem_destroy(p);
    return code;
}

static int dump_scene(const demo_opts *o, const tfs_scene *s,
                      const char *desc)
{
    if (demo_dump(o->dump, s, desc) == 0)
        return CLI_OK;
    fprintf(stderr, "tft: %s: %s\n", cli_display_name(o->dump),
            strerror(errno));
    return CLI_FAIL;
}

int cli_demo(int argc, char **argv)
{
    demo_opts o;
    tfs_scene s;
    char desc[160];
    int code = demo_parse_args(argc, argv, &o);
    if (code >= 0)
        return code;
    code = make_scene(&s, &o);
    if (code == CLI_OK) {
        demo_describe(desc, sizeof desc, &o, &s);
        code = o.dump ? dump_scene(&o, &s, desc)
                      : solve_scene(&o, &s, desc);
    }
    tfs_scene_free(&s);
    return code;
}
