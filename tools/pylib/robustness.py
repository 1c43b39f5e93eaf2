"""The robustness map (tools/robustness-map, docs/robustness.md): its axes and their levels, the walk
each map point is made of (one `build/bin/walk` a shard on the campaign engine), and the score of a
point, by tools/realistic-sweep's own scoring (falls with a 95% Wilson interval, the nearest
controller from step 6 with ties counted, |p_hat - p| over the scored steps).

Every axis starts from the realistic robot (`--robot realistic`) and moves one thing:
  - an error group of the realistic profile scaled by K (`--robot-scale GROUP=K`; 1 is the
    realistic robot, 0 the group left out);
  - a group of the harsh profile added to it and scaled by K (`--robot-groups realistic's,GROUP
    --robot-scale GROUP=K`; 0 is the realistic robot);
  - a push on the torso at mid-step (`--push-at-step`), an impulse in N s forward or backward;
  - the ground's slope in degrees, up or down, the firmware assuming level ground (its default:
    `--ground-slope estimate` needs a commissioned robot file, which these robots do not have)."""

import importlib.machinery
import importlib.util
import math
import os

from pylib.paths import ROOT

REALISTIC = "actuators,bodies,encoders,imu,imu-offset,contacts,latency"
PUSH_MS = 100.0  # the push's duration: impulse = force x 0.1 s
FIRST_STEP = 6  # issue 12: the nearest controller from step 6 on
FALLS_BREAK = 0.5  # an axis breaks at its first level where half of the walks or more fall
# Adaptation is lost at the first level where the median |p_hat - p| reaches the library's spacing
# (50 g: the controller in the loop is then typically a slot off the nearest).
ERROR_LOST_G = 50.0


class Axis:
    """One axis: name, kind (scale, harsh, push, slope), the levels in order (the first is the
    start), the unit of a level, what a level of 1 (or the unit) is in physical terms."""

    def __init__(self, name, kind, levels, unit, what, group=None, sign=1):
        self.name, self.kind, self.levels, self.unit, self.what = name, kind, levels, unit, what
        self.group, self.sign = group, sign
        # Bisecting a break: not where a level is whole bits or ticks (encoders: K = 3 is 4's 2 bits).
        self.refine = group not in ("encoders", "latency")

    def walk_args(self, level, push_step):
        """The walk's options for this axis at this level (the realistic robot's at the start of a
        scale axis' 1, a harsh one's 0, a push's and a slope's 0: the same walk, run once)."""
        if self.kind == "scale":
            return ["--robot", "realistic"] + ([] if level == 1 else ["--robot-scale", f"{self.group}={level:g}"])
        if self.kind == "harsh":
            if level == 0:
                return ["--robot", "realistic"]
            args = ["--robot-groups", f"{REALISTIC},{self.group}"]
            return args + ([] if level == 1 else ["--robot-scale", f"{self.group}={level:g}"])
        if self.kind == "push":
            if level == 0:
                return ["--robot", "realistic"]
            force = self.sign * level / (PUSH_MS * 1e-3)
            return ["--robot", "realistic", "--push-at-step", str(push_step), "--push-N", f"{force:g}"] + [
                "--push-ms",
                f"{PUSH_MS:g}",
            ]
        if self.kind == "slope":
            if level == 0:
                return ["--robot", "realistic"]
            return ["--robot", "realistic", "--ground-slope-deg", f"{self.sign * level:g}"]
        raise ValueError(self.kind)


# The ladders: K doubling from today's robot until it breaks or the robot would be no robot
# (--robot-scale refuses a factor that gives negative masses or friction, a probability above 1, a
# slope beyond 15 degrees, fewer than 8 encoder bits ...).
AXES = [
    Axis("actuators", "scale", [0, 1, 2, 3], "x", "true friction ±30 %, torque constant ±5 % per joint", "actuators"),
    Axis("bodies", "scale", [0, 1, 2, 4, 8, 16, 32], "x", "link masses, inertias, COM distances ±3 %", "bodies"),
    Axis(
        "encoders",
        "scale",
        [0, 1, 2, 4, 8],
        "x",
        "a count of 2π/2^17 rad (K = 2^n: n bits fewer), no joint velocities on the bus",
        "encoders",
    ),
    Axis(
        "imu",
        "scale",
        [0, 1, 4, 16, 64],
        "x",
        "gyro and accelerometer noise and biases, pitch noise 3.5 mrad (the datasheet's)",
        "imu",
    ),
    Axis("imu-offset", "scale", [0, 1, 4, 16, 25], "x", "IMU mounting offset within ±0.02 rad", "imu-offset"),
    Axis("contacts", "scale", [0, 1, 4, 16, 25], "x", "contact switches bounce 2 ms", "contacts"),
    Axis("latency", "scale", [0, 1], "x", "one tick (1 ms) from sampling to the bus", "latency"),
    Axis("ground", "harsh", [0, 0.25, 0.5, 1, 2], "x", "slope within ±2°, height steps ±1 cm every 1.2 m", "ground"),
    Axis(
        "kinematics",
        "harsh",
        [0, 1, 2, 4, 8, 16],
        "x",
        "femur and tibia lengths ±1 mm, encoder zeros ±2 mrad",
        "kinematics",
    ),
    Axis(
        "payload-geometry",
        "harsh",
        [0, 1, 2, 5],
        "x",
        "grasp ±3 cm along the forearm, ±1 cm across; the payload's own inertia",
        "payload-geometry",
    ),
    Axis(
        "actuator-dynamics",
        "harsh",
        [0, 1, 2, 4, 8],
        "x",
        "backlash 0.1-0.3°, gear compliance (stiffness / K), stiction 1.2-1.6x Coulomb, torque-speed line",
        "actuator-dynamics",
    ),
    Axis(
        "imu-harsh",
        "harsh",
        [0, 1, 2, 4, 8, 16],
        "x",
        "IMU noise 1.5-2x the datasheet's, touchdown vibration, axis misalignment, bias drift",
        "imu-harsh",
    ),
    Axis(
        "contacts-harsh",
        "harsh",
        [0, 1, 2, 4, 8],
        "x",
        "switch threshold 20-50 N, lag 2-5 ms, 2 % of touchdowns missed",
        "contacts-harsh",
    ),
    Axis(
        "soft-ground",
        "harsh",
        [0, 1, 4, 16, 64],
        "x",
        "ground contact stiffness 2e5-2e6 N/m (compliance x K)",
        "soft-ground",
    ),
    Axis(
        "push-forward", "push", [0, 5, 10, 15, 20, 25, 30, 40], "N s", "a 100 ms push on the torso, forward, mid-step"
    ),
    Axis(
        "push-backward",
        "push",
        [0, 5, 10, 15, 20, 25, 30, 40],
        "N s",
        "a 100 ms push on the torso, backward, mid-step",
        sign=-1,
    ),
    Axis("uphill", "slope", [0, 0.25, 0.5, 1, 2, 4], "deg", "the ground rising ahead, the firmware assuming level"),
    Axis(
        "downhill",
        "slope",
        [0, 1, 2, 3, 4, 5, 6, 8],
        "deg",
        "the ground falling ahead, the firmware assuming level",
        sign=-1,
    ),
]
BY_NAME = {a.name: a for a in AXES}


def realistic_sweep_score():
    """tools/realistic-sweep's score(result, first_step): one definition of the nearest controller
    (ties count for both), of the intervals and of |p_hat - p| for every report that scores adaptation."""
    path = os.path.join(ROOT, "tools", "realistic-sweep")
    loader = importlib.machinery.SourceFileLoader("realistic_sweep", path)
    spec = importlib.util.spec_from_loader("realistic_sweep", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module.score


def walk_run(result):
    """A walk's JSON (build/bin/walk --json) as a run of `campaign convergence`'s JSON, which the
    scoring reads: mass, robot seed, fell, the controllers and p_hat of every step (-1: none)."""
    steps = result["steps"]
    return {
        "mass_kg": result["payload_kg"],
        "robot_seed": result["robot"]["seed"],
        "fell": result["fell"],
        "fall_reason": result["fall_reason"],
        "steps_completed": result["steps_completed"],
        "robot_scale": result["robot"].get("scale"),
        "push": result.get("push"),
        "controllers": [s["controller_index"] for s in steps],
        "controller_payload_kg": [s["controller_payload_kg"] for s in steps],
        "p_hat_kg": [s.get("p_hat_kg", -1.0) for s in steps],
    }


class MapRound:
    """One round of the map as a campaign-engine kind: one walk a shard (its options; the engine
    adds --json), merged to the runs the scoring reads, in shard order."""

    kind = "robustness-map"
    ok_exit_codes = (0, 3)  # walked, fell: both are results

    def __init__(self, walks):
        self.walks = walks

    def shards(self):
        return [(list(args), 1) for args in self.walks]

    def merge(self, results):
        return {"runs": [walk_run(r) for r in results]}

    def steps_walked(self, result):
        return result.get("steps_completed", 0)


def no_nan(score):
    """The score with None for a statistic that has no steps to be taken over (every walk fell
    before the first scored step): JSON has no NaN."""
    return {k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in score.items()}


def grams(v):
    return "—" if v is None else f"{v:.1f} g"


def fall_reasons(runs):
    """How many walks fell of each reason (the plant's failure: stance slip, scuff, hip height ...)."""
    out = {}
    for r in runs:
        if r["fell"]:
            key = (r["fall_reason"] or "?").split(" (")[0]
            out[key] = out.get(key, 0) + 1
    return dict(sorted(out.items(), key=lambda kv: -kv[1]))


def breaks(points):
    """(first level with a fall, first level with >= FALLS_BREAK falls, first level whose median
    |p_hat - p| is ERROR_LOST_G or more); None where the axis never did."""
    first_fall = broke = lost = None
    for p in points:
        s = p["score"]
        rate = s["falls"] / s["walks"] if s["walks"] else 0.0
        if first_fall is None and s["falls"] > 0:
            first_fall = p["level"]
        if broke is None and rate >= FALLS_BREAK:
            broke = p["level"]
        if lost is None and s["median_error_g"] is not None and s["median_error_g"] >= ERROR_LOST_G:
            lost = p["level"]
    return first_fall, broke, lost


def survived(points, breaks_at):
    """The largest level below the break (or of the axis, unbroken) at which no walk fell."""
    held = [p["level"] for p in points if p["score"]["falls"] == 0 and (breaks_at is None or p["level"] < breaks_at)]
    return max(held) if held else None
