"""Builds what a script needs before it runs (tools/build: installs what is missing, configures once,
builds the targets given, or everything)."""

import subprocess

from pylib.paths import tool


def ensure(build_dir=None, *targets, quiet=False):
    """tools/build [BUILD_DIR [TARGET...]]; raises subprocess.CalledProcessError (exit code 1 of
    the script) when the build fails. quiet: its standard output is dropped (errors still show)."""
    cmd = [tool("build")] + ([build_dir] if build_dir is not None else []) + list(targets)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL if quiet else None)
