"""The private network namespace (tools/netns-run) that LCM multicast needs: a script that talks on
the bus runs itself again inside one, marked by an environment variable so that the copy inside
does not do it again. LCM multicast never goes out on the machine's own network.

    if not netns.inside(MARKER):
        return netns.rerun_inside(MARKER)   # the exit code of the copy inside
"""

import os
import subprocess
import sys

from pylib.paths import tool

NETNS_RUN = tool("netns-run")
NO_NAMESPACE = 97  # tools/netns-run's exit code when no private namespace can be made


def inside(marker):
    """True in the copy that runs inside the namespace (the marker variable is set)."""
    return bool(os.environ.get(marker))


def available():
    """True when tools/netns-run can make a private network namespace here (root or user namespaces)."""
    return subprocess.run([NETNS_RUN, "true"], capture_output=True).returncode == 0


def rerun_inside(marker, extra_args=(), extra_env=None, script=None):
    """Runs this script (sys.argv[0], or script) again under tools/netns-run with the same arguments
    plus extra_args, the marker variable set to 1 and extra_env added; returns its exit code
    (97 when no namespace can be made)."""
    script = os.path.abspath(script or sys.argv[0])
    env = dict(os.environ, **{marker: "1"}, **(extra_env or {}))
    argv = [NETNS_RUN, sys.executable, script] + sys.argv[1:] + list(extra_args)
    return subprocess.run(argv, env=env).returncode
