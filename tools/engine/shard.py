"""What a Dask worker runs for one shard. Standard library only: this module is sent to the
workers by value, so a worker started by hand needs the build, not this source tree."""

import ctypes
import os
import signal
import socket
import subprocess
import tempfile
import time

PR_SET_PDEATHSIG = 1


def _die_with_worker():
    # A worker killed mid-shard must not leave its walk running on: the shard runs again elsewhere.
    try:
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):
        pass


def run_shard(binary, args):
    """Runs `binary args --json FILE`; returns the exit code, the JSON text and where it ran.
    An argument "{shard_dir}" becomes a temporary directory, deleted with the shard (logs)."""
    started = time.time()
    where = f"{socket.gethostname()}:{os.getpid()}"
    if not os.access(binary, os.X_OK):
        return {
            "exit_code": None,
            "text": "",
            "error": f"{binary} is not on worker {where} (the build must be on a shared path)",
            "seconds": 0.0,
            "worker": where,
        }
    with tempfile.TemporaryDirectory(prefix="campaign-shard-") as tmp:
        out = os.path.join(tmp, "shard.json")
        args = [tmp if a == "{shard_dir}" else a for a in args]
        proc = subprocess.run(
            [binary, *args, "--json", out],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE,
            text=True,
            preexec_fn=_die_with_worker,
            check=False,
        )
        text = ""
        if os.path.exists(out):
            with open(out, encoding="utf-8") as f:
                text = f.read()
    return {
        "exit_code": proc.returncode,
        "text": text,
        "error": proc.stderr[-2000:],
        "seconds": time.time() - started,
        "worker": where,
    }
