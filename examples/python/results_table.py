"""The gathered rows as one table: CSV always, Parquet too when pyarrow is
installed. Floats are written with repr(), so a CSV read back gives the
same doubles (the check compares runs bit for bit)."""

from __future__ import annotations

import csv
import importlib
import math
from typing import Any, Dict, List, Sequence

Row = Dict[str, Any]


def _text(v: Any) -> str:
    if isinstance(v, float):
        return "" if math.isnan(v) else repr(v)
    return str(v)


def write_csv(path: str, rows: Sequence[Row], columns: List[str]) -> None:
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for r in rows:
            w.writerow([_text(r[c]) for c in columns])


def write_parquet(path: str, rows: Sequence[Row],
                  columns: List[str]) -> bool:
    """Write a Parquet file; False (nothing written) without pyarrow."""
    try:                            # optional: looked up, not required
        pa = importlib.import_module("pyarrow")
        pq = importlib.import_module("pyarrow.parquet")
    except ImportError:
        return False
    pq.write_table(pa.table({c: [r[c] for r in rows] for c in columns}),
                   path)
    return True


def write(path: str, rows: Sequence[Row], columns: List[str]) -> List[str]:
    """PATH.csv, and PATH.parquet when pyarrow is present (PATH may end
    in either); returns the files written."""
    base = path[:-4] if path.endswith(".csv") else (
        path[:-8] if path.endswith(".parquet") else path)
    write_csv(base + ".csv", rows, columns)
    out = [base + ".csv"]
    if write_parquet(base + ".parquet", rows, columns):
        out.append(base + ".parquet")
    return out
