"""Runs a campaign's shards on a Dask cluster, keeps each finished shard on disk, merges."""

import hashlib
import json
import os
import random
import sys
import time

from pylib import batch


class EngineError(Exception):
    pass


def file_sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def write_atomic(path, text):
    # A campaign stopped mid-write leaves no half shard that a rerun would take for a finished one.
    tmp = f"{path}.tmp{os.getpid()}"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)


def campaign_dir(out_root, name, binary_hash, shards):
    """binary_hash: the SHA-256 of the binary, or a list of them (a kind that runs several)."""
    spec = json.dumps({"binary_sha256": binary_hash, "shards": [a for a, _ in shards]}, sort_keys=True)
    return os.path.join(out_root, name, hashlib.sha256(spec.encode()).hexdigest()[:16])


def load_done(path, args):
    try:
        with open(path, encoding="utf-8") as f:
            shard = json.load(f)
        return shard if shard.get("args") == args else None
    except (OSError, ValueError):
        return None


class Progress(batch.Progress):
    """A campaign's progress on stderr (pylib/batch.Progress, counted in walks): the shards done
    and the steps a second beside the walks, and finished when every shard is."""

    def __init__(self, name, total_shards, total_walks, out=sys.stderr):
        self.total_shards, self.shards, self.steps = total_shards, 0, 0
        super().__init__(name, total_walks, "walk", out)
        self.last = 0.0  # the first shard's line at once

    def detail(self, elapsed_s):
        rate = self.steps / elapsed_s if elapsed_s > 0 else 0
        return f"{self.shards}/{self.total_shards} shards, ", f", {rate:.1f} steps/s"

    def finished(self):
        return self.shards == self.total_shards

    def add(self, walks, steps, force=False):
        self.shards += 1
        self.steps += steps
        super().add(walks, force)


def shard_function():
    """engine.shard.run_shard as a function of a module that no worker can import, so that Dask
    sends its code (cloudpickle by value): workers need the build and Dask, not tools/."""
    import types

    from . import shard

    with open(shard.__file__, encoding="utf-8") as f:
        source = f.read()
    module = types.ModuleType("campaign_engine_shard")
    exec(compile(source, shard.__file__, "exec"), module.__dict__)  # noqa: S102 (our own file)
    return module.run_shard


def start_client(scheduler, workers):
    import logging

    from dask.distributed import Client, LocalCluster

    if scheduler:
        try:
            return Client(scheduler, timeout="20s"), None
        except (OSError, TimeoutError) as e:
            raise EngineError(f"cannot reach the Dask scheduler at {scheduler}: {e}") from None
    cluster = LocalCluster(
        n_workers=workers,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        protocol="tcp",
        dashboard_address=None,
        worker_dashboard_address=None,
        memory_limit=0,
        silence_logs=logging.ERROR,
    )
    return Client(cluster), cluster


def run_campaign(campaign, binary, out_root, name, scheduler=None, workers=1, shuffle=None, log=sys.stderr):
    from dask.distributed import as_completed

    if not os.access(binary, os.X_OK):
        raise EngineError(f"{binary} not found: build first (tools/build)")
    shards = campaign.shards()
    hashed = campaign.hashed_files(binary) if hasattr(campaign, "hashed_files") else [binary]
    for path in hashed:
        if not os.access(path, os.R_OK):
            raise EngineError(f"{path} not found: build first (tools/build)")
    hashes = [file_sha256(p) for p in hashed]
    directory = campaign_dir(out_root, name, hashes[0] if len(hashes) == 1 else hashes, shards)
    os.makedirs(directory, exist_ok=True)
    paths = [os.path.join(directory, f"shard-{i:05d}.json") for i in range(len(shards))]
    done = {i: s for i, (p, (args, _)) in enumerate(zip(paths, shards)) if (s := load_done(p, args)) is not None}
    todo = [i for i in range(len(shards)) if i not in done]
    if shuffle is not None:
        random.Random(shuffle).shuffle(todo)
    total_walks = sum(w for _, w in shards)
    print(
        f"{name}: {len(shards)} shards ({total_walks} walks) in {directory}; {len(done)} already done, {len(todo)} to run",
        file=log,
        flush=True,
    )

    started = time.time()
    cluster_seconds = 0.0
    workers_used = {}
    if todo:
        run_shard = shard_function()
        progress = None
        client, cluster = start_client(scheduler, workers)
        cluster_seconds = time.time() - started
        try:
            n_workers = len(client.scheduler_info()["workers"])
            print(
                f"{name}: {'scheduler ' + scheduler if scheduler else 'local cluster'}, {n_workers} workers",
                file=log,
                flush=True,
            )
            progress = Progress(name, len(todo), sum(shards[i][1] for i in todo), log)
            futures = {
                client.submit(
                    run_shard,
                    binary,
                    shards[i][0],
                    key=f"shard-{os.path.basename(directory)}-{i}",
                    pure=False,
                    priority=-k,
                ): i
                for k, i in enumerate(todo)
            }
            for future in as_completed(futures):
                i = futures[future]
                r = future.result()
                if r["exit_code"] not in campaign.ok_exit_codes or not r["text"]:
                    raise EngineError(
                        f"shard {i} failed (exit {r['exit_code']}) on {r['worker']}: "
                        f"{' '.join(shards[i][0])}\n{r['error'].strip()}"
                    )
                result = json.loads(r["text"])
                record = {
                    "shard": i,
                    "args": shards[i][0],
                    "exit_code": r["exit_code"],
                    "worker": r["worker"],
                    "seconds": r["seconds"],
                    "result": result,
                }
                write_atomic(paths[i], json.dumps(record, indent=1) + "\n")
                done[i] = record
                workers_used[r["worker"]] = workers_used.get(r["worker"], 0) + 1
                progress.add(shards[i][1], campaign.steps_walked(result))
        finally:
            if progress is not None:
                progress.close()
            client.close()
            if cluster is not None:
                cluster.close()
    wall = time.time() - started

    records = [done[i] for i in range(len(shards))]
    merged = (
        campaign.merge_records(records)
        if hasattr(campaign, "merge_records")
        else campaign.merge([r["result"] for r in records])
    )
    text = json.dumps(merged, indent=2) + "\n"
    write_atomic(os.path.join(directory, "result.json"), text)
    steps_run = sum(campaign.steps_walked(done[i]["result"]) for i in todo)
    run = {
        "name": name,
        "directory": directory,
        "shards": len(shards),
        "shards_run": len(todo),
        "shards_skipped": len(shards) - len(todo),
        "wall_seconds": wall,
        "cluster_start_seconds": cluster_seconds,
        "steps_run": steps_run,
        "steps_per_second": steps_run / wall if todo and wall > 0 else None,
        "workers": workers_used,
        "scheduler": scheduler or "local",
        "local_workers": None if scheduler else workers,
    }
    write_atomic(os.path.join(directory, "run.json"), json.dumps(run, indent=2) + "\n")
    return merged, text, run
