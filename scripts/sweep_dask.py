"""Runs an mrsim sweep plan on a Dask cluster: the plan's cases cut into interleaved shards
(`mrsim sweep PLAN --shard I/N`), each shard one Dask task, a failed shard retried (it resumes
from its journal), and the parts merged (`mrsim sweep merge`) into the same table a
single-process `mrsim sweep PLAN` writes.

The workers run the mrsim binary and write their part files into --out, so on a cluster --out
and the binary must be on a file system every worker sees.
"""

import argparse
import json
import os
import pathlib
import shutil
import subprocess
import sys
import time


def run_shard(mrsim, plan, out, index, count, threads):
    """One shard on a worker: `mrsim sweep PLAN --shard I/N`; a failure raises, so Dask retries."""
    cmd = [mrsim, "sweep", plan, "--shard", f"{index}/{count}", "--out", out,
           "--threads", str(threads)]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"shard {index}/{count} failed with exit code {done.returncode}: "
                           f"{done.stderr.strip()}")
    return index


def default_mrsim():
    """The mrsim binary: $MRSIM, the build directory's, or the one on PATH."""
    if os.environ.get("MRSIM"):
        return os.environ["MRSIM"]
    target = os.environ.get("CARGO_TARGET_DIR",
                            str(pathlib.Path(__file__).resolve().parent.parent / "target"))
    built = pathlib.Path(target) / "debug" / "mrsim"
    return str(built) if built.exists() else (shutil.which("mrsim") or "mrsim")


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog="Example: scripts/sweep-dask docs/sweeps/qualification.toml "
                                       "--out out/sweep-dask --workers 2")
    p.add_argument("plan", help="the plan file (PLAN.toml)")
    p.add_argument("--out", default="out/sweep-dask", help="directory of the parts and the merged table")
    p.add_argument("--scheduler", help="address of a running Dask scheduler (tcp://host:8786); "
                                       "default: a LocalCluster on this machine")
    p.add_argument("--workers", type=int, default=2, help="LocalCluster workers (default 2)")
    p.add_argument("--shards", type=int, help="number of shards (default: 4 per worker)")
    p.add_argument("--threads", type=int, default=1, help="threads per shard (default 1)")
    p.add_argument("--retries", type=int, default=2, help="retries of a failed shard (default 2)")
    p.add_argument("--mrsim", default=default_mrsim(), help="the mrsim binary")
    p.add_argument("--json", help="write the run's timing (wall_time_s, shards, workers) as JSON")
    a = p.parse_args(argv)
    if a.workers < 1 or (a.shards is not None and a.shards < 1) or a.retries < 0 or a.threads < 0:
        p.error("--workers and --shards must be at least 1, --retries and --threads not negative")
    return a


def check_plan(mrsim, plan):
    """Fails with the plan's line before any worker starts when the plan is bad."""
    if not pathlib.Path(plan).is_file():
        sys.exit(f"error: cannot read the plan {plan}")
    check = subprocess.run([mrsim, "sweep", plan, "--check"], capture_output=True, text=True)
    if check.returncode != 0:
        sys.exit(check.stderr.strip() or f"error: {mrsim} failed")


def run(client, plan, out, shards=None, threads=1, retries=2, mrsim=None):
    """Runs `plan` on the cluster `client` is connected to: `shards` shard tasks (default 4 per
    worker), each retried up to `retries` times, then merges them into out/cases.parquet.
    Returns the number of shards and of workers. Usable from any Dask set-up, e.g. a
    dask-jobqueue SLURMCluster (see the README)."""
    mrsim = mrsim or default_mrsim()
    check_plan(mrsim, plan)
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    client.wait_for_workers(1)
    workers = len(client.scheduler_info()["workers"])
    shards = shards or 4 * max(workers, 1)
    futures = [client.submit(run_shard, mrsim, str(pathlib.Path(plan).resolve()), str(out.resolve()),
                             i, shards, threads, retries=retries, pure=False,
                             key=f"mrsim-shard-{i}-of-{shards}")
               for i in range(1, shards + 1)]
    client.gather(futures)
    parts = [str(out / f"part-{i}-of-{shards}.parquet") for i in range(1, shards + 1)]
    merged = subprocess.run([mrsim, "sweep", "merge", *parts, "--out", str(out)], text=True)
    if merged.returncode != 0:
        sys.exit(merged.returncode)
    return shards, workers


def main(argv):
    a = parse_args(argv)
    from dask.distributed import Client, LocalCluster

    check_plan(a.mrsim, a.plan)
    start = time.perf_counter()
    if a.scheduler:
        with Client(a.scheduler) as client:
            shards, workers = run(client, a.plan, a.out, a.shards, a.threads, a.retries, a.mrsim)
    else:
        with LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                          dashboard_address=None) as cluster, Client(cluster) as client:
            shards, workers = run(client, a.plan, a.out, a.shards, a.threads, a.retries, a.mrsim)
    wall = time.perf_counter() - start
    out = pathlib.Path(a.out)
    print(f"sweep-dask: {shards} shards on {workers} workers in {wall:.1f} s -> {out / 'cases.parquet'}")
    if a.json:
        pathlib.Path(a.json).write_text(json.dumps(
            {"wall_time_s": wall, "shards": shards, "workers": workers}, indent=2) + "\n")


if __name__ == "__main__":
    main(sys.argv[1:])
