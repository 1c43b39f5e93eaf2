"""Campaign kinds: how each splits into shards and how shard results merge.

A shard's result depends only on its own arguments (the dwell walk's switching seed comes from its
mass in build/bin/campaign), and the merge walks the shards in index order, so the merged JSON
is the same bytes whatever ran where or when. A new kind (faults, realistic sweeps) adds a class
with shards() and merge()."""

import json

# Fields of a shard's JSON that say how it ran, not what it found: left out of the merged result.
VOLATILE = ("wall_seconds", "steps_per_second", "jobs")


def parse_masses(spec):
    """'A:S:B' (A + k S up to B, as build/bin/campaign computes it) or 'a,b,c', in grams."""
    try:
        if ":" in spec:
            a, s, b = (float(x) for x in spec.split(":"))
            if s <= 0 or b < a:
                raise ValueError
            out, k = [], 0
            while a + k * s <= b + 1e-9:
                out.append(a + k * s)
                k += 1
            return out
        out = [float(x) for x in spec.split(",")]
        if any(g < 0 for g in out):
            raise ValueError
        return out
    except ValueError:
        raise ValueError(f"bad masses '{spec}': START:STEP:END or a list of grams") from None


def grams(g):
    # repr round-trips: the binary parses back exactly the double computed here.
    return str(int(g)) if float(g).is_integer() else repr(g)


def chunks(items, size):
    return [items[i : i + size] for i in range(0, len(items), size)]


def stripped(result):
    return {k: v for k, v in result.items() if k not in VOLATILE}


def same(results, keys, what):
    for k in keys:
        values = {json.dumps(r.get(k)) for r in results}
        if len(values) > 1:
            raise ValueError(f"{what}: shards disagree on '{k}': {sorted(values)}")


class Campaign:
    kind = ""
    ok_exit_codes = (0,)
    default_masses = ""
    default_steps = 0

    def __init__(self, plant, masses_g, steps, modes, plant_dt, walks_per_shard):
        self.plant, self.masses_g, self.modes, self.plant_dt = plant, masses_g, modes, plant_dt
        self.steps = steps or self.default_steps
        self.walks_per_shard = walks_per_shard

    def common_args(self):
        args = ["--plant", self.plant, "--steps", str(self.steps), "--jobs", "1"]
        return args + (["--plant-dt", repr(self.plant_dt)] if self.plant_dt is not None else [])

    def mass_arg(self, chunk):
        return ["--masses-g", ",".join(grams(g) for g in chunk)]

    def shards(self):
        """[(args, walks)] in the canonical order."""
        raise NotImplementedError

    def merge(self, results):
        raise NotImplementedError

    def steps_walked(self, result):
        raise NotImplementedError

    def summary(self, merged):
        raise NotImplementedError


class Dwell(Campaign):
    kind = "dwell"
    ok_exit_codes = (0, 3)  # 3: the campaign ran and some walks fell
    default_masses = "1:1:400"
    default_steps = 100

    def shards(self):
        return [
            (["dwell", *self.common_args(), *self.mass_arg(c)], len(c))
            for c in chunks(self.masses_g, self.walks_per_shard)
        ]

    def merge(self, results):
        same(results, ("campaign", "plant", "plant_dt_s", "steps_per_mass", "library_hash"), "dwell")
        walks = [w for r in results for w in r["walks"]]
        merged = stripped(results[0])
        merged.update(
            masses=len(walks),
            total_steps=sum(w["steps"] for w in walks),
            controller_switches=sum(w["switches"] for w in walks),
            falls=sum(w["fell"] for w in walks),
            walks=walks,
        )
        return merged

    def steps_walked(self, result):
        return result["total_steps"]

    def summary(self, m):
        falls = ", ".join(f"{w['mass_kg'] * 1000:g} g ({w['fall_reason']})" for w in m["walks"] if w["fell"])
        return (
            f"dwell on the {m['plant']} plant: {m['masses']} masses x {m['steps_per_mass']} steps, {m['total_steps']} steps walked, "
            f"{m['controller_switches']} controller switches, {m['falls']} falls" + (f": {falls}" if falls else "")
        )

    def exit_code(self, merged):
        return 3 if merged["falls"] else 0


class Convergence(Campaign):
    kind = "convergence"
    default_masses = "0:1:400"
    default_steps = 10

    def shards(self):
        return [
            (["convergence", *self.common_args(), "--modes", mode, *self.mass_arg(c)], len(c))
            for mode in self.modes
            for c in chunks(self.masses_g, self.walks_per_shard)
        ]

    def merge(self, results):
        same(results, ("campaign", "plant", "plant_dt_s", "steps", "library_hash"), "convergence")
        merged = stripped(results[0])
        modes = {}
        for r in results:  # shard order: mode by mode, masses in order
            for mode, runs in r["modes"].items():
                modes.setdefault(mode, []).extend(runs)
        merged["modes"] = modes
        return merged

    def steps_walked(self, result):
        return sum(len(run["controllers"]) for runs in result["modes"].values() for run in runs)

    def summary(self, m):
        parts = []
        for mode, runs in m["modes"].items():
            good = sum(1 <= r["settle_step"] <= 4 and r["final_error_kg"] <= 0.025 + 1e-9 for r in runs)
            parts.append(
                f"{mode}: {good}/{len(runs)} settled by step 4 within 25 g, {sum(r['fell'] for r in runs)} falls"
            )
        return f"convergence on the {m['plant']} plant ({m['steps']} steps): " + "; ".join(parts)

    def exit_code(self, merged):
        return 0


class Energy(Campaign):
    kind = "energy"
    default_masses = "100,200,300,400"
    default_steps = 30

    def shards(self):
        return [
            (
                ["energy", *self.common_args(), "--modes", ",".join(self.modes), *self.mass_arg(c)],
                len(c) * (len(self.modes) + 2),
            )
            for c in chunks(self.masses_g, self.walks_per_shard)
        ]

    def merge(self, results):
        same(results, ("campaign", "plant", "plant_dt_s", "steps", "library_hash"), "energy")
        variants = []
        for run in results[0]["runs"]:
            if run["variant"] not in variants:
                variants.append(run["variant"])
        # The binary lists variant by variant, masses in order: the same order across shards.
        runs = [run for v in variants for r in results for run in r["runs"] if run["variant"] == v]
        merged = stripped(results[0])
        merged["runs"] = runs
        return merged

    def steps_walked(self, result):
        return sum(len(run["energy_J"]) for run in result["runs"])

    def summary(self, m):
        return (
            f"energy on the {m['plant']} plant ({m['steps']} steps): {len(m['runs'])} walks, "
            f"{sum(r['fell'] for r in m['runs'])} falls"
        )

    def exit_code(self, merged):
        return 0


KINDS = {c.kind: c for c in (Dwell, Convergence, Energy)}
