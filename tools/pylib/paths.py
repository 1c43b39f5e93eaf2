"""Where things are: the repository root, the build and its binaries, the tools.

Every script in tools/ starts with the same two lines to find this package:

    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from pylib.paths import ROOT

(scripts in a subfolder of tools/ insert that folder's parent instead)."""

import os
import subprocess

TOOLS = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ROOT = os.path.dirname(TOOLS)
BUILD = os.path.join(ROOT, "build")  # the default build folder


def build_dir():
    """The build to use: $BUILD_DIR if set, else build/ at the repository root."""
    return os.environ.get("BUILD_DIR", BUILD)


def bin_dir(build=None):
    """The binaries of a build (default: build_dir())."""
    return os.path.join(build if build is not None else build_dir(), "bin")


def tool(name):
    """The path of a script in tools/, e.g. tool("netns-run")."""
    return os.path.join(TOOLS, name)


def git_revision():
    """The short commit of the checkout, with "-dirty" when tracked files changed; None without git."""
    try:
        rev = subprocess.run(
            ["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "-C", ROOT, "status", "--porcelain", "--untracked-files=no"], capture_output=True, text=True
        ).stdout.strip()
        return rev + ("-dirty" if dirty else "")
    except OSError:
        return None
