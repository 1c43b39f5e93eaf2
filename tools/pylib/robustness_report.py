"""The robustness map's tables, plots and generated doc section (tools/robustness-map)."""

import os

from pylib import outputs, robustness

TOOL = "tools/robustness-map"
FAMILIES = [  # (figure name, title, axis kinds)
    ("robustness-realistic.png", "the realistic profile's error groups, each x K", ("scale",)),
    ("robustness-harsh.png", "each harsh group added to the realistic robot, x K", ("harsh",)),
    ("robustness-push-slope.png", "pushes at mid-step and slopes, on the realistic robot", ("push", "slope")),
]


def fmt(v):
    return "—" if v is None else f"{v:g}"


def unit_text(axis):
    return "× today's" if axis["unit"] == "x" else axis["unit"]


def summary(result):
    lines = [
        "| axis | unit | what 1× (or the unit) is | no fall up to | first falls at | breaks at (≥ 50 % falls) | adaptation lost at (median abs(p̂ − p) ≥ 50 g) | walked up to |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for ax in result["axes"]:
        top = ax["points"][-1]["level"] if ax["points"] else None
        lines.append(
            f"| `{ax['name']}` | {unit_text(ax)} | {ax['what']} | {fmt(ax['survived'])} | {fmt(ax['first_fall'])} | "
            f"{fmt(ax['breaks_at'])} | "
            f"{fmt(ax['adaptation_lost_at'])} | {fmt(top)} ({ax['stopped']}) |"
        )
    return lines


def tables(result):
    out = []
    for ax in result["axes"]:
        out += [
            f"**`{ax['name']}`** ({unit_text(ax)}; {ax['what']})",
            "",
            f"| level | walks | falls (95% CI) | nearest controller from step {result['first_scored_step']} "
            "(95% CI over robots) | median abs(p̂ − p) (95% CI over robots) | falls by reason |",
            "|---|---|---|---|---|---|",
        ]
        for p in ax["points"]:
            s = p["score"]
            flo, fhi = s["falls_wilson95"]
            nlo, nhi = s["nearest_ci95_over_robots"]
            e = s["median_error_ci95_over_robots_g"]
            err = robustness.grams(s["median_error_g"]) + (f" ({e[0]:.1f}-{e[1]:.1f})" if e else "")
            reasons = ", ".join(f"{k} {v}" for k, v in p["fall_reasons"].items()) or "—"
            out.append(
                f"| {p['level']:g} | {s['walks']} | {s['falls']} ({100 * flo:.0f}-{100 * fhi:.0f}%) | "
                f"{100 * s['nearest_fraction']:.1f}% of {s['steps_scored']} ({100 * nlo:.1f}-{100 * nhi:.1f}%) | "
                f"{err} | {reasons} |"
            )
        out.append("")
    return out


def plot(result, folder):
    """One figure per family of axes, one panel per axis: falls (with the Wilson interval) and the
    nearest controller's share (with the bootstrap interval) against the size; the breaking point
    (first level with half the walks falling) a red dashed line. Returns the files written."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    for name, title, kinds in FAMILIES:
        axes = [ax for ax in result["axes"] if ax["kind"] in kinds and ax["points"]]
        if not axes:
            continue
        cols = min(4, len(axes))
        rows = (len(axes) + cols - 1) // cols
        fig, grid = plt.subplots(rows, cols, figsize=(3.6 * cols, 2.9 * rows), squeeze=False)
        for i, ax in enumerate(axes):
            g = grid[i // cols][i % cols]
            x = [p["level"] for p in ax["points"]]
            falls = [100 * p["score"]["falls"] / p["score"]["walks"] for p in ax["points"]]
            flo = [100 * p["score"]["falls_wilson95"][0] for p in ax["points"]]
            fhi = [100 * p["score"]["falls_wilson95"][1] for p in ax["points"]]
            near = [100 * p["score"]["nearest_fraction"] for p in ax["points"]]
            nlo = [100 * p["score"]["nearest_ci95_over_robots"][0] for p in ax["points"]]
            nhi = [100 * p["score"]["nearest_ci95_over_robots"][1] for p in ax["points"]]
            g.fill_between(x, flo, fhi, color="tab:red", alpha=0.15, lw=0)
            g.plot(x, falls, "o-", color="tab:red", label="falls %")
            g.fill_between(x, nlo, nhi, color="tab:blue", alpha=0.15, lw=0)
            g.plot(x, near, "s-", color="tab:blue", label="nearest controller %")
            if ax["breaks_at"] is not None:
                g.axvline(ax["breaks_at"], color="tab:red", ls="--", lw=1)
                g.annotate(
                    f"breaks {ax['breaks_at']:g}",
                    (ax["breaks_at"], 50),
                    fontsize=7,
                    color="tab:red",
                    xytext=(3, 0),
                    textcoords="offset points",
                )
            if ax["unit"] == "x":
                g.axvline(1, color="0.5", lw=0.8, ls=":")  # the realistic robot
                if max(x) > 4:
                    g.set_xscale("symlog", linthresh=1)
                    ticks = [v for v in x if v in ax["ladder"]]  # not the bisections' (they would crowd)
                    g.set_xticks(ticks)
                    g.set_xticklabels([f"{v:g}" for v in ticks])
                g.set_xlim(-0.1 * max(1, min(x[1:] or [1])), max(x) * 1.12)
            g.set_ylim(-3, 103)
            g.set_title(ax["name"], fontsize=9)
            g.set_xlabel(unit_text(ax), fontsize=8)
            g.tick_params(labelsize=7)
            g.grid(alpha=0.3)

        handles, labels = grid[0][0].get_legend_handles_labels()
        fig.legend(handles, labels, loc="upper right", fontsize=7)
        for j in range(len(axes), rows * cols):
            grid[j // cols][j % cols].axis("off")
        n = len(result["robot_seeds"]) * len(next(iter(result["payloads_kg"].values())))
        fig.suptitle(f"{title}\n{n} walks a point, {result['steps']} steps", fontsize=9)
        fig.tight_layout()
        path = os.path.join(folder, name)
        outputs.make_parent(path)
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    return written


def write_doc(path, result, table_lines, figures):
    """The generated section of docs/robustness.md (the page's other text is kept)."""
    seeds = ",".join(map(str, result["robot_seeds"]))
    payloads = "; ".join(f"{s}: {', '.join(f'{1000 * m:g}' for m in ms)} g" for s, ms in result["payloads_kg"].items())
    lines = [
        f"Made by `{result['command']}` at revision `{result['revision']}`: {result['walks_run']} walks in "
        f"{result['rounds']} rounds, **{result['wall_seconds']:.0f} s** wall ({result['engine_seconds']:.0f} s on the "
        f"engine, {result['workers']} worker{'' if result['workers'] == 1 else 's'}). Draw seed {result['draw_seed']}; robot seeds {seeds}; payloads {payloads}. "
        f"{result['steps']} steps a walk, pushes at step {result['push_step']}.",
        "",
        *summary(result),
        "",
    ]
    for f in figures:
        lines += [f"![{os.path.basename(f)}](figures/{os.path.basename(f)})", ""]
    lines += table_lines
    if not os.path.exists(path):
        outputs.write_text(path, "# Robustness map\n")
    outputs.write_section(path, TOOL, "map", lines, after_heading="## The map")
