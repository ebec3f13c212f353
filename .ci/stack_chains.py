#!/usr/bin/env python3
"""stack_chains.py - the deepest call chain of the core's public entry points.

    stack_chains.py [--root ROOT] [--frame-bound B] [--chain-bound B]
                    [--top N] [--brief] CI...

CI: the .ci files GCC writes with -fcallgraph-info=su (one per object,
VCG format): every function the object defines, with its frame as
-fstack-usage reports it ("N bytes (static)", "(dynamic,bounded)": N is
the bound; "(dynamic)" alone: a VLA or alloca, unbounded), and every call
it makes after inlining. The calls of all objects are joined by symbol
name (a static function's node carries its file, so two files may define
the same name), and for every public entry point (tft_*) the chain of
nested calls with the largest sum of frames is found. Fails (exit 1) when
a frame exceeds --frame-bound, is unbounded, the calls recurse (no bound
exists), an indirect call has no known targets, or a chain of an entry
point exceeds --chain-bound; prints the worst chain and the deepest entry
points.

Leaves, counted as 0 bytes (the figure is the core's own stack; the
caller adds what these take):
  - functions the core does not define: libm, libc (memcpy, memset,
    realloc, ...) and LAPACKE/BLAS (LAPACK's own frames: footprint.sh
    measures OpenBLAS's dgesvd separately);
  - indirect calls to the caller's allocator hook (tft_alloc_fn) and the
    benchmark's step hook of the LM (lm.c; NULL in the library).
Indirect calls whose targets are the core's own functions are followed
through INDIRECT below: the library's two allocator hooks (the default
over malloc and the arena of caller memory) and normalize.c's callbacks.
"""
import argparse
import re
import sys

NODE = re.compile(r'node: \{ title: "([^"]*)" label: "([^"]*)"')
EDGE = re.compile(r'edge: \{ sourcename: "([^"]*)" targetname: "([^"]*)"')
FRAME = re.compile(r"\\n(\d+) bytes \(([a-z,]+)\)")
INDIRECT_CALL = "__indirect_call"

# Caller (function name) -> core functions its indirect calls may reach.
# Every indirect call of the core must be listed, so a new one is noticed.
HOOKS = ["tfti_default_alloc", "tfti_arena_fn"]
INDIRECT = {
    "tfti_alloc": HOOKS,
    "tfti_grow": HOOKS,
    "tfti_free": HOOKS,
    "tft_problem_create_with": HOOKS,
    "tft_problem_destroy": HOOKS,
    "each_point": ["centroid_fn", "spread_fn"],
    # lp->solve_step (lm.c's fixed-lambda step, trust.c's trust-region
    # step): only the benchmark sets it
    "tfti_lm_run": [],
    "tfti_lm_trust_step": [],
}


def short_name(title):
    """Function name of a node title ("path:name.constprop.0" -> name)."""
    name = title.rsplit(":", 1)[-1]
    return name.split(".", 1)[0]


def load(paths, root):
    """Frames {title: (bytes, kind, where)} and calls {title: [callee]}."""
    frames, calls = {}, {}
    for path in paths:
        with open(path) as f:
            text = f.read().replace(root, "")
        for title, label in NODE.findall(text):
            m = FRAME.search(label)
            if m:  # a definition (declarations carry no frame)
                where = label.split("\\n")[1] if "\\n" in label else ""
                frames[title] = (int(m.group(1)), m.group(2), where)
                calls.setdefault(title, [])
        for src, dst in EDGE.findall(text):
            calls.setdefault(src, []).append(dst)
    return frames, calls


def named(by_name, frames, src, target):
    """The functions called target that src can reach: a static one of
    src's file, else the global one."""
    here = frames[src][2].split(":")[0]
    cands = by_name.get(target, [])
    local = [t for t in cands if ":" in t and frames[t][2].startswith(here)]
    return local or [t for t in cands if ":" not in t]


def resolve(frames, calls):
    """Callee titles of each function: globals by name, statics by title,
    indirect calls by INDIRECT; returns (graph, errors)."""
    by_name = {}
    for title in frames:
        by_name.setdefault(short_name(title), []).append(title)
    graph, errors = {}, []
    for src, dsts in calls.items():
        if src not in frames:
            continue
        out = set()
        for dst in dsts:
            if dst == INDIRECT_CALL:
                name = short_name(src)
                if name not in INDIRECT:
                    errors.append("%s: an indirect call with no known targets"
                                  " (add them to INDIRECT)" % src)
                    continue
                for target in INDIRECT[name]:
                    out.update(named(by_name, frames, src, target))
            elif dst in frames:
                out.add(dst)
            # else: outside the core (libc, libm, LAPACK): a leaf
        graph[src] = sorted(out)
    return graph, errors


def deepest(graph, frames):
    """{title: (bytes, chain)}: the deepest chain from each function;
    raises ValueError on recursion."""
    memo, active = {}, set()

    def visit(f):
        if f in memo:
            return memo[f]
        if f in active:
            raise ValueError("recursion through %s: no stack bound" % f)
        active.add(f)
        best, chain = 0, []
        for g in graph.get(f, []):
            b, c = visit(g)
            if b > best:
                best, chain = b, c
        active.discard(f)
        memo[f] = (frames[f][0] + best, [f] + chain)
        return memo[f]

    sys.setrecursionlimit(10000)
    for f in frames:
        visit(f)
    return memo


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", default="")
    ap.add_argument("--frame-bound", type=int, default=4096)
    ap.add_argument("--chain-bound", type=int, default=12288,
                    help="0: print the chains, bound none")
    ap.add_argument("--top", type=int, default=8)
    ap.add_argument("--brief", action="store_true",
                    help="the worst chain's total only, not its frames")
    ap.add_argument("ci", nargs="+")
    a = ap.parse_args()
    root = a.root.rstrip("/") + "/" if a.root else "\0"
    frames, calls = load(a.ci, root)
    graph, errors = resolve(frames, calls)
    for f, (size, kind, where) in sorted(frames.items()):
        if kind == "dynamic":
            errors.append("%s (%s): unbounded frame (VLA or alloca)" %
                          (f, where))
        elif size > a.frame_bound:
            errors.append("%s (%s): frame %d B > %d B" %
                          (f, where, size, a.frame_bound))
    try:
        memo = deepest(graph, frames)
    except ValueError as e:
        print("FAIL: %s" % e)
        return 1
    entries = sorted((memo[f][0], short_name(f), f) for f in frames
                     if short_name(f).startswith("tft_"))
    if not entries:
        print("FAIL: no public entry point (tft_*) in the call graph")
        return 1
    worst, _, top = entries[-1]
    bound = "bound %d B" % a.chain_bound if a.chain_bound > 0 else "no bound"
    print("worst chain: %d B from %s (%s; frames <= %d B)" %
          (worst, short_name(top), bound, a.frame_bound))
    if not a.brief:
        for f in memo[top][1]:
            size, kind, where = frames[f]
            print("  %6d B  %-30s %s" % (size, short_name(f), where))
    print("deepest entry points: " + ", ".join(
        "%s %d B" % (name, total) for total, name, _ in
        reversed(entries[-a.top:])))
    for total, name, _ in entries:
        if a.chain_bound > 0 and total > a.chain_bound:
            errors.append("%s: chain %d B > %d B" % (name, total,
                                                     a.chain_bound))
    for e in errors:
        print("FAIL: " + e)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
