"""Every error path: wrong shapes and dtypes (Python errors before the
library is called), each library status as its exception class carrying the
library's message, misuse of closed handles, all-or-nothing input."""

from __future__ import annotations

import numpy as np
import pytest

import trifocal
from trifocal import _capi as cap
from trifocal import _errors
from conftest import make_scene

CLASSES = {
    1: trifocal.InvalidArgument, 2: trifocal.NonFinite,
    3: trifocal.ZeroLength, 4: trifocal.TooFew, 5: trifocal.Coincident,
    6: trifocal.Collinear, 7: trifocal.Degenerate, 8: trifocal.NoConvergence,
    9: trifocal.OutOfMemory, 10: trifocal.LapackError, 11: trifocal.Misuse,
    12: trifocal.NotSolved, 13: trifocal.ParseError, 14: trifocal.Planar,
    15: trifocal.Concurrent, 16: trifocal.CoincidentCentres,
    17: trifocal.BadThreshold, 18: trifocal.BadConfidence,
    19: trifocal.NoGoodSample, 20: trifocal.OutOfRange,
    21: trifocal.AtInfinity, 22: trifocal.Unsupported,
}


def test_every_library_code_has_a_class():
    """Every code tft_strerror knows (the last one before "unknown status
    code") has its class here."""
    known = [c for c in range(1, 64)
             if trifocal.strerror(c) != "unknown status code"]
    assert known == sorted(CLASSES)


def check(excinfo, cls):
    """The error is exactly cls, with its code and the library's message."""
    e = excinfo.value
    assert type(e) is cls
    assert e.code == cls.code
    assert e.message == str(e)
    assert e.message.startswith(trifocal.strerror(e.code))


# ---- the mapping itself ------------------------------------------------------

@pytest.mark.parametrize("code", sorted(CLASSES))
def test_every_status_code_has_its_class(code):
    cls = CLASSES[code]
    assert cls.code == code and issubclass(cls, trifocal.TrifocalError)
    with pytest.raises(cls) as ei:
        cap.raise_for_status(code)
    check(ei, cls)
    assert _errors.error_class(code) is cls


def test_unknown_code_and_ok():
    cap.raise_for_status(0)
    with pytest.raises(trifocal.TrifocalError) as ei:
        cap.raise_for_status(99)
    assert type(ei.value) is trifocal.TrifocalError and ei.value.code == 99
    assert ei.value.message == "unknown status code"


def test_python_base_classes():
    for cls in (trifocal.InvalidArgument, trifocal.NonFinite,
                trifocal.ZeroLength, trifocal.ParseError, trifocal.Misuse,
                trifocal.BadThreshold, trifocal.BadConfidence,
                trifocal.OutOfRange):
        assert issubclass(cls, ValueError)
    # the library's families (tft_status_base)
    for cls in (trifocal.Planar, trifocal.Concurrent,
                trifocal.CoincidentCentres, trifocal.NoGoodSample):
        assert issubclass(cls, trifocal.Degenerate)
        assert not issubclass(cls, trifocal.InvalidArgument)
    for cls in (trifocal.BadThreshold, trifocal.BadConfidence,
                trifocal.OutOfRange):
        assert issubclass(cls, trifocal.InvalidArgument)
        assert not issubclass(cls, trifocal.Degenerate)
    # its own family: not an input value, not a degeneracy of the solve
    assert not issubclass(trifocal.AtInfinity, (
        trifocal.Degenerate, trifocal.InvalidArgument, ValueError))
    assert issubclass(trifocal.OutOfMemory, MemoryError)
    assert issubclass(trifocal.NotSolved, RuntimeError)
    assert issubclass(trifocal.LibraryNotFound, ImportError)


# ---- shapes and dtypes: Python errors, the library is not called ---------------

BAD_POINTS = [np.zeros((10, 5)), np.zeros((10, 7)), np.zeros((2, 10, 6)),
              np.zeros(6), np.zeros(12), 3.0, [[1, 2, 3]]]


@pytest.mark.parametrize("bad", BAD_POINTS, ids=range(len(BAD_POINTS)))
def test_solve_rejects_wrong_point_shapes(bad):
    with pytest.raises(ValueError, match="points must be an n x 6 array"):
        trifocal.solve(bad)


@pytest.mark.parametrize("bad", [np.zeros((20, 11)), np.zeros((20, 6)),
                                 np.zeros(12), np.zeros((1, 3, 4))])
def test_solve_rejects_wrong_line_shapes(bad):
    pts, _, _ = make_scene(10, 0)
    with pytest.raises(ValueError, match="lines must be an m x 12 array"):
        trifocal.solve(pts, bad)


@pytest.mark.parametrize("bad", [np.array([["a"] * 6] * 8),
                                 np.array([[object()] * 6] * 8),
                                 np.ones((8, 6), dtype=complex),
                                 [[1, 2, 3, 4, 5, None]] * 8])
def test_solve_rejects_non_numeric(bad):
    with pytest.raises(TypeError, match="real numeric array"):
        trifocal.solve(bad)


def test_ragged_input_is_an_ordinary_error():
    with pytest.raises((ValueError, TypeError)):
        trifocal.solve([[1, 2, 3, 4, 5, 6], [1, 2]])


def test_problem_and_free_functions_check_shapes():
    with trifocal.Problem() as p:
        for call, arg in [(p.add_point, np.zeros(5)),
                          (p.add_point, np.zeros((2, 6))),
                          (p.add_line, np.zeros(11)),
                          (p.add_points, np.zeros((3, 2))),
                          (p.add_lines, np.zeros((3, 6))),
                          (p.set_cameras, np.zeros((3, 4))),
                          (p.set_cameras, np.zeros((2, 3, 4)))]:
            with pytest.raises(ValueError):
                call(arg)
        with pytest.raises(ValueError):
            p.add_line_points(np.zeros((3, 3)), np.zeros((3, 2)),
                              np.zeros((3, 2)))
        p.add_points(make_scene(8, 0)[0])
        p.solve()
        with pytest.raises(ValueError, match="8 x 4"):
            p.set_points_h(np.ones((7, 4)))
        with pytest.raises(ValueError, match="0 x 8"):
            p.set_lines_h(np.ones((1, 8)))
        assert p.counts() == (8, 0)
    T = np.zeros((3, 3, 3))
    for call, args in [
            (trifocal.tensor_from_cameras, (np.zeros((3, 4)),) * 2 +
             (np.zeros((4, 3)),)),
            (trifocal.transfer_point, (np.zeros((3, 3)), [1, 2], [1, 2])),
            (trifocal.transfer_point, (T, [1, 2, 3], [1, 2])),
            (trifocal.transfer_line, (T, [1, 2], [1, 2, 3])),
            (trifocal.tensor_transform, (T, np.eye(3), np.eye(3),
                                         np.eye(4))),
            (trifocal.epipoles_from_tensor, (np.zeros(26),)),
            (trifocal.fundamental_from_tensor, (np.zeros((27, 1)),))]:
        with pytest.raises(ValueError):
            call(*args)


# ---- NaN / Inf: NonFinite from the library (a ValueError) -------------------------

@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_non_finite_points(value):
    pts, _, _ = make_scene(10, 0)
    pts[3, 4] = value
    with pytest.raises(ValueError) as ei:
        trifocal.solve(pts)
    check(ei, trifocal.NonFinite)
    assert "point 3" in ei.value.message


def test_non_finite_lines_and_all_or_nothing():
    pts, segs, _ = make_scene(10, 10)
    segs[7, 0] = np.nan
    with pytest.raises(trifocal.NonFinite) as ei:
        trifocal.solve(pts, segs)
    check(ei, trifocal.NonFinite)
    assert "line 7" in ei.value.message
    with trifocal.Problem() as p:
        p.add_points(pts)
        with pytest.raises(trifocal.NonFinite):
            p.add_lines(segs)
        assert p.counts() == (10, 0)   # nothing of the bad batch was added
        bad = pts.copy()
        bad[9, 0] = np.inf
        with pytest.raises(trifocal.NonFinite):
            p.add_points(bad)
        assert p.counts() == (10, 0)
        with pytest.raises(trifocal.NonFinite):
            p.add_point([1, 2, 3, 4, 5, np.nan])


def test_non_finite_elsewhere():
    with pytest.raises(trifocal.NonFinite) as ei:
        trifocal.solve(make_scene(10, 0)[0], loss_scale=float("nan"))
    check(ei, trifocal.NonFinite)
    with trifocal.Problem() as p:
        p.add_points(make_scene(10, 0)[0])
        P = np.zeros((3, 3, 4))
        P[:, :, :3] = np.eye(3)
        P[1, 0, 3] = np.nan
        with pytest.raises(trifocal.NonFinite):
            p.set_cameras(P)
        p.solve()
        X = p.points_h()
        X[0, 0] = np.inf
        with pytest.raises(trifocal.NonFinite):
            p.set_points_h(X)
    T = np.ones(27)
    T[5] = np.nan
    with pytest.raises(trifocal.NonFinite) as ei:
        trifocal.epipoles_from_tensor(T)
    check(ei, trifocal.NonFinite)


# ---- the other input and solve errors ---------------------------------------------

def test_zero_length_segment():
    pts, segs, _ = make_scene(10, 5)
    segs[2, 8:10] = segs[2, 10:12]
    with pytest.raises(trifocal.ZeroLength) as ei:
        trifocal.solve(pts, segs)
    check(ei, trifocal.ZeroLength)
    assert "line 2" in ei.value.message
    with trifocal.Problem() as p:
        with pytest.raises(trifocal.ZeroLength):
            p.add_line_points(np.ones((3, 2)), np.zeros((3, 2)) + [[0, 0], [1, 1], [2, 2]],
                              np.eye(2))


def test_too_few():
    pts, segs, _ = make_scene(6, 0)
    with pytest.raises(trifocal.TooFew) as ei:
        trifocal.solve(pts)
    check(ei, trifocal.TooFew)
    with pytest.raises(trifocal.TooFew):
        trifocal.solve(None)
    with pytest.raises(trifocal.TooFew):
        trifocal.solve(make_scene(5, 0)[0], make_scene(0, 1)[1])   # 22 < 26
    with trifocal.Problem() as p:
        with pytest.raises(trifocal.TooFew):
            p.set_cameras(np.tile(np.eye(3, 4), (3, 1, 1)))


def test_coincident_and_collinear():
    pts, _, _ = make_scene(10, 0)
    same = pts.copy()
    same[:, 2:4] = [100.0, 200.0]
    with pytest.raises(trifocal.Coincident) as ei:
        trifocal.solve(same)
    check(ei, trifocal.Coincident)
    line = pts.copy()
    line[:, 5] = 3 * line[:, 4] + 7
    with pytest.raises(trifocal.Collinear) as ei:
        trifocal.solve(line)
    check(ei, trifocal.Collinear)


def test_degenerate():
    with trifocal.Problem() as p:
        p.add_points(make_scene(10, 0)[0])
        P = np.zeros((3, 3, 4))
        P[:, :, :3] = np.eye(3)
        P[0, 2, 2] = 0.0               # P1's left block singular
        with pytest.raises(trifocal.Degenerate) as ei:
            p.set_cameras(P)
        check(ei, trifocal.Degenerate)
    Z = np.zeros((3, 4))
    with pytest.raises(trifocal.Degenerate) as ei:
        trifocal.tensor_from_cameras(np.eye(3, 4), Z, Z)
    check(ei, trifocal.Degenerate)
    with pytest.raises(trifocal.Degenerate):
        trifocal.transfer_line(np.zeros(27), [1, 0, 0], [0, 1, 0])
    with pytest.raises(trifocal.Degenerate):
        trifocal.tensor_transform(np.ones(27), np.zeros((3, 3)), np.eye(3),
                                  np.eye(3))


OPTION_ERRORS = [
    ({"equations_per_point": 5}, "option equations_per_point: 5 is out of "
     "range: it takes one of 4, 9"),
    ({"camera_method": 3}, "option camera_method: 3 is out of range: it "
     "takes one of 0 (recompute), 1 (closed-form), 2 (direct)"),
    ({"line_reweight": -1}, "option line_reweight: -1 is out of range: it "
     "takes [0, 100]"),
    ({"max_iterations": 2.5}, "option max_iterations: 2.5 is not an "
     "integer"),
    ({"max_iterations": 10 ** 400}, "option max_iterations: 1" + "0" * 400 +
     " is out of range"),
    ({"function_tolerance": -1.0}, "option function_tolerance: -1 is out "
     "of range: it takes [0, inf)"),
    ({"loss_scale": 0.0}, "option loss_scale: 0 is out of range: it takes "
     "(0, inf)"),
    ({"camera_method": "fastest"}, "option camera_method: 'fastest' is not "
     "one of the names recompute, closed-form, direct"),
    ({"loss": "l1"}, "option loss: 'l1' is not one of the names none, "
     "huber, cauchy"),
]


@pytest.mark.parametrize("kw,text", OPTION_ERRORS,
                         ids=[str(k) for k, _ in OPTION_ERRORS])
def test_option_errors_name_the_option_and_what_is_wrong(kw, text):
    pts = make_scene(10, 0)[0]
    with pytest.raises(trifocal.InvalidArgument) as ei:
        trifocal.solve(pts, **kw)
    check(ei, trifocal.InvalidArgument)
    assert text in ei.value.message
    with pytest.raises(trifocal.InvalidArgument) as ei:
        trifocal.Problem(**kw)
    assert text in ei.value.message
    with trifocal.Problem() as p:
        (name, value), = kw.items()
        before = p.get_option(name)
        with pytest.raises(trifocal.InvalidArgument) as ei:
            p.set_option(name, value)
        assert text in ei.value.message
        assert p.get_option(name) == before       # kept its value


@pytest.mark.parametrize("value", ["10", None, b"3", [3], 1j])
def test_non_number_option_is_a_type_error_naming_it(value):
    pts = make_scene(10, 0)[0]
    with pytest.raises(TypeError) as ei:
        trifocal.solve(pts, max_iterations=value)
    assert str(ei.value).startswith("option max_iterations: %r is not a "
                                    "number" % (value,))
    with trifocal.Problem() as p:
        with pytest.raises(TypeError, match="option loss_scale: .* is not a "
                                            "number"):
            p.set_option("loss_scale", value)
    if not isinstance(value, str):          # a str names an enum value
        with pytest.raises(TypeError, match="option loss: .* is not a "
                                            "number nor one of the names "
                                            "none, huber"):
            trifocal.Problem(loss=value)


def test_invalid_argument_from_the_library():
    with trifocal.Problem() as p:
        with pytest.raises(trifocal.InvalidArgument) as ei:
            p.set_option(999, 1.0)           # a raw key the library rejects
        check(ei, trifocal.InvalidArgument)
        assert "unknown option key" in ei.value.message
        with pytest.raises(trifocal.InvalidArgument):
            p.get_option(999)
        p.set_option("max_iterations", 3)
        with pytest.raises(trifocal.InvalidArgument):
            p.set_option("max_iterations", -3)
        assert p.get_option("max_iterations") == 3    # kept its value
        with pytest.raises(trifocal.InvalidArgument) as ei:
            p.add_line_points(np.zeros((1, 2)), np.eye(2), np.eye(2))
        assert "view 1" in ei.value.message
        with pytest.raises(trifocal.InvalidArgument):
            p.residuals("final")


def test_unknown_options_and_keywords():
    pts = make_scene(10, 0)[0]
    with pytest.raises(TypeError, match="unknown option 'equations'; "
                                        "options are: equations_per_point"):
        trifocal.solve(pts, equations=4)
    with pytest.raises(TypeError, match="unknown option 'colour'"):
        trifocal.Problem(colour="blue")
    with pytest.raises(TypeError):
        trifocal.solve(pts, 12, True)   # refine is keyword-only
    with trifocal.Problem() as p:
        with pytest.raises(TypeError, match="named by a str"):
            p.set_option(2.0, 1)
        p.set_option("max-iterations", 7)          # '-' and '_' alike
        assert p.get_option("max_iterations") == 7


def test_out_of_range_coordinates():
    pts, segs, _ = make_scene(10, 3)
    pts[4, 1] = 1e101
    with pytest.raises(trifocal.InvalidArgument) as ei:
        trifocal.solve(pts)
    check(ei, trifocal.OutOfRange)
    assert "point 4" in ei.value.message
    segs[1, 5] = -2e100
    with pytest.raises(trifocal.OutOfRange) as ei:
        trifocal.solve(None, segs)
    assert "line 1" in ei.value.message
    with trifocal.Problem() as p:
        with pytest.raises(trifocal.OutOfRange) as ei:
            p.add_text("p 1 2 3 4 5 6\np 1 2 1e101 4 5 6\n")
        assert ei.value.line == 2
        with pytest.raises(trifocal.OutOfRange):
            p.add_point([1, 2, 3, 4, 5, -1e300])
        assert p.counts() == (0, 0)
        p.add_point([1, 2, 3, 4, 5, 1e100])        # the bound itself is fine


def test_not_solved():
    with trifocal.Problem() as p:
        for call in (p.tensor, p.tensor_linear, p.singular_values, p.cameras,
                     p.epipoles, p.fundamental, p.points, p.points_h, p.lines,
                     p.lines_h, p.residuals, p.feature_residuals, p.refine,
                     p.refine_info, p.result, p.inliers, p.robust_info,
                     p.diagnostics):
            with pytest.raises(trifocal.NotSolved) as ei:
                call()
            assert type(ei.value) is trifocal.NotSolved
            assert ei.value.message.startswith(trifocal.strerror(12))
        p.add_points(make_scene(10, 0)[0])
        with pytest.raises(trifocal.NotSolved):
            p.set_points_h(np.ones((10, 4)))
        p.solve()
        with pytest.raises(trifocal.NotSolved):
            p.residuals("refined")
        with pytest.raises(trifocal.NotSolved):
            p.refine_info()
        p.refine()
        p.residuals("refined")
        p.add_point(make_scene(1, 0, seed=9)[0][0])   # input drops results
        with pytest.raises(trifocal.NotSolved):
            p.tensor()


def test_parse_errors_carry_the_line():
    good = "p 1 2 3 4 5 6\n"
    with trifocal.Problem() as p:
        with pytest.raises(trifocal.ParseError) as ei:
            p.add_text(good + "# comment\np 1 2 3\n")
        check(ei, trifocal.ParseError)
        assert ei.value.line == 3
        with pytest.raises(trifocal.ParseError) as ei:
            p.add_text("x 1 2 3 4 5 6\n")
        assert ei.value.line == 1
        with pytest.raises(trifocal.ParseError) as ei:
            p.add_text(good + "p 1 2 3 4 5 6 7\n")
        assert ei.value.line == 2
        with pytest.raises(trifocal.ParseError) as ei:
            p.add_text(good * 3 + "p 1 2 nan 4 5 6\n")   # not a number
        assert ei.value.line == 4
        assert "not a decimal number" in ei.value.message
        with pytest.raises(trifocal.ZeroLength) as ei:
            p.add_text("l 0 0 0 0 1 1 2 2 3 3 4 4\n")
        assert ei.value.line == 1
        assert p.counts() == (0, 0)     # all or nothing
        with pytest.raises(UnicodeDecodeError):
            p.add_text(b"p \xff".decode("utf-8"))


def test_out_of_memory(counting_allocator, scene30):
    pts, segs, _ = scene30
    with pytest.raises(trifocal.OutOfMemory) as ei:
        trifocal.Problem(allocator=counting_allocator(fail_after=0))
    check(ei, trifocal.OutOfMemory)
    # fail at every later allocation in turn: always OutOfMemory, never a
    # crash, every block that was handed out is given back exactly once
    text = "".join("p " + " ".join(repr(float(v)) for v in r) + "\n" for r in pts[:8])
    failures, k = set(), 1
    while True:
        alloc = counting_allocator(fail_after=k)
        p = trifocal.Problem(allocator=alloc)
        try:
            p.add_points(pts)
            p.add_lines(segs)
            p.add_text(text)
            p.solve()
            p.refine()
            p.set_cameras(p.cameras())
        except trifocal.OutOfMemory as e:
            assert e.message.startswith(trifocal.strerror(9))
            failures.add(e.message)
            done = False
        else:
            done = True
        p.close()
        assert alloc.bad_frees == [], (
            "the library freed blocks it did not hold (double free) after "
            "allocation %d failed: %s" % (k + 1, failures))
        assert alloc.live == {}
        if done:
            break
        k += 1
    assert k > 10 and len(failures) > 5


def test_raising_allocator_is_a_failing_one():
    def boom(ptr, old, new):
        raise RuntimeError("no")
    with pytest.raises(trifocal.OutOfMemory):
        trifocal.Problem(allocator=boom)


# ---- closed handles: Misuse (a ValueError), never a freed pointer ---------------

CALLS = [("clear", ()), ("add_point", (np.ones(6),)),
         ("add_points", (np.ones((2, 6)),)), ("add_line", (np.arange(12.),)),
         ("add_lines", (np.arange(12.).reshape(1, 12),)),
         ("add_line_points", (np.eye(2), np.eye(2), np.eye(2))),
         ("add_text", ("p 1 2 3 4 5 6\n",)), ("counts", ()),
         ("set_option", ("loss", "huber")), ("set_options", ()),
         ("get_option", ("loss",)), ("solve", ()), ("refine", ()),
         ("refine_info", ()), ("set_cameras", (np.zeros((3, 3, 4)),)),
         ("set_points_h", (np.zeros((0, 4)),)),
         ("set_lines_h", (np.zeros((0, 8)),)), ("tensor", ()),
         ("tensor_linear", ()), ("singular_values", ()), ("cameras", ()),
         ("epipoles", ()), ("fundamental", ()), ("points", ()),
         ("points_h", ()), ("lines", ()), ("lines_h", ()), ("residuals", ()),
         ("feature_residuals", ()), ("result", ()), ("solve_robust", ()),
         ("robust_info", ()), ("inliers", ()), ("diagnostic", ("null_gap",)),
         ("diagnostics", ()), ("covariance", ("tensor",)),
         ("covariances", ()), ("transfer_point_cov", ([1, 2], [3, 4]))]


def test_calls_cover_the_public_methods():
    public = {n for n in dir(trifocal.Problem) if not n.startswith("_")
              and callable(getattr(trifocal.Problem, n))}
    assert public - {c for c, _ in CALLS} == {"close", "add_file",
                                              "in_buffer"}


@pytest.mark.parametrize("name,args", CALLS, ids=[c for c, _ in CALLS])
def test_closed_problem_raises_misuse(name, args, demo_scene):
    p = trifocal.Problem()
    p.add_points(demo_scene[0])
    p.solve()
    p.close()
    assert p.closed
    with pytest.raises(ValueError) as ei:
        getattr(p, name)(*args)
    check(ei, trifocal.Misuse)
    assert "closed" in ei.value.message


def test_closed_problem_properties_and_context():
    p = trifocal.Problem()
    p.close()
    p.close()                      # idempotent
    for prop in ("point_count", "line_count", "options"):
        with pytest.raises(trifocal.Misuse):
            getattr(p, prop)
    with pytest.raises(trifocal.Misuse):
        with p:
            pass
    assert repr(p) == "<trifocal.Problem closed>"
    with pytest.raises(trifocal.Misuse):
        p.add_file(__file__)
