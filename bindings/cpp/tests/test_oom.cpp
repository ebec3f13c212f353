/* test_oom.cpp - an allocator that fails: out_of_memory_error from the
 * constructor, from input, from solve and from refine, at every allocation
 * budget in turn; nothing leaks, nothing crashes, and the handle works again
 * once memory is there. */
#define TH_MAIN
#include "common.hpp"

#include <cstdlib>

namespace tf = trifocal;

struct failing_alloc {
    int allow = 0; /* allocations that succeed before the failures */
    long live = 0; /* blocks outstanding */
};

extern "C" void *th_failing_alloc(void *ud, void *ptr, size_t old_size, size_t new_size)
{
    failing_alloc *a = static_cast<failing_alloc *>(ud);
    (void)old_size;
    if (new_size == 0) {
        if (ptr)
            a->live--;
        std::free(ptr);
        return nullptr;
    }
    if (a->allow <= 0)
        return nullptr;
    a->allow--;
    void *q = std::realloc(ptr, new_size);
    if (q && !ptr)
        a->live++;
    return q;
}

TEST(out_of_memory)
{
    failing_alloc a;
    a.allow = 0;
    CHECK_TFT_ERROR(tf::Problem(th_failing_alloc, &a), tf::out_of_memory_error, TFT_ERR_NOMEM);
    CHECK(a.live == 0);

    const th::scene &s = th::demo_scene();
    a.allow = 1; /* the handle only */
    {
        tf::Problem p(th_failing_alloc, &a);
        CHECK_TFT_ERROR(p.add_points(s.points), tf::out_of_memory_error, TFT_ERR_NOMEM);
        CHECK(p.point_count() == 0);
        a.allow = 2; /* input arrays, then the solve runs out */
        p.add_points(s.points).add_lines(s.lines);
        CHECK_TFT_ERROR(p.solve(), tf::out_of_memory_error, TFT_ERR_NOMEM);
        CHECK(p.point_count() == 30); /* the input is kept */
        a.allow = 1000000;
        CHECK_NOTHROW(p.solve()); /* and the handle still works */
        CHECK_NOTHROW(p.refine());
    }
    CHECK(a.live == 0); /* the destructor gave everything back */

    /* every allocation budget: no leak, no crash, solves once allowed */
    bool done = false;
    for (int budget = 1; budget < 1000 && !done; budget++) {
        a.allow = budget;
        try {
            tf::Problem p(th_failing_alloc, &a);
            p.add_text(th::scene_text()).solve();
            p.refine();
            done = true;
        } catch (const tf::out_of_memory_error &) {
        }
        CHECK(a.live == 0);
    }
    CHECK(done);
}
