"""Checks that mrsim sweep tables are identical, read by pyarrow (an independent Parquet reader):
the same rows, every column but wall_time_s equal bit for bit (NaN equal to NaN), and the same
plan fingerprint. Usage: sweep_tables.py A.parquet B.parquet [C.parquet ...]"""

import struct
import sys

import pyarrow.parquet as pq


def bits(v):
    return struct.pack("<d", v) if isinstance(v, float) else v


def load(path):
    meta = pq.read_metadata(path).metadata
    rows = pq.read_table(path).to_pylist()
    return meta[b"mrsim.plan_fingerprint"], [{k: bits(v) for k, v in r.items() if k != "wall_time_s"} for r in rows]


def main(paths):
    plan, first = load(paths[0])
    assert [r["case_index"] for r in first] == list(range(len(first))), f"{paths[0]}: rows out of order"
    for p in paths[1:]:
        other_plan, rows = load(p)
        assert other_plan == plan, f"{p}: plan {other_plan} differs from {plan}"
        assert len(rows) == len(first), f"{p}: {len(rows)} rows against {len(first)}"
        for a, b in zip(first, rows):
            diff = [k for k in a if a[k] != b[k]]
            assert not diff, f"{p}: case {a['case_index']} differs in {diff}"
    print(f"identical: {len(first)} rows in {len(paths)} tables")


if __name__ == "__main__":
    main(sys.argv[1:])
