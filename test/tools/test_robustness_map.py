"""tools/robustness-map on the campaign engine at CI size, and the walk's push at a step.

  quick: --quick on 1 robot, the push-forward axis (0 and 40 N s) and actuators (K = 0 and 3):
         exit 0, the robot seed printed and in 10000:19999, every point scored (falls, Wilson
         interval, nearest share, median |p_hat - p|), the large push falls where no push does not,
         and the actuators' walks carry their --robot-scale;
  push:  `walk --push-at-step K` is the same walk as `--push-at-s` at the time it reports (the step's
         push is the plant's push, started mid-step), and a push changes the walk;
  usage: exit 2 on bad options, exit 1 without build/bin/walk.
Usage: test_robustness_map.py SOURCE_DIR BUILD_DIR quick|push|usage"""

import json
import os
import subprocess
import sys
import tempfile


def check(cond, what):
    if not cond:
        print(f"FAIL {what}")
        sys.exit(1)
    print(f"ok   {what}")


def quick(root, build):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "map.json")
        cmd = [
            os.path.join(root, "tools", "robustness-map"),
            "--quick",
            "--robots",
            "1",
            "--axes",
            "push-forward,actuators",
            "--jobs",
            "1",
            "--build-dir",
            build,
            "--out-dir",
            tmp,
            "--json",
            out,
            "--no-plot",
        ]
        p = subprocess.run(cmd, capture_output=True, text=True)
        check(p.returncode == 0, f"--quick exits 0 (got {p.returncode}: {p.stderr[-800:]})")
        with open(out, encoding="utf-8") as f:
            m = json.load(f)
        seeds = m["robot_seeds"]
        check(len(seeds) == 1 and 10000 <= seeds[0] <= 19999, f"one robot seed from 10000:19999 ({seeds})")
        check(f"robot seeds {seeds[0]}" in p.stderr, "the robot seed is printed")
        axes = {a["name"]: a for a in m["axes"]}
        push = axes["push-forward"]
        check([q["level"] for q in push["points"]] == [0, 40], "push-forward walked 0 and 40 N s")
        s0, s1 = push["points"][0]["score"], push["points"][1]["score"]
        for s in (s0, s1):
            check(s["walks"] == 1 and len(s["falls_wilson95"]) == 2 and s["steps_scored"] > 0, "a point is scored")
        check(s0["falls"] == 0 and s1["falls"] == 1, f"falls rise with the push: {s0['falls']} -> {s1['falls']}")
        check(push["breaks_at"] == 40 and push["stopped"] == "broke", "the push axis broke at 40 N s")
        check(push["points"][1]["fall_reasons"], "the fall's reason is kept")
        act = axes["actuators"]
        check([q["level"] for q in act["points"]] == [0, 3], "actuators walked K = 0 and 3")
        scales = [q["runs"][0]["robot_scale"] for q in act["points"]]
        check(scales == [{"actuators": 0}, {"actuators": 3}], f"the walks carry their scale ({scales})")
        check(0.0 <= act["points"][0]["score"]["nearest_fraction"] <= 1.0, "nearest share in [0, 1]")
        check(m["walks_run"] == 4, f"the no-push walk and the realistic robot are walked once each ({m['walks_run']})")
        check(os.path.exists(os.path.join(tmp, "tables.md")), "tables.md written")


def walk(build, *extra):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "w.json")
        args = [
            os.path.join(build, "bin", "walk"),
            "--plant",
            "ode",
            "--robot",
            "realistic",
            "--robot-seed",
            "10071",
            "--payload-kg",
            "0.13",
            "--supervisor",
            "bracket",
            "--steps",
            "12",
            "--quiet",
            "--json",
            out,
            *extra,
        ]
        p = subprocess.run(args, capture_output=True, text=True)
        check(p.returncode in (0, 3), f"walk {' '.join(extra)} ran ({p.returncode}: {p.stderr.strip()})")
        with open(out, encoding="utf-8") as f:
            r = json.load(f)
        r.pop("wall_seconds")
        return r


def push(root, build):
    plain = walk(build)
    at_step = walk(build, "--push-at-step", "6", "--push-N", "60", "--push-ms", "80")
    start = at_step["push"]["start_s"]
    check(start is not None and at_step["push"]["at_step"] == 6, f"the step's push started at {start} s")
    check(abs(at_step["push"]["impulse_Ns"] - 4.8) < 1e-12, "impulse = force x duration")
    at_time = walk(build, "--push-at-s", repr(start), "--push-N", "60", "--push-ms", "80")
    check(
        at_step["steps"] == at_time["steps"] and at_step["fell"] == at_time["fell"],
        "--push-at-step walks as --push-at-s at its start time",
    )
    check(at_step["steps"] != plain["steps"], "the push changes the walk")
    check(plain["steps"][:6] == at_step["steps"][:6], "the steps before the pushed one are untouched")
    check("push" not in plain, "no push: no push key (the walk's JSON as before)")
    # Mid-step: the push starts half the step before's duration after step 6 starts.
    durations = [s["duration_s"] for s in plain["steps"]]
    check(start > 0 and durations[5] > 0, "the pushed step has a step before it")
    bad = [
        ["--push-at-step", "3"],
        ["--push-N", "5"],
        ["--push-at-step", "0", "--push-N", "5"],
        ["--push-at-step", "3", "--push-at-s", "1", "--push-N", "5"],
        ["--push-phase", "0.3"],
    ]
    for extra in bad:
        p = subprocess.run(
            [os.path.join(build, "bin", "walk"), "--plant", "ode", "--steps", "10", *extra],
            capture_output=True,
            text=True,
        )
        check(p.returncode == 2, f"walk {' '.join(extra)}: exit 2")
    p = subprocess.run(
        [os.path.join(build, "bin", "walk"), "--push-at-step", "3", "--push-N", "5"], capture_output=True, text=True
    )
    check(p.returncode == 2, "a push on the reference plant: exit 2")


def usage(root, build):
    tool = os.path.join(root, "tools", "robustness-map")
    for extra in (["--axes", "wheels"], ["--levels", "1,2"], ["--robots", "0"], ["--steps", "5"]):
        p = subprocess.run([tool, *extra, "--build-dir", build], capture_output=True, text=True)
        check(p.returncode == 2, f"robustness-map {' '.join(extra)}: exit 2 (got {p.returncode})")
    with tempfile.TemporaryDirectory() as tmp:
        p = subprocess.run(
            [tool, "--quick", "--axes", "uphill", "--build-dir", tmp, "--out-dir", tmp], capture_output=True, text=True
        )
        check(p.returncode == 1 and "not found" in p.stderr, "without build/bin/walk: exit 1")


if __name__ == "__main__":
    root, build, what = sys.argv[1:4]
    {"quick": quick, "push": push, "usage": usage}[what](root, build)
    print("1 passed, 0 failed")
