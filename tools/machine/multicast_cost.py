#!/usr/bin/env python3
"""Where a UDP multicast send's time goes on this machine (a measurement, not a test). LCM's udpm
publish is one sendmsg on a socket with IP_MULTICAST_LOOP: the kernel delivers a copy to every
socket of the namespace that joined the group, inside the sender's system call, and wakes each
reader that waits. This sends --count datagrams of --bytes at --rate-hz from CPU 1 (SCHED_FIFO 80
when allowed) and times each sendto, with 0..3 receiving sockets that either wait in recv (every
send wakes them) or sleep and drain their socket every 10 ms (delivery without a wake-up), on
CPU 0 (a wake-up there is a cross-CPU interrupt; in a VM, a vCPU kick) or CPU 1 (the sender's).
Run it inside a private network namespace: tools/netns-run tools/machine/multicast_cost.py
Prints a markdown table (p50 / p99 / max us per case) with the load average, and --json FILE."""

import argparse
import os
import socket
import struct
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from pylib import outputs

GROUP, PORT = "239.255.76.99", 7699


def pin(cpu, fifo=0):
    os.sched_setaffinity(0, {cpu})
    if fifo:
        try:
            os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(fifo))
        except PermissionError:
            pass


def receiver(cpu, waiting):
    pin(cpu)
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM, socket.IPPROTO_UDP)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    s.bind(("", PORT))
    s.setsockopt(
        socket.IPPROTO_IP,
        socket.IP_ADD_MEMBERSHIP,
        struct.pack("4s4s", socket.inet_aton(GROUP), socket.inet_aton("0.0.0.0")),
    )
    os.write(1, b"r")  # ready
    if waiting:
        while True:
            s.recv(2048)
    s.setblocking(False)
    while True:
        time.sleep(0.01)
        try:
            while True:
                s.recv(2048)
        except BlockingIOError:
            pass


def measure(receivers, count, size, rate_hz):
    """receivers: [(cpu, waiting)]. Returns sorted send times in us."""
    pids = []
    for cpu, waiting in receivers:
        r, w = os.pipe()
        pid = os.fork()
        if pid == 0:
            os.close(r)
            os.dup2(w, 1)
            try:
                receiver(cpu, waiting)
            finally:
                os._exit(0)
        os.close(w)
        os.read(r, 1)
        os.close(r)
        pids.append(pid)
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM, socket.IPPROTO_UDP)
    s.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, 0)
    s.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_LOOP, 1)
    payload = bytes(size)
    times = []
    period = 1e9 / rate_hz
    nxt = time.monotonic_ns()
    for _ in range(count):
        nxt += period
        while time.monotonic_ns() < nxt:
            time.sleep(max(0.0, (nxt - time.monotonic_ns()) * 1e-9 - 50e-6))
        t0 = time.perf_counter_ns()
        s.sendto(payload, (GROUP, PORT))
        times.append((time.perf_counter_ns() - t0) * 1e-3)
    for pid in pids:
        os.kill(pid, 9)
        os.waitpid(pid, 0)
    return times


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--count", type=int, default=5000)
    ap.add_argument("--bytes", type=int, default=120, help="datagram size (an LCM motor_command_t is ~120 B)")
    ap.add_argument("--rate-hz", type=float, default=1000)
    ap.add_argument(
        "--rounds", type=int, default=3, help="the cases run interleaved, --count / --rounds sends each round"
    )
    ap.add_argument("--json", default="")
    args = ap.parse_args()
    pin(1, 80)
    cases = [
        ("no receiver", []),
        ("1 waiting, CPU 1 (the sender's)", [(1, True)]),
        ("1 waiting, CPU 0", [(0, True)]),
        ("1 not waiting (drains every 10 ms), CPU 0", [(0, False)]),
        ("2 waiting, CPU 0 + CPU 1 (plant + firmware's own receive socket)", [(0, True), (1, True)]),
        ("3 waiting, CPU 0 x2 + CPU 1 (plus lcm-logger)", [(0, True), (0, True), (1, True)]),
        ("3 not waiting, CPU 0 x2 + CPU 1", [(0, False), (0, False), (1, False)]),
    ]
    load0 = os.getloadavg()
    out = []
    # Interleaved rounds: the machine's load drifts over a run; each case sees the same drift.
    samples = {name: [] for name, _ in cases}
    for _ in range(max(1, args.rounds)):
        for name, rec in cases:
            samples[name] += measure(rec, max(1, args.count // max(1, args.rounds)), args.bytes, args.rate_hz)
    load = os.getloadavg()
    print(
        f"{args.count} sends of {args.bytes} B per case at {args.rate_hz:g} Hz, {args.rounds} interleaved rounds; "
        f"load average at start {load0[0]:.2f}, {load0[1]:.2f}, at the end {load[0]:.2f}, {load[1]:.2f}"
    )
    print("| receiving sockets | sendto p50 / p99 / max us | load (1, 5 min) |\n|---|---|---|", flush=True)
    for name, rec in cases:
        t = sorted(samples[name])
        p = lambda q: t[min(len(t) - 1, int(q * len(t)))]  # noqa: E731
        out.append({"case": name, "p50_us": p(0.5), "p99_us": p(0.99), "max_us": t[-1], "load": load[:2]})
        print(f"| {name} | {p(0.5):.1f} / {p(0.99):.1f} / {t[-1]:.0f} | {load[0]:.2f}, {load[1]:.2f} |", flush=True)
    if args.json:
        outputs.write_json(
            args.json,
            {
                "count": args.count,
                "bytes": args.bytes,
                "rate_hz": args.rate_hz,
                "load_start": load0,
                "finished": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
                "cases": out,
            },
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
