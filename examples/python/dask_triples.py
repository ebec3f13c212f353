#!/usr/bin/env python3
"""Solve many triples of views with trifocal on a dask.distributed cluster.

    dask_triples.py vgg DATA_DIR [--out results.csv]
    dask_triples.py synthetic [--count 5000] [--seed 1] [--out results.csv]
    dask_triples.py check [DATA_DIR] [--repeat 5]

vgg: every triple of consecutive views of each Oxford VGG set in DATA_DIR
(shared/data/README.md gives the format), on the points and lines matched
in all three views. synthetic: a batch of seeded synthetic scenes, made on
the workers from their seeds. Both gather one table (CSV, and Parquet when
pyarrow is installed): counts, residuals, refinement, tensor entries and
the tensor's distance from the reference (or true) cameras' tensor.

check (CI): the VGG triples of DATA_DIR (default $TFT_DATA_DIR) on a
2-worker LocalCluster must give the same results, bit for bit, as a
sequential run in this process; prints the throughput (triples/s) of 1 and
of 2 workers. Exit 1 if they differ; skipped (exit 0, said so) when the
data folder is absent.

A LocalCluster of --workers processes is started unless --scheduler
ADDRESS names a running scheduler; its workers need numpy, dask and the
trifocal wheel (README.md).
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import sys
import time
from typing import Any, Dict, List, Sequence, Tuple

import distributed_run as dr
import results_table
import solve_triple
import vgg_reader

Row = Dict[str, Any]


def chunked(items: Sequence[Any], size: int) -> List[Sequence[Any]]:
    return [items[i:i + size] for i in range(0, len(items), size)]


def vgg_triples(data_dir: str) -> List[vgg_reader.Triple]:
    return [t for s in vgg_reader.read_sets(data_dir)
            for t in s.consecutive()]


def report(rows: List[Row], seconds: float, workers: int, out: str) -> None:
    failed = [r for r in rows if r["error"]]
    files = results_table.write(out, rows, solve_triple.COLUMNS)
    print("%d triples (%d failed) on %d worker(s) in %.2f s: %.1f "
          "triples/s (load average %.1f); table: %s" % (
              len(rows), len(failed), workers, seconds, len(rows) / seconds,
              os.getloadavg()[0], ", ".join(files)))
    for r in failed:
        print("  %s: %s" % (r["triple"], r["error"]))


def cmd_vgg(args: argparse.Namespace) -> int:
    triples = vgg_triples(args.data_dir)
    with dr.connect(args.scheduler, args.workers) as client:
        rows, seconds = dr.run(client, solve_triple.solve_triples,
                               chunked(triples, args.chunk), {})
        report(rows, seconds, dr.workers_of(client), args.out)
    return 0


def cmd_synthetic(args: argparse.Namespace) -> int:
    seeds = list(range(args.seed, args.seed + args.count))
    with dr.connect(args.scheduler, args.workers) as client:
        rows, seconds = dr.run(client, solve_triple.solve_seeds,
                               chunked(seeds, args.chunk), {})
        report(rows, seconds, dr.workers_of(client), args.out)
    return 0


def same(a: Any, b: Any) -> bool:
    """Equal, NaN equal to NaN (a bit-for-bit comparison of results)."""
    if isinstance(a, float) and isinstance(b, float):
        return a == b or (math.isnan(a) and math.isnan(b))
    return bool(a == b)


def differences(ref: List[Row], got: List[Row]) -> List[str]:
    """Where got differs from ref, column by column."""
    if [r["triple"] for r in ref] != [r["triple"] for r in got]:
        return ["the triples differ or come in another order"]
    return ["%s: %s %r != %r" % (a["triple"], c, a[c], b[c])
            for a, b in zip(ref, got) for c in solve_triple.RESULT_COLUMNS
            if not same(a[c], b[c])]


def throughput(workers: int, triples: List[vgg_reader.Triple],
               repeat: int) -> Tuple[float, List[Row]]:
    """Triples per second of a fresh LocalCluster of `workers` workers on
    the triples repeated `repeat` times (one triple a task), and the rows
    of the first pass."""
    with dr.connect(None, workers) as client:
        first, _ = dr.run(client, solve_triple.solve_triples,
                          chunked(triples, 1), {})
        rows, seconds = dr.run(client, solve_triple.solve_triples,
                               chunked(triples * repeat, 1), {})
    return len(rows) / seconds, first


def cmd_check(args: argparse.Namespace) -> int:
    data = args.data_dir or os.environ.get("TFT_DATA_DIR", "")
    if not data or not os.path.isdir(data):
        print("dask check skipped: no data folder (give DATA_DIR or set "
              "TFT_DATA_DIR; %r is absent)" % data)
        return 0
    triples = vgg_triples(data)
    start = time.perf_counter()
    sequential = solve_triple.solve_triples(triples, {})
    seq_rate = len(triples) / (time.perf_counter() - start)
    rate1, rows1 = throughput(1, triples, args.repeat)
    rate2, rows2 = throughput(2, triples, args.repeat)
    results_table.write(args.out, rows2, solve_triple.COLUMNS)
    bad = differences(sequential, rows2) + differences(sequential, rows1)
    print("dask check: %d VGG triples from %s; 2-worker LocalCluster vs "
          "sequential: %s" % (len(triples), data,
                              "identical (bit for bit)" if not bad else
                              "%d differences" % len(bad)))
    for line in bad[:20]:
        print("  " + line)
    print("throughput (%d triples a run, one a task; %s, %d cores, load "
          "average %.1f): sequential in-process %.1f/s, 1 worker %.1f/s, "
          "2 workers %.1f/s (x%.2f)" % (
              len(triples) * args.repeat, platform.node(),
              os.cpu_count() or 0, os.getloadavg()[0], seq_rate, rate1,
              rate2, rate2 / rate1))
    return 1 if bad else 0


def parse(argv: List[str]) -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="mode", required=True)
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--out", default="dask_triples.csv",
                        help="table path (.csv; .parquet beside it with "
                             "pyarrow)")
    run = argparse.ArgumentParser(add_help=False, parents=[common])
    run.add_argument("--scheduler", metavar="ADDRESS",
                     help="a running scheduler, e.g. tcp://host:8786 "
                          "(default: a LocalCluster)")
    run.add_argument("--workers", type=int, default=2,
                     help="LocalCluster worker processes (default 2)")
    p = sub.add_parser("vgg", parents=[run], help="VGG consecutive triples")
    p.add_argument("data_dir")
    p.add_argument("--chunk", type=int, default=1, help="triples a task")
    p = sub.add_parser("synthetic", parents=[run], help="synthetic batch")
    p.add_argument("--count", type=int, default=5000)
    p.add_argument("--seed", type=int, default=1, help="first seed")
    p.add_argument("--chunk", type=int, default=100, help="scenes a task")
    p = sub.add_parser("check", parents=[common],
                       help="2 workers vs sequential, and throughput")
    p.add_argument("data_dir", nargs="?")
    p.add_argument("--repeat", type=int, default=5,
                   help="passes over the triples for the throughput")
    return ap.parse_args(argv)


def main(argv: List[str]) -> int:
    args = parse(argv)
    return {"vgg": cmd_vgg, "synthetic": cmd_synthetic,
            "check": cmd_check}[args.mode](args)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
