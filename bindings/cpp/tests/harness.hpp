/* harness.hpp - a tiny test harness: TEST(name) { CHECK(...); } and a main()
 * (define TH_MAIN in one file) that runs every test and returns non-zero
 * when a check failed. argv[1] is the demo scene (th::scene_path()). */
#ifndef TRIFOCAL_CPP_TEST_HARNESS_HPP
#define TRIFOCAL_CPP_TEST_HARNESS_HPP

#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

namespace th {

struct test_case {
    const char *name;
    std::function<void()> fn;
};

inline std::vector<test_case> &registry()
{
    static std::vector<test_case> tests;
    return tests;
}
inline int &failures()
{
    static int n = 0;
    return n;
}
inline int &checks()
{
    static int n = 0;
    return n;
}
inline std::string &scene_path()
{
    static std::string path;
    return path;
}

struct registrar {
    registrar(const char *name, std::function<void()> fn)
    {
        registry().push_back({name, std::move(fn)});
    }
};

inline void fail(const char *file, int line, const std::string &what)
{
    failures()++;
    std::fprintf(stderr, "%s:%d: FAILED: %s\n", file, line, what.c_str());
}

inline std::string read_file(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw std::runtime_error("cannot read " + path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline const std::string &scene_text()
{
    static std::string text = read_file(scene_path());
    return text;
}

/* Bit-for-bit equality of n doubles. */
inline bool same_bits(const double *a, const double *b, std::size_t n)
{
    return std::memcmp(a, b, n * sizeof(double)) == 0;
}

} // namespace th

#define TH_CAT2(a, b) a##b
#define TH_CAT(a, b) TH_CAT2(a, b)
#define TEST(name)                                                          \
    static void name();                                                     \
    static const th::registrar TH_CAT(th_reg_, name)(#name, name);          \
    static void name()

#define CHECK(cond)                                                         \
    do {                                                                    \
        th::checks()++;                                                     \
        if (!(cond))                                                        \
            th::fail(__FILE__, __LINE__, #cond);                            \
    } while (0)

#define CHECK_BITS(a, b, n) CHECK(th::same_bits((a), (b), (n)))

/* expr must throw exactly something catchable as type. */
#define CHECK_THROWS(expr, type)                                            \
    do {                                                                    \
        th::checks()++;                                                     \
        bool th_ok_ = false;                                                \
        std::string th_what_ = "nothing thrown";                            \
        try {                                                               \
            (void)(expr);                                                   \
        } catch (const type &) {                                            \
            th_ok_ = true;                                                  \
        } catch (const std::exception &th_e_) {                             \
            th_what_ = std::string("other exception: ") + th_e_.what();     \
        } catch (...) {                                                     \
            th_what_ = "non-std exception";                                 \
        }                                                                   \
        if (!th_ok_)                                                        \
            th::fail(__FILE__, __LINE__,                                    \
                     std::string(#expr " throws " #type ": ") + th_what_);  \
    } while (0)

/* expr must throw a trifocal::error subclass `type` with code() == code. */
#define CHECK_TFT_ERROR(expr, type, code_)                                  \
    do {                                                                    \
        th::checks()++;                                                     \
        bool th_ok_ = false;                                                \
        std::string th_what_ = "nothing thrown";                            \
        try {                                                               \
            (void)(expr);                                                   \
        } catch (const type &th_e_) {                                       \
            th_ok_ = th_e_.code() == (code_) &&                             \
                     static_cast<int>(th_e_.kind()) == (code_) &&           \
                     std::strlen(th_e_.what()) > 0;                         \
            th_what_ = std::string("code ") + std::to_string(th_e_.code()); \
        } catch (const std::exception &th_e_) {                             \
            th_what_ = std::string("other exception: ") + th_e_.what();     \
        } catch (...) {                                                     \
            th_what_ = "non-std exception";                                 \
        }                                                                   \
        if (!th_ok_)                                                        \
            th::fail(__FILE__, __LINE__,                                    \
                     std::string(#expr " throws " #type ": ") + th_what_);  \
    } while (0)

/* expr must throw an object of exactly type (not a subclass). */
#define CHECK_THROWS_EXACT(expr, type)                                      \
    do {                                                                    \
        th::checks()++;                                                     \
        std::string th_what_ = "nothing thrown";                            \
        bool th_ok_ = false;                                                \
        try {                                                               \
            (void)(expr);                                                   \
        } catch (const std::exception &th_e_) {                             \
            th_ok_ = typeid(th_e_) == typeid(type);                         \
            th_what_ = std::string(typeid(th_e_).name()) + ": " + th_e_.what(); \
        } catch (...) {                                                     \
            th_what_ = "non-std exception";                                 \
        }                                                                   \
        if (!th_ok_)                                                        \
            th::fail(__FILE__, __LINE__,                                    \
                     std::string(#expr " throws exactly " #type ": ") + th_what_); \
    } while (0)

#define CHECK_NOTHROW(expr)                                                 \
    do {                                                                    \
        th::checks()++;                                                     \
        try {                                                               \
            (void)(expr);                                                   \
        } catch (const std::exception &th_e_) {                             \
            th::fail(__FILE__, __LINE__,                                    \
                     std::string(#expr " threw: ") + th_e_.what());         \
        }                                                                   \
    } while (0)

#ifdef TH_MAIN
int main(int argc, char **argv)
{
    th::scene_path() = argc > 1 ? argv[1] : TRIFOCAL_CPP_DEMO_SCENE;
    for (const th::test_case &t : th::registry()) {
        int before = th::failures();
        try {
            t.fn();
        } catch (const std::exception &e) {
            th::fail(__FILE__, __LINE__,
                     std::string(t.name) + ": uncaught exception: " + e.what());
        }
        std::printf("%-40s %s\n", t.name,
                    th::failures() == before ? "ok" : "FAILED");
    }
    std::printf("%d checks, %d failed\n", th::checks(), th::failures());
    return th::failures() == 0 ? 0 : 1;
}
#endif

#endif
