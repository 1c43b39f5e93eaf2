"""A cyclictest-like sleeper per CPU beside the processes being measured: cyclictest at a 1 ms
interval, SCHED_FIFO at the given priority, memory locked, a 1 us histogram to 2 ms. Its wake-up
latency is what the machine does to any thread on that CPU in the same run (its maximum is the
longest stall), so loop figures can be judged against it."""

import json
import shutil
import signal
import subprocess


def start(seconds, cpus_priorities, tag):
    """cpus_priorities: [(cpu, priority), ...]. Returns handles for results(), [] without cyclictest."""
    if not shutil.which("cyclictest"):
        return []
    out = []
    for cpu, prio in cpus_priorities:
        path = f"/tmp/sleeper_{tag}_cpu{cpu}.json"
        out.append(
            (
                cpu,
                path,
                subprocess.Popen(
                    [
                        "cyclictest",
                        "-t1",
                        f"-a{cpu}",
                        "-i1000",
                        f"-D{max(1, int(round(seconds)))}",
                        f"-p{prio}",
                        "-m",
                        "-q",
                        "-h2000",
                        f"--json={path}",
                    ],
                    stdout=subprocess.DEVNULL,
                    stderr=subprocess.DEVNULL,
                ),
            )
        )
    return out


def results(handles, timeout_s=30):
    """{"cpu0": {"max_us", "avg_us", "p50_us", "p99_us", "cycles", "over_2ms"}, ...} for the sleepers that finished.
    A sleeper still running (the measurement ended early) is stopped with SIGINT: cyclictest then writes its
    results for the time it ran."""
    res = {}
    for cpu, path, p in handles:
        if p.poll() is None:
            p.send_signal(signal.SIGINT)
        try:
            p.wait(timeout=timeout_s)
            t = json.load(open(path))["thread"]["0"]
        except (subprocess.TimeoutExpired, OSError, ValueError, KeyError):
            p.kill()
            continue
        hist = {int(k): v for k, v in t.get("histogram", {}).items()}
        total = sum(hist.values())

        def pct(q):
            seen = 0
            for k in sorted(hist):
                seen += hist[k]
                if total and seen >= q * total:
                    return k
            return None

        res[f"cpu{cpu}"] = {
            "max_us": t["max"],
            "avg_us": t["avg"],
            "p50_us": pct(0.5),
            "p99_us": pct(0.99),
            "cycles": t["cycles"],
            "over_2ms": t["cycles"] - total,
        }
    return res
