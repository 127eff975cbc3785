#!/usr/bin/env python3
"""Fly a rotorproof campaign as K shards on a Dask cluster, then merge them.

Each shard is one Dask task that runs the rotorproof binary with --shard I/K; the
tasks write DIR/shards/shard-I-of-K.json (a directory every worker can reach), and
the merge runs here once they are all done:

    python3 tools/dask_campaign.py --binary target/release/rotorproof --shards 8 \
        --out target/campaign/big -- models/flight/hexa-nnppnp-tw25.json \
        --controller hexa-nnppnp-distributed --runs 100000 --seed 1

Without --scheduler it starts a LocalCluster on 127.0.0.1 (--workers processes, one
thread each); with --scheduler tcp://HOST:8786 it submits to a running cluster, whose
workers must see the binary, the model file and the shard directory at the same paths
(docs/campaigns-at-scale.md). Exit code: the merge's (0 every compensable run bounded,
1 not, 2 bad input), or 2 when a shard failed.
"""

import argparse
import logging
import os
import subprocess
import sys


def fly_shard(command):
    """One shard: the rotorproof command, run where the task lands."""
    try:
        from distributed import get_worker

        worker = get_worker().address
    except (ImportError, ValueError):
        worker = "local"
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    return worker, done.returncode, done.stdout, done.stderr


def parse(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--binary", required=True, help="the rotorproof binary")
    p.add_argument("--shards", type=int, required=True, help="K, the number of shards")
    p.add_argument("--out", required=True, help="the merged campaign's directory")
    p.add_argument("--shard-dir", help="where the shards write (default OUT/shards)")
    p.add_argument("--scheduler", help="a running scheduler's address (default: a LocalCluster)")
    p.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    p.add_argument("--jobs-per-shard", type=int, help="rotorproof --jobs for each shard")
    p.add_argument("campaign", nargs=argparse.REMAINDER,
                   help="after --: MODEL --controller C --runs N --seed S [--horizon T]")
    a = p.parse_args(argv)
    if a.campaign[:1] == ["--"]:
        a.campaign = a.campaign[1:]
    if a.shards < 1 or not a.campaign:
        p.error("give --shards K >= 1 and the campaign's arguments after --")
    return a


def shard_commands(a, shard_dir):
    jobs = [] if a.jobs_per_shard is None else ["--jobs", str(a.jobs_per_shard)]
    return [
        [a.binary, *jobs, "campaign", *a.campaign, "--shard", f"{i}/{a.shards}", "--out", shard_dir]
        for i in range(1, a.shards + 1)
    ]


def run_shards(a, commands):
    from distributed import Client, LocalCluster

    if a.scheduler:
        client, cluster = Client(a.scheduler), None
    else:
        cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                               host="127.0.0.1", dashboard_address=None,
                               silence_logs=logging.ERROR)
        client = Client(cluster)
    try:
        futures = [client.submit(fly_shard, c, pure=False) for c in commands]
        return client.gather(futures)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def main(argv):
    a = parse(argv)
    shard_dir = a.shard_dir or os.path.join(a.out, "shards")
    results = run_shards(a, shard_commands(a, shard_dir))
    failed = False
    for i, (worker, code, out, err) in enumerate(results, start=1):
        sys.stdout.write(f"shard {i}/{a.shards} on {worker}: exit {code}\n{out}")
        sys.stderr.write(err)
        failed |= code != 0
    if failed:
        sys.stderr.write("error: a shard failed; nothing merged\n")
        return 2
    sys.stdout.flush()
    merge = subprocess.run([a.binary, "campaign-merge", shard_dir, "--out", a.out], check=False)
    return merge.returncode


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
