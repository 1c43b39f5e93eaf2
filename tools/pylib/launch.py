"""Process launching helpers shared by the scripts in tools/."""

import os
import subprocess


def run_echoed(cmd, **kw):
    """subprocess.run(cmd, **kw) after printing the command as "+ CMD" (the reproduction scripts' log)."""
    print("+ " + " ".join(cmd), flush=True)
    return subprocess.run(cmd, **kw)


def cores():
    """The CPUs this process may use."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
