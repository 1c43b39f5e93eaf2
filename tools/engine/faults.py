"""The fault campaign as an engine kind: every fault level x seeds, one SIL run (tools/sil) a shard.

A shard's command holds everything that decides its run: the fault level, its seed
(`--fault-seed N`; for the encoder glitch also the tick, 3000 + 113 (N - 1), so the seeds
cover a gait cycle), the steps and the plant mode. The merge keeps only what the run found
(steps, fall, controllers, fault counts, the firmware's drops and trips), not how it ran
(wall time, log paths, loop timing), so it is the same bytes whatever ran where, when the
runs themselves repeat (lockstep). Real-time runs depend on the machine's timing: there the
rates over seeds are the result, not any single run."""

import statistics

from pylib.stats import wilson

Z95 = 1.959963984540054
CONVERGED_CONTROLLER = 5  # the 250 g controller of the library
GLITCH_TICK0, GLITCH_TICK_STRIDE = 3000, 113


def rate_text(successes, n):
    lo, hi = wilson(successes, n, Z95)
    return f"{successes}/{n} [{lo:.2f}, {hi:.2f}]"


def random_input(plant_args):
    """Whether the level draws anything from its seed (else the seeds repeat one run)."""
    return any(
        o in plant_args
        for o in (
            "--loss",
            "--duplicate",
            "--reorder",
            "--delay-spike",
            "--nan-dropout",
            "--imu-noise",
            "--angle-noise",
            "--rate-noise",
            "--glitch-tick",
        )
    )


def fault_drops(drops, resent):
    """The firmware's drops by reason, less the copies of a waiting state that the lockstep plant
    sent again itself (every 100 ms of wall time without an answer, a stall of the machine): the
    firmware drops each as a repeated seq, and how many there were says how the machine ran."""
    out = dict(drops)
    if resent and out.get("repeated_seq"):
        out["repeated_seq"] = max(0, out["repeated_seq"] - resent)
    return {k: v for k, v in sorted(out.items()) if v}


def fault_fields(fault):
    """(kind, level, plant args, plant mode, firmware args): a fault tuple's firmware args are optional."""
    kind, level, plant_args, mode = fault[:4]
    return kind, level, plant_args, mode, (fault[4] if len(fault) > 4 else "")


class Faults:
    """Shards: (kind, level) x seeds 1..N, in the order of the fault list, seeds ascending."""

    kind = "faults"
    ok_exit_codes = (0, 3, 4)  # walked, fell, a process failed: each is a finding (the JSON must exist)

    def __init__(self, faults, seeds, steps, build_dir, unanswered_ms=400.0):
        self.faults, self.seeds, self.steps, self.unanswered_ms = faults, seeds, steps, unanswered_ms
        self.build_dir = build_dir

    def plant_args(self, plant_args, mode, seed):
        args = plant_args.split()
        if "--glitch-tick" in args:
            i = args.index("--glitch-tick") + 1
            args[i] = str(GLITCH_TICK0 + GLITCH_TICK_STRIDE * (seed - 1))
        args += ["--fault-seed", str(seed)]
        if mode == "lockstep":
            # An answer later than this (a stalled machine) counts as unanswered and changes the walk;
            # it must stay below the firmware's lockstep staleness limit (500 ms of wall time).
            args += ["--unanswered-ms", f"{self.unanswered_ms:g}"]
        return " ".join(args)

    def shards(self):
        out = []
        for fault in self.faults:
            _, _, plant_args, mode, firmware_args = fault_fields(fault)
            for seed in range(1, self.seeds + 1):
                args = [
                    "--no-build",
                    "--steps",
                    str(self.steps),
                    "--mode",
                    mode,
                    "--log-dir",
                    "{shard_dir}",
                    "--plant-args",
                    self.plant_args(plant_args, mode, seed),
                ]
                if firmware_args:
                    args += ["--firmware-args", firmware_args]
                if mode == "realtime":
                    args.append("--rt")  # SCHED_FIFO where allowed; no CPU pinning: shards run side by side
                out.append((args, 1))
        return out

    def hashed_files(self, sil):
        """What a run depends on: the harness and the two binaries it starts."""
        return [sil, f"{self.build_dir}/bin/firmware", f"{self.build_dir}/bin/sil-plant"]

    @staticmethod
    def run_result(record):
        r = record["result"]
        fw = r.get("firmware_stats", {})
        ctrl = [s["controller_index"] for s in r.get("steps", [])]
        f = r.get("faults", {})
        return {
            "exit_code": record["exit_code"],
            "steps": r.get("steps_completed", 0),
            "fell": bool(r.get("fell", True)),
            "fall_reason": r.get("fall_reason"),
            "failure": r.get("failure"),
            "converged_within_3": len(ctrl) >= 4 and ctrl[3] == CONVERGED_CONTROLLER,
            "later_steps_off": sum(1 for c in ctrl[4:] if c != CONVERGED_CONTROLLER),
            "controllers": ctrl,
            "faulted_ticks": f.get("faulted_ticks", 0),
            "unanswered": f.get("unanswered", 0),
            "drops": fault_drops(fw.get("drops", {}), r.get("states_republished", 0) or 0),
            "trips": {k: v for k, v in sorted(fw.get("trips", {}).items()) if v},
            "safe_mode_entries": fw.get("safe_mode_entries"),
            # How the machine kept up (real time only; 0 in lockstep): the plant's ticks on a
            # command older than 10 ms, and the firmware's missed deadlines.
            "zero_torque_ticks": r.get("stale_command_ticks", 0) or 0,
            "missed_deadlines": fw.get("missed_deadlines", 0) or 0,
        }

    def merge_records(self, records):
        levels, k = [], 0
        for fault in self.faults:
            kind, level, plant_args, mode, firmware_args = fault_fields(fault)
            runs = []
            for seed in range(1, self.seeds + 1):
                runs.append(dict(seed=seed, **self.run_result(records[k])))
                k += 1
            firmware = {"firmware_args": firmware_args} if firmware_args else {}
            levels.append(
                {
                    "kind": kind,
                    "level": level,
                    "mode": mode,
                    "plant_args": plant_args,
                    **firmware,
                    "random_input": random_input(plant_args),
                    **self.level_summary(runs),
                    "runs": runs,
                }
            )
        return {
            "campaign": "faults",
            "steps": self.steps,
            "seeds": self.seeds,
            "unanswered_ms_lockstep": self.unanswered_ms,
            "levels": levels,
        }

    def level_summary(self, runs):
        n = len(runs)
        walked = sum(r["exit_code"] == 0 and not r["fell"] and r["steps"] == self.steps for r in runs)
        conv = sum(r["converged_within_3"] for r in runs)
        both = sum(
            r["exit_code"] == 0 and not r["fell"] and r["steps"] == self.steps and r["converged_within_3"] for r in runs
        )
        distinct = len({repr({k: v for k, v in r.items() if k != "seed"}) for r in runs})
        return {
            "n": n,
            "walked": walked,
            "converged": conv,
            "walked_and_converged": both,
            "walked_ci95": list(wilson(walked, n, Z95)),
            "converged_ci95": list(wilson(conv, n, Z95)),
            "walked_and_converged_ci95": list(wilson(both, n, Z95)),
            "distinct_outcomes": distinct,
        }

    def steps_walked(self, result):
        return result.get("steps_completed", 0)

    def summary(self, merged):
        bad = [
            f"{x['kind']} {x['level']} ({x['walked_and_converged']}/{x['n']})"
            for x in merged["levels"]
            if x["walked_and_converged"] < x["n"]
        ]
        return (
            f"faults: {len(merged['levels'])} levels x {merged['seeds']} seeds, {merged['steps']} steps each; "
            f"levels with a run that fell or did not converge: {', '.join(bad) or 'none'}"
        )

    def exit_code(self, merged):
        return 0


def counts_text(dicts):
    """'name median (runs with it)' over the runs' count dicts, e.g. drops by reason."""
    names = sorted({k for d in dicts for k in d})
    return (
        ", ".join(
            f"{k} {statistics.median(d.get(k, 0) for d in dicts):g} ({sum(1 for d in dicts if d.get(k))})"
            for k in names
        )
        or "-"
    )


def table_rows(merged):
    rows = []
    for x in merged["levels"]:
        runs = x["runs"]
        reasons = {}
        for r in runs:
            if r["fell"]:
                reasons[r["fall_reason"]] = reasons.get(r["fall_reason"], 0) + 1
            elif r["exit_code"] not in (0, 3):
                reasons[r["failure"] or f"exit {r['exit_code']}"] = (
                    reasons.get(r["failure"] or f"exit {r['exit_code']}", 0) + 1
                )
        rows.append(
            f"| {x['kind']} | {x['level']} | {x['mode']} | {'yes' if x['random_input'] else 'no'} | "
            f"{rate_text(x['walked'], x['n'])} | {rate_text(x['converged'], x['n'])} | "
            f"{rate_text(x['walked_and_converged'], x['n'])} | {x['distinct_outcomes']} | "
            f"{statistics.median(r['faulted_ticks'] for r in runs):g} | {statistics.median(r['unanswered'] for r in runs):g} | "
            f"{counts_text([r['drops'] for r in runs])} | {counts_text([r['trips'] for r in runs])} | "
            f"{'; '.join(f'{k} ({v})' for k, v in sorted(reasons.items())) or '-'} | "
            f"{statistics.mean(r['later_steps_off'] for r in runs):.1f} | "
            f"{statistics.median(r['missed_deadlines'] for r in runs):g} / {max(r['missed_deadlines'] for r in runs)} | "
            f"{sum(1 for r in runs if r['zero_torque_ticks'])} |"
        )
    return rows


def breaking_lines(merged):
    """Per kind: the first level with a failed run, and the first level where most runs failed."""
    kinds = []
    for x in merged["levels"]:
        if x["kind"] != "none" and x["kind"] not in kinds:
            kinds.append(x["kind"])
    lines = []
    for kind in kinds:
        levels = [x for x in merged["levels"] if x["kind"] == kind]
        first = next((x["level"] for x in levels if x["walked_and_converged"] < x["n"]), None)
        most = next((x["level"] for x in levels if 2 * x["walked_and_converged"] < x["n"]), None)
        off = next((x["level"] for x in levels if any(r["later_steps_off"] for r in x["runs"])), None)
        lines.append(
            f"- {kind}: a run failed from {first or '(none at the levels tried)'}; most runs failed from "
            f"{most or '(none at the levels tried)'}; later steps off 250 g from {off or '(none)'}"
        )
    return lines
