"""The run's timeline from a decoded log: what the supervisor believed and chose, what the firmware
did, and what each step cost, on the plant's time axis (PLANT_TRUTH sim_time).

Every channel is put on that axis through the recorder's reception time (log_utime), interpolated
against PLANT_TRUTH's (log_utime, sim_time) pairs: the firmware's own clocks (utime) are not the
plant's in real-time runs. Energy per step is the integral of sum |u_i qd_i| over the six joints
(the plant's definition, sil/plant_interface.h) with u from COMMAND and qd from PLANT_TRUTH; when
the run's plant.json sits beside the log its per-step energy, length and duration are used instead."""

import json
import os

import numpy as np

from pylib import library


def _names(constants, prefix):
    return {v: k[len(prefix) :].lower() for k, v in constants.items() if k.startswith(prefix)}


class Timeline:
    def __init__(self, msgs, types, plant_json=None):
        truth = msgs["PLANT_TRUTH"]
        if not truth:
            raise ValueError("the log has no PLANT_TRUTH messages (was it recorded with --no-lcm-log or --no-truth?)")
        self.truth = truth
        self.t = np.array([m["sim_time"] for m in truth])
        self._log_t = np.array([m["log_utime"] for m in truth], float)
        self.payload = np.array([m["payload_kg"] for m in truth])
        self.hip_x = np.array([m["hip_position"][0] for m in truth])
        self.steps = np.array([m["steps_completed"] for m in truth])
        fell = [i for i, m in enumerate(truth) if m["fell"]]
        self.fall_t = self.t[fell[0]] if fell else None
        self.fall_reason = (
            _names(types["plant_truth_t"].constants, "FALL_").get(truth[fell[0]]["fall_reason"]) if fell else None
        )
        try:
            self.masses = library.masses_kg()
        except RuntimeError:
            self.masses = []
        self.trip_names = _names(types["supervisor_status_t"].constants, "TRIP_")
        self.fw_names = _names(types["supervisor_status_t"].constants, "FW_")
        self.mode_names = _names(types["supervisor_status_t"].constants, "MODE_")

        cmd = msgs["COMMAND"]
        self.cmd_t = self.sim_time([m["log_utime"] for m in cmd])
        self.controller_kg = np.array([self.controller_mass(m["controller_index"]) for m in cmd])
        self.cmd_mode = np.array([m["mode"] for m in cmd])

        self.decisions = msgs["STEP_DECISION"]
        self.dec_t = self.sim_time([m["log_utime"] for m in self.decisions])
        self.status = msgs["SUPERVISOR_STATUS"]
        self.status_t = self.sim_time([m["log_utime"] for m in self.status])
        self.timing = msgs["LOOP_TIMING"]
        self.timing_t = self.sim_time([m["log_utime"] for m in self.timing])
        self.trip_events = self._trip_events()
        self.per_step = self._per_step(cmd, plant_json)

    def sim_time(self, log_utimes):
        return np.interp(np.asarray(log_utimes, float), self._log_t, self.t)

    def controller_mass(self, index):
        return self.masses[index] if 0 <= index < len(self.masses) else float("nan")

    def _trip_events(self):
        """[(t, reason name)] for every trip counter that went up in SUPERVISOR_STATUS."""
        events, before = [], [0] * 12
        for t, m in zip(self.status_t, self.status):
            for i, (a, b) in enumerate(zip(before, m["trips"])):
                if b > a:
                    events.append((t, self.trip_names.get(i, str(i))))
            before = m["trips"]
        return events

    def _per_step(self, cmd, plant_json):
        """[{step, t0, t1, energy_J, length_m, speed_mps, source}] for each completed step."""
        bounds = [0] + [i for i in range(1, len(self.steps)) if self.steps[i] != self.steps[i - 1]]
        # torques in force at each truth sample: the last command received before it
        idx = np.searchsorted(np.array([m["log_utime"] for m in cmd], float), self._log_t, side="right") - 1
        torque = np.array([m["torque"] for m in cmd]) if cmd else np.zeros((1, 6))
        qd = np.array([m["joint_velocity"] for m in self.truth])
        u = np.where(idx[:, None] >= 0, torque[np.clip(idx, 0, None)], 0.0)
        power = np.abs(u * qd).sum(axis=1)
        work = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(self.t))])
        out = []
        for k in range(len(bounds) - 1):
            a, b = bounds[k], bounds[k + 1]
            dur = self.t[b] - self.t[a]
            length = self.hip_x[b] - self.hip_x[a]
            out.append(
                dict(
                    step=k + 1,
                    t0=self.t[a],
                    t1=self.t[b],
                    energy_J=work[b] - work[a],
                    length_m=length,
                    duration_s=dur,
                    speed_mps=length / dur if dur > 0 else float("nan"),
                    source="log",
                )
            )
        if plant_json and os.path.exists(plant_json):
            with open(plant_json, encoding="utf-8") as f:
                steps = json.load(f).get("steps", [])
            for s, p in zip(out, steps):
                s.update(
                    energy_J=p["energy_J"], length_m=p["length_m"], duration_s=p["duration_s"], source="plant.json"
                )
                s["speed_mps"] = p["length_m"] / p["duration_s"] if p["duration_s"] > 0 else float("nan")
        return out

    def summary(self):
        walked = int(self.steps[-1])
        fall = f"fell at {self.fall_t:.2f} s ({self.fall_reason})" if self.fall_t is not None else "no fall"
        trips = ", ".join(f"{name} at {t:.2f} s" for t, name in self.trip_events) or "no trips"
        return f"{walked} steps in {self.t[-1]:.2f} s simulated; {fall}; {trips}"


def draw(tl, path, width_in=7.0, cursor_t=None, dpi=90):
    """The timeline figure as a PNG: payload (true, p̂, candidates, controller in the loop),
    monitoring signals, firmware mode / safe mode / trips, energy and speed per step."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(4, 1, figsize=(width_in, 8.6), sharex=True, gridspec_kw=dict(height_ratios=[3, 2, 1.3, 2]))
    ax = axes[0]
    for t, d in zip(tl.dec_t, tl.decisions):
        cands = [c * 1000 for c in d["candidates_kg"][: max(0, d["candidate_count"])] if c >= 0]
        ax.scatter([t] * len(cands), cands, s=9, color="0.6", zorder=1)
    ax.scatter([], [], s=9, color="0.6", label="candidate set (STEP_DECISION)")
    ax.plot(tl.t, tl.payload * 1000, color="k", lw=1.2, label="true payload (PLANT_TRUTH)")
    ax.step(tl.cmd_t, tl.controller_kg * 1000, where="post", color="tab:blue", lw=1.2, label="controller in the loop")
    if tl.decisions:
        ax.plot(tl.dec_t, [d["p_hat_kg"] * 1000 for d in tl.decisions], "o", color="tab:red", ms=4, label="p̂")
    ax.set_ylabel("payload g")
    ax.legend(fontsize=7, loc="upper left", ncol=2)
    ax.grid(alpha=0.3)

    ax = axes[1]
    for t, d in zip(tl.dec_t, tl.decisions):
        sig = [s for s in d["monitoring"][: max(0, d["candidate_count"])] if s > 0]
        if sig:
            ax.scatter([t] * len(sig), sig, s=9, color="0.6")
            ax.scatter([t], [sig[0]], s=14, color="tab:purple")
    ax.scatter([], [], s=14, color="tab:purple", label="best monitoring signal")
    ax.scatter([], [], s=9, color="0.6", label="the other candidates'")
    ax.set_yscale("log")
    ax.set_ylabel("monitoring")
    ax.legend(fontsize=7, loc="upper right")
    ax.grid(alpha=0.3)

    ax = axes[2]
    if tl.status:
        ax.step(
            tl.status_t, [m["firmware_mode"] for m in tl.status], where="post", color="tab:green", label="firmware mode"
        )
        safe = np.array([m["safe_mode"] for m in tl.status], bool)
        ax.fill_between(tl.status_t, 0, 3.5, where=safe, step="post", color="tab:red", alpha=0.25, label="safe mode")
    ax.set_yticks(sorted(tl.fw_names))
    ax.set_yticklabels([tl.fw_names[k] for k in sorted(tl.fw_names)], fontsize=7)
    for t, name in tl.trip_events:
        ax.axvline(t, color="tab:red", lw=1)
        ax.text(t, 3.3, f" trip: {name}", color="tab:red", fontsize=7, va="top")
    if tl.fall_t is not None:
        ax.axvline(tl.fall_t, color="k", lw=1.5)
        ax.text(tl.fall_t, 0.2, f" fall: {tl.fall_reason}", fontsize=7)
    ax.set_ylim(-0.5, 3.5)
    ax.legend(fontsize=7, loc="lower right")

    ax = axes[3]
    steps = tl.per_step
    if steps:
        mids = [0.5 * (s["t0"] + s["t1"]) for s in steps]
        widths = [0.8 * (s["t1"] - s["t0"]) for s in steps]
        ax.bar(mids, [s["energy_J"] for s in steps], width=widths, color="tab:orange", alpha=0.7)
        ax.set_ylabel(f"energy J/step\n({steps[0]['source']})", fontsize=8)
        ax2 = ax.twinx()
        ax2.plot(mids, [s["speed_mps"] for s in steps], "s-", color="tab:cyan", ms=4)
        ax2.set_ylabel("speed m/s", color="tab:cyan", fontsize=8)
        # A firmware walking its speed library: the operator's command and each step's gait speed,
        # held from the decision that set them (older logs have neither field).
        steered = [(t, d) for t, d in zip(tl.dec_t, tl.decisions) if d.get("commanded_speed_mps", 0) > 0]
        if steered:
            ts = [t for t, _ in steered]
            ax2.step(ts, [d["commanded_speed_mps"] for _, d in steered], where="post", color="k", lw=1, label="command")
            ax2.step(
                ts,
                [d["gait_speed_mps"] for _, d in steered],
                where="post",
                color="tab:blue",
                lw=0.8,
                ls="--",
                label="gait",
            )
            ax2.legend(loc="lower right", fontsize=7)
    ax.set_xlabel("plant time s")
    for a in axes:
        for t in tl.dec_t:
            a.axvline(t, color="0.85", lw=0.6, zorder=0)
        if cursor_t is not None:
            a.axvline(cursor_t, color="k", lw=1.2)
    axes[0].set_title(tl.summary(), fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    # where the time axis is in the image, for the page's cursor (fractions of the image, top down)
    top, bottom = axes[0].get_position(), axes[-1].get_position()
    t0, t1 = axes[0].get_xlim()
    extent = dict(x0=top.x0, x1=top.x1, y0=1 - top.y1, y1=1 - bottom.y0, t0=t0, t1=t1)
    with open(os.path.splitext(path)[0] + ".json", "w", encoding="utf-8") as f:
        json.dump(extent, f)
    plt.close(fig)


def draw_strip(tl, path, width_px, t0, t1, height_px=120, dpi=100):
    """A one-panel strip for the GIFs (true payload, p̂, candidates, controller in the loop, trips and
    the fall) over [t0, t1]; returns the map from plant time to the strip's x pixel."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(width_px / dpi, height_px / dpi), dpi=dpi)
    ax = fig.add_axes([0.1, 0.27, 0.88, 0.68])
    for t, d in zip(tl.dec_t, tl.decisions):
        cands = [c * 1000 for c in d["candidates_kg"][: max(0, d["candidate_count"])] if c >= 0]
        ax.scatter([t] * len(cands), cands, s=5, color="0.6")
    ax.plot(tl.t, tl.payload * 1000, color="k", lw=1, label="true")
    ax.step(tl.cmd_t, tl.controller_kg * 1000, where="post", color="tab:blue", lw=1, label="controller")
    if tl.decisions:
        ax.plot(tl.dec_t, [d["p_hat_kg"] * 1000 for d in tl.decisions], "o", color="tab:red", ms=3, label="p̂")
    for t, name in tl.trip_events:
        ax.axvline(t, color="tab:red", lw=1)
    if tl.fall_t is not None:
        ax.axvline(tl.fall_t, color="k", lw=1.5)
    ax.set_xlim(t0, t1)
    ax.set_ylim(-20, 420)
    ax.set_ylabel("g", fontsize=7)
    ax.tick_params(labelsize=6)
    ax.legend(fontsize=6, loc="upper left", ncol=3, frameon=False)
    ax.set_xlabel("plant time s", fontsize=6, labelpad=0)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    left, right = 0.1 * width_px, 0.98 * width_px
    return lambda t: left + (right - left) * (t - t0) / max(t1 - t0, 1e-9)
