"""The facts the scripts share with the firmware, read from the firmware's own sources so that
each has one source of truth: the gait library's nominal masses (gains/gait_*.json, the tables
compiled into the firmware) and the default LCM bus (lcmtypes/channels.h, kDefaultUrl)."""

import glob
import json
import os
import re

from pylib.paths import ROOT


def masses_kg():
    """The library's nominal payloads, lightest first (controller index order)."""
    masses = []
    for path in glob.glob(os.path.join(ROOT, "gains", "gait_*g.json")):
        with open(path, encoding="utf-8") as f:
            masses.append(json.load(f)["nominal_payload_kg"])
    if not masses:
        raise RuntimeError(f"no gait tables in {os.path.join(ROOT, 'gains')}")
    return sorted(masses)


def default_lcm_url():
    """The firmware's and the plant's default bus (multicast that never leaves the host)."""
    with open(os.path.join(ROOT, "lcmtypes", "channels.h"), encoding="utf-8") as f:
        match = re.search(r'kDefaultUrl\s*=\s*"([^"]+)"', f.read())
    if not match:
        raise RuntimeError("lcmtypes/channels.h has no kDefaultUrl")
    return match.group(1)
