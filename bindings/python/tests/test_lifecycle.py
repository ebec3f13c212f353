"""Handles are freed deterministically (close, with) and by the garbage
collector; Problems cannot be copied; threads."""

from __future__ import annotations

import copy
import gc
import pickle
import threading
import weakref

import numpy as np
import pytest

import trifocal


def test_context_manager_frees(counting_allocator, demo_scene):
    alloc = counting_allocator()
    with trifocal.Problem(allocator=alloc) as p:
        p.add_points(demo_scene[0])
        p.add_lines(demo_scene[1])
        p.solve()
        p.refine()
        assert alloc.live
    assert p.closed and alloc.live == {}


def test_context_manager_frees_on_error(counting_allocator):
    alloc = counting_allocator()
    with pytest.raises(trifocal.TooFew):
        with trifocal.Problem(allocator=alloc) as p:
            p.add_points(np.arange(12.0).reshape(2, 6))
            p.solve()
    assert p.closed and alloc.live == {}


def test_garbage_collector_frees(counting_allocator, demo_scene):
    alloc = counting_allocator()
    p = trifocal.Problem(allocator=alloc)
    p.add_points(demo_scene[0])
    p.solve()
    r = weakref.ref(p)
    assert alloc.live
    del p
    gc.collect()
    assert r() is None and alloc.live == {}


def test_cycle_is_collected(counting_allocator):
    alloc = counting_allocator()
    p = trifocal.Problem(allocator=alloc)
    p.me = p                       # a reference cycle
    del p
    gc.collect()
    assert alloc.live == {}


def test_solve_frees_its_handle(monkeypatch, demo_scene):
    from trifocal import _capi, _solve
    made, freed = [], []
    create, destroy = _capi.problem_create, _capi.tft_problem_destroy
    monkeypatch.setattr(_solve.cap, "problem_create",
                        lambda: made.append(create()) or made[-1])
    monkeypatch.setattr(_solve.cap, "tft_problem_destroy",
                        lambda h: (freed.append(h), destroy(h)))
    trifocal.solve(*demo_scene)
    with pytest.raises(trifocal.TooFew):
        trifocal.solve(demo_scene[0][:3])
    with pytest.raises(trifocal.InvalidArgument):
        trifocal.solve(demo_scene[0], equations_per_point=3)
    assert made == freed and len(made) == 3


def test_result_outlives_the_handle(demo_scene):
    with trifocal.Problem() as p:
        p.add_points(demo_scene[0])
        p.solve()
        r = p.result()
        T = p.tensor()
    gc.collect()
    np.testing.assert_array_equal(r.tensor, T)


def test_problem_cannot_be_pickled_or_copied():
    with trifocal.Problem() as p:
        with pytest.raises(TypeError):
            pickle.dumps(p)
        with pytest.raises(TypeError):
            copy.copy(p)
        with pytest.raises(TypeError):
            copy.deepcopy(p)


def test_result_pickles(demo_scene):
    r = trifocal.solve(*demo_scene)
    r2 = pickle.loads(pickle.dumps(r))
    np.testing.assert_array_equal(r2.tensor, r.tensor)
    assert r2.residuals == r.residuals


def test_separate_handles_in_threads(demo_scene):
    ref = trifocal.solve(*demo_scene)
    out, errors = [], []

    def work():
        try:
            for _ in range(5):
                out.append(trifocal.solve(*demo_scene))
        except Exception as e:  # pragma: no cover
            errors.append(e)
    ts = [threading.Thread(target=work) for _ in range(4)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    assert not errors and len(out) == 20
    for r in out:
        np.testing.assert_array_equal(r.tensor, ref.tensor)


def test_shared_problem_with_close_race(demo_scene):
    """One Problem used and closed from several threads: each call either
    works or raises Misuse; never a crash or a use after free."""
    for _ in range(10):
        p = trifocal.Problem()
        p.add_points(demo_scene[0])
        seen = []

        def work():
            for _ in range(20):
                try:
                    p.solve()
                    p.tensor()
                except trifocal.Misuse:
                    seen.append("closed")
                    return
        ts = [threading.Thread(target=work) for _ in range(3)]
        for t in ts:
            t.start()
        p.close()
        for t in ts:
            t.join()
        assert p.closed
