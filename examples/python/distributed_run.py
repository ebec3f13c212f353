# mypy: disallow-untyped-calls=False
# (distributed's API carries no type annotations)
"""Running tasks on a dask.distributed cluster: a LocalCluster of worker
processes by default, or the scheduler at an address (a real cluster,
whose workers have the trifocal wheel installed). The example's own
modules are uploaded to the workers, so nothing but the wheel and numpy
needs installing there."""

from __future__ import annotations

import logging
import os
import time
from contextlib import contextmanager
from typing import Any, Callable, Dict, Iterator, List, Optional, Sequence
from typing import Tuple

from distributed import Client, LocalCluster

import solve_triple

HERE = os.path.dirname(os.path.abspath(__file__))
#: what a worker imports, in dependency order
MODULES = ("vgg_reader.py", "synthetic_scenes.py", "solve_triple.py")

Row = Dict[str, Any]


@contextmanager
def connect(scheduler: Optional[str], workers: int) -> Iterator[Client]:
    """A client of the scheduler at `scheduler`, or of a new LocalCluster
    of `workers` single-threaded worker processes; the task modules
    uploaded and imported on every worker."""
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # local workers
    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1,
                               processes=True, dashboard_address=None,
                               silence_logs=logging.ERROR)
        client = Client(cluster)
    try:
        for name in MODULES:
            client.upload_file(os.path.join(HERE, name), load=True)
        client.run(solve_triple.warm_up)    # the library loads before timing
        yield client
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def workers_of(client: Client) -> int:
    return len(client.scheduler_info()["workers"])


def run(client: Client, task: Callable[..., List[Row]],
        chunks: Sequence[Sequence[Any]],
        options: Dict[str, Any]) -> Tuple[List[Row], float]:
    """task(chunk, options) for every chunk on the cluster: the rows in
    chunk order and the wall-clock seconds from submitting to the last
    result."""
    start = time.perf_counter()
    futures = client.map(task, list(chunks), options=options, pure=False)
    parts = client.gather(futures)
    seconds = time.perf_counter() - start
    return [row for part in parts for row in part], seconds
