/* test_raii.cpp - ownership: the destructor frees the handle and all it
 * owns, moves transfer it, a moved-from or closed Problem throws
 * std::logic_error from every member that needs the handle, release() and
 * adopt() hand it over. */
#define TH_MAIN
#include "common.hpp"

#include <cstdlib>
#include <functional>
#include <map>
#include <type_traits>
#include <utility>
#include <vector>

namespace tf = trifocal;

static_assert(!std::is_copy_constructible_v<tf::Problem>, "move-only");
static_assert(!std::is_copy_assignable_v<tf::Problem>, "move-only");
static_assert(std::is_nothrow_move_constructible_v<tf::Problem>, "noexcept move");
static_assert(std::is_nothrow_move_assignable_v<tf::Problem>, "noexcept move");
static_assert(std::is_nothrow_destructible_v<tf::Problem>, "noexcept destructor");
static_assert(!std::is_convertible_v<tf::Problem, bool>, "explicit operator bool");

/* Counts the live blocks and bytes of every handle that uses it. */
struct counting_alloc {
    std::map<void *, size_t> blocks;
    size_t bytes() const
    {
        size_t b = 0;
        for (const auto &kv : blocks)
            b += kv.second;
        return b;
    }
};

extern "C" void *th_counting_alloc(void *ud, void *ptr, size_t old_size, size_t new_size)
{
    counting_alloc *c = static_cast<counting_alloc *>(ud);
    if (ptr) {
        auto it = c->blocks.find(ptr);
        if (it == c->blocks.end() || it->second != old_size)
            std::abort(); /* the library lied about a block: fail loudly */
    }
    if (new_size == 0) {
        if (ptr)
            c->blocks.erase(ptr);
        std::free(ptr);
        return nullptr;
    }
    void *q = std::realloc(ptr, new_size);
    if (q) {
        if (ptr)
            c->blocks.erase(ptr);
        c->blocks[q] = new_size;
    }
    return q;
}

TEST(destructor_frees_everything)
{
    counting_alloc a;
    {
        tf::Problem p(th_counting_alloc, &a);
        p.add_text(th::scene_text()).solve();
        p.refine();
        CHECK(a.blocks.size() > 1);
    }
    CHECK(a.blocks.empty());
    CHECK(a.bytes() == 0);
    {
        /* and when an exception unwinds past it */
        try {
            tf::Problem p(th_counting_alloc, &a);
            p.add_text(th::scene_text());
            (void)p.tensor(); /* not solved: throws */
        } catch (const tf::not_solved_error &) {
        }
    }
    CHECK(a.blocks.empty());
}

TEST(move_construct_and_assign)
{
    counting_alloc a, b;
    tf::Problem p(th_counting_alloc, &a);
    p.add_text(th::scene_text()).solve();
    tft_problem *h = p.native_handle();
    CHECK(h != nullptr);
    CHECK(p.valid() && static_cast<bool>(p));

    tf::Problem q(std::move(p));
    CHECK(q.native_handle() == h);
    CHECK(!p.valid() && !p && p.native_handle() == nullptr);
    CHECK(q.point_count() == 30);
    CHECK(q.tensor()[0] == q.result().tensor[0]);

    /* assignment destroys the target's old handle */
    tf::Problem r(th_counting_alloc, &b);
    r.add_point({1, 2, 3, 4, 5, 6});
    CHECK(!b.blocks.empty());
    r = std::move(q);
    CHECK(b.blocks.empty());
    CHECK(r.native_handle() == h);
    CHECK(!q.valid());

    /* self-move leaves it intact */
    tf::Problem &alias = r;
    r = std::move(alias);
    CHECK(r.native_handle() == h);
    CHECK(r.point_count() == 30);

    /* a moved-from Problem can be assigned to and used again */
    p = tf::Problem();
    CHECK(p.valid());
    p.add_point({1, 2, 3, 4, 5, 6});
    CHECK(p.point_count() == 1);

    /* moving into a moved-from object and moving a moved-from object */
    tf::Problem empty1(std::move(q)); /* q was moved from */
    CHECK(!empty1.valid());
    q = std::move(empty1);
    CHECK(!q.valid());
}

TEST(containers_of_problems)
{
    counting_alloc a;
    {
        std::vector<tf::Problem> v;
        for (int i = 0; i < 20; i++) { /* reallocations move the elements */
            v.emplace_back(th_counting_alloc, &a);
            v.back().add_point({1.0 * i, 2, 3, 4, 5, 6});
        }
        for (std::size_t i = 0; i < v.size(); i++)
            CHECK(v[i].point_count() == 1);
        v.erase(v.begin() + 3);
        CHECK(v.size() == 19);
    }
    CHECK(a.blocks.empty());
}

/* Every member that needs the handle, on an invalid Problem. */
static void every_member_throws_logic_error(tf::Problem &p)
{
    std::vector<double> out;
    const std::vector<double> pt = {1, 2, 3, 4, 5, 6};
    const std::vector<double> seg = {0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1};
    const std::vector<double> two = {0, 0, 1, 1};
    std::vector<std::function<void()>> calls = {
        [&] { p.clear(); },
        [&] { p.add_point(pt); },
        [&] { p.add_points(pt); },
        [&] { p.add_points(std::vector<double>{}); },
        [&] { p.add_points(std::vector<std::array<double, 6>>{}); },
        [&] { p.add_line(seg); },
        [&] { p.add_lines(seg); },
        [&] { p.add_lines(std::vector<std::array<double, 12>>{}); },
        [&] { p.add_line_points(two, two, two); },
        [&] { p.add_line_points(std::vector<double>{0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1},
                                {2, 2, 2}); },
        [&] { p.add_text("p 1 2 3 4 5 6\n"); },
        [&] { p.add_text(""); },
        [&] { (void)p.point_count(); },
        [&] { (void)p.line_count(); },
        [&] { p.set_option(tf::option::max_iterations, 5); },
        [&] { (void)p.get_option(tf::option::max_iterations); },
        [&] { p.set_option("max_iterations", 5); },
        [&] { p.set_option("no_such_option", 5); }, /* the handle is checked first */
        [&] { p.set_option("loss", "huber"); },
        [&] { (void)p.get_option("max_iterations"); },
        [&] { p.set_equations_per_point(4); },
        [&] { p.set_camera_method(tf::camera_method::direct); },
        [&] { p.set_line_reweight(1); },
        [&] { p.set_triangulation_iterations(1); },
        [&] { p.set_max_iterations(1); },
        [&] { p.set_function_tolerance(1e-3); },
        [&] { p.set_parameter_tolerance(1e-3); },
        [&] { p.set_gradient_tolerance(1e-3); },
        [&] { p.set_initial_damping(1e-3); },
        [&] { p.set_loss(tf::loss::cauchy); },
        [&] { p.set_loss_scale(2); },
        [&] { p.set_epipole_method(tf::epipole_method::paper); },
        [&] { p.set_point_reweight(1); },
        [&] { p.set_ransac_max_samples(10); },
        [&] { p.set_ransac_sampler(tf::sampler::linear); },
        [&] { p.set_ransac_local_rounds(1); },
        [&] { p.solve(); },
        [&] { (void)p.solve_robust(); },
        [&] { (void)p.refine(); },
        [&] { p.set_cameras(std::vector<double>(36)); },
        [&] { p.set_points_h(std::vector<double>{}); },
        [&] { p.set_lines_h(std::vector<double>{}); },
        [&] { (void)p.tensor(); },
        [&] { (void)p.tensor_linear(); },
        [&] { (void)p.singular_values(); },
        [&] { (void)p.cameras(); },
        [&] { (void)p.epipoles(); },
        [&] { (void)p.fundamental(); },
        [&] { (void)p.points(); },
        [&] { p.points(out); },
        [&] { (void)p.points_finite(); },
        [&] { (void)p.points_h(); },
        [&] { p.points_h(out); },
        [&] { (void)p.lines(); },
        [&] { p.lines(out); },
        [&] { (void)p.lines_h(); },
        [&] { p.lines_h(out); },
        [&] { (void)p.residuals(); },
        [&] { (void)p.feature_residuals(); },
        [&] { p.feature_residuals(out, out); },
        [&] { (void)p.refined(); },
        [&] { (void)p.refine_info(tf::info::final_cost); },
        [&] { (void)p.refine_count(tf::info::iterations); },
        [&] { (void)p.refine_summary(); },
        [&] { (void)p.result(); },
        [&] { (void)p.robust(); },
        [&] { (void)p.robust_info(tf::rinfo::score); },
        [&] { (void)p.robust_count(tf::rinfo::samples); },
        [&] { (void)p.robust_summary(); },
        [&] { (void)p.inliers(); },
        [&] { std::vector<unsigned char> m; p.inliers(m); },
        [&] { (void)p.diagnostic(tf::diag::null_gap); },
        [&] { (void)p.diagnostics(); },
        [&] { (void)tf::solve(p); },
        [&] { (void)tf::solve_robust(p); },
    };
    for (const auto &call : calls)
        CHECK_THROWS_EXACT(call(), std::logic_error);
    /* and the message says why */
    try {
        p.solve();
    } catch (const std::logic_error &e) {
        CHECK(std::string(e.what()).find("moved-from or closed") != std::string::npos);
    }
}

TEST(moved_from_throws_logic_error)
{
    tf::Problem p;
    p.add_text(th::scene_text()).solve();
    tf::Problem q = std::move(p);
    every_member_throws_logic_error(p);
    CHECK(q.point_count() == 30); /* the new owner is unaffected */
}

TEST(closed_throws_logic_error)
{
    counting_alloc a;
    tf::Problem p(th_counting_alloc, &a);
    p.add_text(th::scene_text()).solve();
    p.close();
    CHECK(a.blocks.empty()); /* freed at once */
    CHECK(!p.valid());
    p.close(); /* twice is fine */
    every_member_throws_logic_error(p);
    CHECK(p.native_handle() == nullptr);
}

TEST(release_and_adopt)
{
    counting_alloc a;
    tft_problem *raw = nullptr;
    {
        tf::Problem p(th_counting_alloc, &a);
        p.add_point({1, 2, 3, 4, 5, 6});
        raw = p.release();
        CHECK(!p.valid());
        every_member_throws_logic_error(p);
    }
    CHECK(!a.blocks.empty()); /* released: not freed by ~Problem */
    size_t n = 0;
    CHECK(tft_point_count(raw, &n) == TFT_OK && n == 1);
    {
        tf::Problem back = tf::Problem::adopt(raw);
        CHECK(back.point_count() == 1);
        CHECK(back.native_handle() == raw);
    }
    CHECK(a.blocks.empty()); /* adopted: freed by ~Problem */
}

TEST(independent_handles)
{
    tf::Problem a, b;
    const double def = b.get_option(tf::option::equations_per_point);
    const int other = def == 9.0 ? 4 : 9;
    a.add_text(th::scene_text()).set_equations_per_point(other);
    CHECK(b.get_option(tf::option::equations_per_point) == def);
    CHECK(b.point_count() == 0);
    a.solve();
    CHECK_THROWS(b.tensor(), tf::not_solved_error);
    a.clear();
    CHECK(a.point_count() == 0);
    CHECK(a.get_option(tf::option::equations_per_point) == other); /* kept */
    CHECK_THROWS(a.tensor(), tf::not_solved_error);
}
