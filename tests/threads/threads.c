/*
 * threads.c - the library has no global mutable state, so different
 * handles may be used from different threads at once. Each job solves,
 * refines and robustly solves its own seeded scene; the results of the
 * concurrent run must equal, bit for bit, those of a sequential run.
 * Usage: tft_threads [THREADS [ROUNDS]]. Exit 0 when every result agrees.
 */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "trifocal.h"
#include "scene.h"

#define JOBS 8

typedef struct job {
    unsigned seed;
    int status;
    double T[27], T_robust[27], P[36], rms[4];
    unsigned char mask[160];
} job;

static int run_job(job *j)
{
    tfs_scene s;
    tft_problem *p = NULL;
    size_t n = 60 + 5 * j->seed, m = 20 + j->seed;
    if (tfs_scene_random(&s, n, m, j->seed) != 0)
        return TFT_ERR_NOMEM;
    tfs_scene_add_noise(&s, 0.5, j->seed + 100);
    for (size_t i = 0; i < n / 5; i++) /* a few wrong matches */
        s.pts[6 * (5 * i) + 4] += 40.0 + (double)i;
    int rc = tft_problem_create(&p);
    if (!rc && !(rc = tft_add_points(p, s.pts, n)) &&
        !(rc = tft_add_lines(p, s.segs, m)) && !(rc = tft_solve(p)) &&
        !(rc = tft_refine(p)) && !(rc = tft_get_tensor(p, j->T)) &&
        !(rc = tft_get_cameras(p, j->P)) &&
        !(rc = tft_get_residuals(p, TFT_RESIDUALS_REFINED, j->rms,
                                 j->rms + 1)) &&
        !(rc = tft_solve_robust(p, 2.0, 0.99, j->seed)) &&
        !(rc = tft_get_tensor(p, j->T_robust)) &&
        !(rc = tft_get_inliers(p, j->mask)))
        rc = tft_get_residuals(p, TFT_RESIDUALS_REFINED, j->rms + 2,
                               j->rms + 3);
    tft_problem_destroy(p);
    tfs_scene_free(&s);
    return rc;
}

typedef struct worker {
    job *jobs;
    int first, step, rounds;
} worker;

static void *work(void *arg)
{
    worker *w = arg;
    for (int r = 0; r < w->rounds; r++)
        for (int k = w->first; k < JOBS; k += w->step)
            w->jobs[k].status = run_job(&w->jobs[k]);
    return NULL;
}

static void init_jobs(job *jobs)
{
    memset(jobs, 0, JOBS * sizeof *jobs);
    for (int k = 0; k < JOBS; k++)
        jobs[k].seed = (unsigned)k + 1;
}

int main(int argc, char **argv)
{
    int threads = argc > 1 ? atoi(argv[1]) : 4;
    int rounds = argc > 2 ? atoi(argv[2]) : 2;
    job ref[JOBS], par[JOBS];
    pthread_t tid[64];
    worker w[64];
    if (threads < 1 || threads > 64 || rounds < 1)
        return 64;
    init_jobs(ref);
    init_jobs(par);
    for (int k = 0; k < JOBS; k++)
        ref[k].status = run_job(&ref[k]);
    for (int t = 0; t < threads; t++) {
        w[t] = (worker){par, t, threads, rounds};
        if (pthread_create(&tid[t], NULL, work, &w[t]) != 0)
            return 1;
    }
    for (int t = 0; t < threads; t++)
        pthread_join(tid[t], NULL);
    int bad = 0;
    for (int k = 0; k < JOBS; k++) {
        int same = ref[k].status == TFT_OK && par[k].status == TFT_OK &&
                   memcmp(&ref[k], &par[k], sizeof ref[k]) == 0;
        if (!same)
            printf("job %d: status %d/%d, results differ\n", k,
                   ref[k].status, par[k].status);
        bad += !same;
    }
    printf("threads: %d jobs x %d rounds on %d threads: %s\n", JOBS, rounds,
           threads, bad ? "MISMATCH" : "identical to the sequential run");
    return bad != 0;
}
