#!/usr/bin/env python3
"""Integration tests of tools/campaign-engine on real, tiny dwell campaigns (reference plant).
Usage: test_campaign_engine.py ROOT BUILD_DIR workers|kinds|resume|kill|external"""

import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time

import psutil

ROOT, BUILD = sys.argv[1], sys.argv[2]
ENGINE = os.path.join(ROOT, "tools", "campaign-engine")
CAMPAIGN = os.path.join(BUILD, "bin", "campaign")
# Six masses spread over the library, a few random switches each.
TINY = ["dwell", "--masses-g", "7,63,150,222,305,391", "--steps", "8"]


def fail(message):
    print(f"FAIL: {message}", file=sys.stderr)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)


def engine(out, *args, check_rc=True):
    cmd = [ENGINE, *TINY, "--build-dir", BUILD, "--out", out, *args]
    print("+ " + " ".join(cmd), flush=True)
    p = subprocess.run(cmd, capture_output=True, text=True, check=False)
    sys.stderr.write(p.stderr[-3000:])
    print(p.stdout, end="")
    if check_rc and p.returncode not in (0, 3):
        fail(f"engine exited {p.returncode}")
    return p


def result_dir(out):
    (name,) = os.listdir(out)
    (h,) = os.listdir(os.path.join(out, name))
    return os.path.join(out, name, h)


def merged_bytes(out):
    with open(os.path.join(result_dir(out), "result.json"), "rb") as f:
        return f.read()


def run_info(out):
    with open(os.path.join(result_dir(out), "run.json"), encoding="utf-8") as f:
        return json.load(f)


def test_workers(tmp):
    one = engine(f"{tmp}/one", "--workers", "1")
    check(one.returncode in (0, 3), "1 worker")
    engine(f"{tmp}/two", "--workers", "2", "--walks-per-shard", "1", "--shuffle", "7")
    check(
        len(run_info(f"{tmp}/two")["workers"]) == 2,
        f"2 workers did not both run shards: {run_info(f'{tmp}/two')['workers']}",
    )
    check(
        merged_bytes(f"{tmp}/one") == merged_bytes(f"{tmp}/two"),
        "1 worker (4 masses a shard) and 2 workers (1 a shard, shuffled) merged different bytes",
    )
    merged = json.loads(merged_bytes(f"{tmp}/one"))
    check(merged["controller_switches"] > 0, "no random switches: the seeds are not exercised")
    check(
        [w["seed"] for w in merged["walks"]] == [999 + g for g in (7, 63, 150, 222, 305, 391)],
        "dwell seeds are not 999 + grams",
    )
    # The same walks in one process of build/bin/campaign, all masses together.
    direct = os.path.join(tmp, "direct.json")
    subprocess.run([CAMPAIGN, *TINY, "--jobs", "2", "--json", direct], stdout=subprocess.DEVNULL, check=False)
    with open(direct, encoding="utf-8") as f:
        whole = {k: v for k, v in json.load(f).items() if k not in ("wall_seconds", "steps_per_second", "jobs")}
    check(whole == merged, "the merged shards differ from one campaign process over all the masses")


def test_kinds(tmp):
    """Convergence and energy: shards merged from 2 workers, shuffled, equal one campaign process."""
    for kind, args in (
        ("convergence", ["--masses-g", "0,160,330", "--steps", "4", "--modes", "bracket,binary"]),
        ("energy", ["--masses-g", "120,310", "--steps", "3", "--modes", "bracket,bank9"]),
    ):
        out = f"{tmp}/{kind}"
        cmd = [
            ENGINE,
            kind,
            *args,
            "--build-dir",
            BUILD,
            "--out",
            out,
            "--workers",
            "2",
            "--walks-per-shard",
            "1",
            "--shuffle",
            "3",
        ]
        print("+ " + " ".join(cmd), flush=True)
        p = subprocess.run(cmd, capture_output=True, text=True, check=False)
        print(p.stdout, end="")
        check(p.returncode == 0, f"{kind}: engine exited {p.returncode}: {p.stderr[-2000:]}")
        direct = os.path.join(tmp, f"{kind}.json")
        subprocess.run([CAMPAIGN, kind, *args, "--jobs", "2", "--json", direct], stdout=subprocess.DEVNULL, check=True)
        with open(direct, encoding="utf-8") as f:
            whole = json.load(f)
        merged = json.loads(merged_bytes(out))
        check(run_info(out)["shards"] > 1, f"{kind}: one shard only")
        check(whole == merged, f"{kind}: merged shards differ from one campaign process")


def test_resume(tmp):
    out = f"{tmp}/r"
    engine(out, "--workers", "1", "--walks-per-shard", "2")
    first = merged_bytes(out)
    shards = sorted(p for p in os.listdir(result_dir(out)) if p.startswith("shard-"))
    check(len(shards) == 3, f"expected 3 shard files, found {shards}")
    engine(out, "--workers", "1", "--walks-per-shard", "2")
    info = run_info(out)
    check(info["shards_run"] == 0 and info["shards_skipped"] == 3, f"rerun did not skip finished shards: {info}")
    os.remove(os.path.join(result_dir(out), shards[1]))
    with open(os.path.join(result_dir(out), shards[2]), "w", encoding="utf-8") as f:
        f.write('{"shard": 2, "args": [')  # a half-written file is not a finished shard
    engine(out, "--workers", "1", "--walks-per-shard", "2")
    info = run_info(out)
    check(info["shards_run"] == 2 and info["shards_skipped"] == 1, f"rerun after losing two shards: {info}")
    check(merged_bytes(out) == first, "resumed campaign merged different bytes")


def test_kill(tmp):
    engine(f"{tmp}/ref", "--workers", "1", "--steps", "30")
    out = f"{tmp}/k"
    cmd = [
        ENGINE,
        *TINY,
        "--steps",
        "30",
        "--walks-per-shard",
        "1",
        "--workers",
        "2",
        "--build-dir",
        BUILD,
        "--out",
        out,
    ]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    me = psutil.Process(proc.pid)
    victim = walk = None
    deadline = time.time() + 120
    while victim is None and time.time() < deadline and proc.poll() is None:
        for child in me.children(recursive=True):
            try:
                if child.exe() == os.path.realpath(CAMPAIGN) and child.parent().pid != proc.pid:
                    walk, victim = child, child.parent()
                    break
            except psutil.Error:
                pass
        time.sleep(0.05)
    check(victim is not None, "no shard process seen running under a worker")
    masses = walk.cmdline()[walk.cmdline().index("--masses-g") + 1]
    os.kill(victim.pid, signal.SIGKILL)
    print(f"killed worker {victim.pid} while it ran the shard for {masses} g", flush=True)
    try:
        walk.wait(10)  # the shard dies with its worker (PR_SET_PDEATHSIG)
    except psutil.TimeoutExpired:
        fail("the killed worker's shard process kept running")
    stdout, stderr = proc.communicate(timeout=300)
    sys.stderr.write(stderr[-3000:])
    print(stdout, end="")
    check(proc.returncode in (0, 3), f"campaign with a killed worker exited {proc.returncode}")
    check(merged_bytes(out) == merged_bytes(f"{tmp}/ref"), "a killed worker changed the merged result")
    d = result_dir(out)
    for name in os.listdir(d):
        if name.startswith("shard-"):
            with open(os.path.join(d, name), encoding="utf-8") as f:
                rec = json.load(f)
            if rec["args"][rec["args"].index("--masses-g") + 1] == masses:
                check(
                    not rec["worker"].endswith(f":{victim.pid}"), "the killed shard is recorded from the killed worker"
                )
                return
    fail(f"no shard file for {masses} g")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


DASK_SCHEDULER = [sys.executable, "-m", "distributed.cli.dask_scheduler"]
DASK_WORKER = [sys.executable, "-m", "distributed.cli.dask_worker"]


def test_external(tmp):
    engine(f"{tmp}/local")
    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    # The Dask CLI through this python3's own modules: pip may put no `dask` command on PATH
    # (pyenv without a rehash), and a `dask` on PATH may belong to another Python.
    procs = [
        subprocess.Popen(
            [*DASK_SCHEDULER, "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
    ]
    try:
        for _ in range(2):
            procs.append(
                subprocess.Popen(
                    [*DASK_WORKER, address, "--host", "127.0.0.1", "--nthreads", "1", "--no-dashboard"],
                    stdout=subprocess.DEVNULL,
                    stderr=subprocess.DEVNULL,
                )
            )
        from dask.distributed import Client

        with Client(address, timeout="60s") as c:
            c.wait_for_workers(2, timeout=60)
        engine(f"{tmp}/ext", "--scheduler", address, "--walks-per-shard", "1")
        info = run_info(f"{tmp}/ext")
        worker_pids = {p.pid for w in procs[1:] for p in psutil.Process(w.pid).children(recursive=True)}
        ran = {int(w.rsplit(":", 1)[1]) for w in info["workers"]}
        check(ran and ran <= worker_pids, f"shards ran on {ran}, not on the started workers {worker_pids}")
        check(info["scheduler"] == address, f"not run on the scheduler: {info}")
        check(
            merged_bytes(f"{tmp}/ext") == merged_bytes(f"{tmp}/local"),
            "external cluster and local run merged different bytes",
        )
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in reversed(procs):
            try:
                p.wait(20)
            except subprocess.TimeoutExpired:
                p.kill()


TESTS = {
    "workers": test_workers,
    "kinds": test_kinds,
    "resume": test_resume,
    "kill": test_kill,
    "external": test_external,
}

if __name__ == "__main__":
    with tempfile.TemporaryDirectory(prefix="engine-test-") as tmp:
        TESTS[sys.argv[3]](tmp)
    print(f"engine {sys.argv[3]}: ok")
