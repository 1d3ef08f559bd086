#!/usr/bin/python3
"""Air-phase option study (issue: air-phase fidelity): runs the plate-in-air drop, still water with
air and the P45 impact for each option set and writes a table of option set x check.

  /usr/bin/python3 scripts/air_options.py [--dp 0.01] [--threads T] [--out build/air-options]
                                          [--reuse] [--table docs/validation/air_options.md]
                                          [--only TEXT]
  /usr/bin/python3 scripts/air_options.py --trend 0.02,0.01,0.005 [--threads N] [--reuse]

Writes OUT/table.md (markdown) and prints it; --reuse reads the runs already finished in OUT (so a
new option set runs only its own cases), --table also writes the table where validate.py puts it
on the validation page. Reads only slamsph's outputs; the checks are those of
scripts/validate.py (drag below 1 % of the weight; air gauge pressure within 50 Pa and spurious
speeds below 0.024 m/s after settling) plus the P45 figures (touch-down speed, peak acceleration,
peak centre pressure, max air speed, penetrations). The runs go one at a time, each on every core
(max(1, cores // 1), the split of scripts/core_split.py) unless --threads says otherwise.
"""
import argparse
import csv
import json
import math
import os
import pathlib
import subprocess

from core_split import announce, threads_per_run  # scripts/ is the script's own folder

ROOT = pathlib.Path(__file__).resolve().parent.parent
SLAMSPH = pathlib.Path(os.environ.get("SLAMSPH", ROOT / "build" / "slamsph"))
G = 9.81

OPTION_SETS = {
    "default (alpha 0.5, all pairs)": [],
    "approaching-only viscosity": ["physics.viscosity=approaching"],
    "air alpha 0.1": ["physics.air_alpha=0.1"],
    "air alpha 0.05": ["physics.air_alpha=0.05"],
    "Morris-Monaghan switch (alpha_min 0.05, decay 0.2)": ["physics.viscosity_switch=morris_monaghan"],
    "air slips along solids (no air wall viscosity)": ["physics.air_wall_viscosity=false"],
    # the time step: cfl 0.5 (the paper's) is at the stability limit once alpha is lowered
    "default, cfl 0.25": ["time.cfl=0.25"],
    "air alpha 0.1, cfl 0.25": ["physics.air_alpha=0.1", "time.cfl=0.25"],
    "air alpha 0.05, cfl 0.25": ["physics.air_alpha=0.05", "time.cfl=0.25"],
    # c_W twice the default 10 x free-fall speed (c_A = c_f c_W follows): the water 4x stiffer
    "c_W 28 m/s": ["physics.water_sound_speed=28"],
    # a background pressure in both phases, carried by the walls (docs/method.md C22): 0.05 and
    # 0.1 B_A (B_A = rho_A c_A^2 / gamma_A = 37 kPa at c_W = 14, spec A4), with the air placed
    # where the water is (1.35 dp from the walls' inner layer) or at the default 2.2 dp
    "background 1.85 kPa, air clearance 1.35 dp": ["physics.background_pressure=1850",
                                                   "air.clearance=1.35"],
    "background 1.85 kPa": ["physics.background_pressure=1850"],
    "background 3.7 kPa, air clearance 1.35 dp": ["physics.background_pressure=3700",
                                                  "air.clearance=1.35"],
}


def run(case, sets, out, threads, reuse):
    """Runs one case (or, with reuse, reads a finished run already in `out`); the exit status,
    summary, time series and, for a failed run, the reason the run stopped."""
    summary_path = out / "summary.json"
    finished = summary_path.exists() and json.loads(summary_path.read_text()).get("status") in (
        "completed", "failed")
    if not (reuse and finished):
        cmd = [str(SLAMSPH), "run", str(ROOT / case), "--out", str(out), "--force", "--quiet",
               "--threads", str(threads)]
        for s in sets:
            cmd += ["--set", s]
        subprocess.run(cmd, capture_output=True, text=True)
    summary = json.loads(summary_path.read_text()) if summary_path.exists() else {}
    rc = 0 if summary.get("status") == "completed" else 3
    if not (out / "timeseries.csv").exists():  # refused before it started
        return 2, summary, {}, ["the case was refused (see slamsph check)"]
    with open(out / "timeseries.csv", newline="") as f:
        reader = csv.reader(f)
        header = [h.split(" ")[0] for h in next(reader)]
        rows = [r for r in reader if len(r) == len(header)]
    data = {name: [float(r[i]) for r in rows] for i, name in enumerate(header)}
    return rc, summary, data, [summary.get("failure", "no summary")]


def air_drop_drag(d):
    """Mean drag / weight of the plate in air alone, from 0.1 s after release until it is 2B
    (0.9 m) above the floor (check 1; as scripts/validate.py)."""
    window = [i for i, t in enumerate(d["t"]) if t >= 0.1 and d["plate_gap"][i] >= 0.9]
    return sum(d["plate_specific_force"][i] for i in window) / len(window) / G


def still_air_figures(d):
    """Worst mean air gauge pressure and the largest water and air speeds after settling
    (check 3)."""
    after = [i for i, t in enumerate(d["t"]) if t >= 0.0]
    worst = max((d["mean_air_pressure"][i] for i in after), key=abs)
    return (worst, max(d["max_water_speed"][i] for i in after),
            max(d["max_air_speed"][i] for i in after))


def trend(args):
    """The default option set at several resolutions: checks 1-3 (issue check 5). The squeeze
    film against the model of docs/method.md §3, as scripts/validate.py evaluates it."""
    from validate import squeeze_model, RHO_A
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    peak_model, gap_model, _, _ = squeeze_model(62.5, 0.45, RHO_A, 0.1)
    edge_model = math.sqrt(3 * (62.5 / 0.45) * G / (2 * RHO_A))
    lines = [f"Default option set against dp (`scripts/air_options.py --trend {args.trend}`).", "",
             "| dp | air drop: drag / weight | still water + air: worst mean air gauge P | "
             "spurious water / air speed | squeeze film: peak speed / model − 1 | "
             "edge air speed / u* − 1 | gap at the peak (model "
             f"{gap_model * 1e3:.1f} mm) |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for dp in [float(x) for x in args.trend.split(",")]:
        sets = [f"resolution.dp={dp}"]
        cells = [f"{dp:g} m"]
        rc, s, d, err = run("cases/validation/air_drop.toml", sets, out / f"air_drop_{dp:g}",
                            args.threads, args.reuse)
        cells.append(f"{100 * air_drop_drag(d):.2f} %" if rc == 0 else f"failed: {err[0][:90]}")
        rc, s, d, err = run("cases/validation/hydrostatic_air.toml", sets, out / f"still_{dp:g}",
                            args.threads, args.reuse)
        if rc == 0:
            worst, water, air = still_air_figures(d)
            cells += [f"{worst:.1f} Pa", f"{water:.3f} / {air:.3f} m/s"]
        else:
            cells += [f"failed: {err[0][:90]}", ""]
        rc, s, d, err = run("cases/validation/squeeze_floor.toml", sets,
                            out / f"squeeze_{dp:g}", args.threads, args.reuse)
        td = s.get("touchdown")
        if td:  # a run stopped after the speed peak still has it
            stopped = "" if rc == 0 else " (run stopped after it)"
            cells += [f"{td['speed'] / peak_model - 1:+.3f}{stopped}",
                      f"{td['max_air_speed'] / edge_model - 1:+.3f}", f"{td['gap'] * 1e3:.1f} mm"]
        else:
            cells += [f"failed: {err[0][:90]}", "", ""]
        lines.append("| " + " | ".join(cells) + " |")
        print(lines[-1], flush=True)
    (out / "trend.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--dp", type=float, default=0.01)
    parser.add_argument("--threads", type=int, default=0,
                        help="OpenMP threads per run (default: every core; runs go one at a time)")
    parser.add_argument("--out", default=str(ROOT / "build" / "air-options"))
    parser.add_argument("--reuse", action="store_true",
                        help="read finished runs already in OUT instead of running them again")
    parser.add_argument("--table", default="", help="also write the table to this file")
    parser.add_argument("--only", default="",
                        help="run only the option sets whose label contains this text")
    parser.add_argument("--trend", default="",
                        help="instead: the default option set at these resolutions, e.g. "
                             "0.02,0.01,0.005 (runs in build/air-trend unless --out is given)")
    args = parser.parse_args()
    args.threads = threads_per_run(1, args.threads)
    announce("air_options", 1, args.threads)
    if args.trend:
        if args.out == parser.get_default("out"):
            args.out = str(ROOT / "build" / "air-trend")
        return trend(args)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    dp = [f"resolution.dp={args.dp}"]
    lines = [f"Option study at dp = {args.dp} m (`scripts/air_options.py --dp {args.dp}`).", "",
             "| option set | air drop: drag / weight | still water + air: worst mean air gauge P | "
             "spurious water / air speed | P45: V_td | P45: peak acc. | P45: peak P1 | P45: max air speed | "
             "P45: penetrations |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for label, sets in OPTION_SETS.items():
        if args.only not in label:
            continue
        tag = label.split(" (")[0].replace(" ", "_").replace("/", "")
        cells = [label]
        rc, s, d, err = run("cases/validation/air_drop.toml", dp + sets, out / f"{tag}_air_drop", args.threads, args.reuse)
        if rc == 0:
            cells.append(f"{100 * air_drop_drag(d):.2f} %")
        else:
            cells.append(f"failed: {err[0][:90]}")
        rc, s, d, err = run("cases/validation/hydrostatic_air.toml", dp + sets, out / f"{tag}_still", args.threads, args.reuse)
        if rc == 0:
            worst, water, air = still_air_figures(d)
            cells += [f"{worst:.1f} Pa", f"{water:.3f} / {air:.3f} m/s"]
        else:
            cells += [f"failed: {err[0][:90]}", ""]
        rc, s, d, err = run("cases/plate_drop.toml", dp + sets + ["output.snapshot_interval=0.05"],
                            out / f"{tag}_p45", args.threads, args.reuse)
        if rc == 0:
            cells += [f"{s['touchdown']['speed']:.3f} m/s",
                      f"{s['peak_acceleration']['value'] / G:.2f} g",
                      f"{s['probes'][0]['peak']['value'] / 1e3:.2f} kPa",
                      f"{s['max_air_speed']['value']:.1f} m/s", f"{s['max_penetrations']}"]
        else:
            cells += [f"failed: {err[0][:90]}", "", "", "", ""]
        lines.append("| " + " | ".join(cells) + " |")
        (out / "table.md").write_text("\n".join(lines) + "\n")
        print(lines[-1], flush=True)
    print("\n".join(lines))
    if args.table:
        pathlib.Path(args.table).write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
