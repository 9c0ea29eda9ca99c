#!/usr/bin/env python3
"""Render the README first command's results (`out/NAME.json`) as the Markdown table of
docs/arm.md ("SEA against stiff"): per scenario and variant the worst gearbox torque over its
intermittent rating, and per surface the impulse, the peak force (or "unresolved" when the step
does not resolve it, `peak_resolved`), the bounces and the contact verdict.

With `--verdicts OWN_DIR` it renders docs/arm.md's "Contact verdicts" table instead: per
scenario the three variants' verdicts from OUT_DIR and the SEA's at the scenario's own step from
OWN_DIR, which `arm-sim run scenarios/*.toml --json --out OWN_DIR` writes.

Usage: scripts/first-command-table.py [OUT_DIR] [--verdicts OWN_DIR]   (default: out)
Stdlib only; reads the JSON the first command writes, computes nothing new.
"""
import json
import pathlib
import sys

VARIANTS = ["sea", "stiff-open-loop", "stiff"]
VERDICT = {"limit_cycle": "limit cycle", "settling": "still settling",
           "never_touched": "never touched"}


def worst_gearbox(run):
    j = max(run["joints"], key=lambda j: j["gearbox_rating_ratio"])
    return f'{j["gearbox_rating_ratio"]:.2f} ({j["name"]})'


def verdict(c):
    v = VERDICT.get(c["verdict"], c["verdict"])
    if c["verdict"] in ("limit_cycle", "chatter", "settling", "growing"):
        v += f' ({c["oscillation_amplitude_n"]:.2f} N, {c["oscillation_frequency_hz"]:.0f} Hz)'
    return v


def peak(c):
    if c["first_contact_s"] is None:
        return "—"
    if not c["peak_resolved"]:
        return f'unresolved ({c["peak_width_steps"]} step{"s" if c["peak_width_steps"] != 1 else ""} wide)'
    return f'{c["peak_force_n"]:.1f}'


def short_verdict(c, own=False):
    """A verdict cell: bold when not stable, with its amplitude and frequency, and the amplitude
    against the floor for the own-step column's settled contacts."""
    v = VERDICT.get(c["verdict"], c["verdict"])
    if c["verdict"] in ("settled", "left", "never_touched"):
        if own and c["verdict"] == "settled":
            return f'settled ({c["oscillation_amplitude_n"]:.2f} N, floor {c["residual_floor_n"]:.2f} N)'
        return v
    return f'**{v}** ({c["oscillation_amplitude_n"]:.0f} N at {c["oscillation_frequency_hz"]:.0f} Hz)'


def step_label(dt_s):
    return f"{dt_s * 1e6:g} µs" if dt_s < 1e-3 else f"{dt_s * 1e3:g} ms"


def verdict_table(files, own_dir):
    print("| scenario (comparison step) | SEA | stiff, open loop | stiff, same gains | SEA at its own step |")
    print("|---|---|---|---|---|")
    for f in files:
        d = json.loads(f.read_text())
        own_file = own_dir / f.name
        if not own_file.exists():
            sys.exit(f"no {own_file}: run `arm-sim run scenarios/*.toml --json --out {own_dir}` first")
        own = json.loads(own_file.read_text())
        runs = {d["sea"]["variant"]: d["sea"]} | {b["variant"]: b for b in d["baselines"]}
        for i, c in enumerate(d["sea"]["contacts"]):
            cells = [short_verdict(runs[v]["contacts"][i]) for v in VARIANTS]
            cells.append(short_verdict(own["sea"]["contacts"][i], own=True))
            step = step_label(round(d["sea"]["simulated_s"] / d["sea"]["steps"], 12))
            print(f'| `{d["scenario"]}` ({step}) | ' + " | ".join(cells) + " |")


def main():
    args = sys.argv[1:]
    own_dir = None
    if "--verdicts" in args:
        k = args.index("--verdicts")
        if k + 1 >= len(args):
            sys.exit("--verdicts needs the folder of the own-step runs")
        own_dir = pathlib.Path(args[k + 1])
        del args[k:k + 2]
    out = pathlib.Path(args[0] if args else "out")
    files = sorted(out.glob("*.json"))
    if not files:
        sys.exit(f"no NAME.json in {out}: run the README's first command first")
    if own_dir is not None:
        verdict_table(files, own_dir)
        return
    print("| scenario | | SEA | stiff, open loop | stiff, same gains |")
    print("|---|---|---|---|---|")
    for f in files:
        d = json.loads(f.read_text())
        runs = {d["sea"]["variant"]: d["sea"]} | {b["variant"]: b for b in d["baselines"]}
        missing = [v for v in VARIANTS if v not in runs]
        if missing:
            sys.exit(f"{f}: no {', '.join(missing)} run (run with both --baseline options)")
        rows = [("worst gearbox torque / intermittent rating", worst_gearbox)]
        row = lambda label, fn: f'| | {label} | ' + " | ".join(fn(runs[v]) for v in VARIANTS) + " |"
        print(f'| `{d["scenario"]}` | worst gearbox torque / intermittent rating | '
              + " | ".join(worst_gearbox(runs[v]) for v in VARIANTS) + " |")
        for i, c in enumerate(d["sea"]["contacts"]):
            name = f'{c["name"]} ({c["material"]})'
            get = lambda fn: (lambda r: fn(r["contacts"][i]))
            print(row(f"{name}: impulse (N·s)", get(lambda c: f'{c["impulse_ns"]:.2f}')))
            print(row(f"{name}: peak force (N)", get(peak)))
            print(row(f"{name}: bounces", get(lambda c: str(c["bounces"]))))
            print(row(f"{name}: verdict", get(verdict)))
        print(row("stable", lambda r: "yes" if r["stable"] else "**no**"))


if __name__ == "__main__":
    main()
