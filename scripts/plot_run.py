#!/usr/bin/python3
"""Plots of one slamsph run folder: plate acceleration, velocity and probe pressures against time.

Usage: /usr/bin/python3 scripts/plot_run.py RUN_DIR    (writes RUN_DIR/plots/*.png)
Reads only RUN_DIR/timeseries.csv and RUN_DIR/summary.json; computes no physics.
"""
import csv
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_timeseries(path):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [r for r in reader if len(r) == len(header)]
    return {name: [float(r[i]) for r in rows] for i, name in enumerate(header)}


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    run = pathlib.Path(sys.argv[1])
    data = read_timeseries(run / "timeseries.csv")
    summary = json.loads((run / "summary.json").read_text())
    out = run / "plots"
    out.mkdir(exist_ok=True)
    if "plate_velocity [m/s]" not in data:
        print("no plate in this run: nothing to plot")
        return
    after = [i for i, t in enumerate(data["t [s]"]) if t >= 0.0]
    t = [1e3 * data["t [s]"][i] for i in after]

    def column(name):
        return [data[name][i] for i in after]

    figures = []
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(t, column("plate_acceleration [m/s^2]"), lw=1)
    ax.axhline(-9.81, color="grey", lw=0.6, ls="--", label="free fall (-g)")
    ax.set_xlabel("time after release [ms]")
    ax.set_ylabel("plate acceleration dV/dt [m/s²] (+ up)")
    ax.legend()
    figures.append((fig, "acceleration.png"))

    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(t, column("plate_velocity [m/s]"), lw=1)
    ax.set_xlabel("time after release [ms]")
    ax.set_ylabel("plate velocity [m/s] (+ up)")
    td = summary.get("touchdown")
    if td:
        ax.plot([1e3 * td["time"]], [-td["speed"]], "o", label=f"touch-down {td['speed']:.3f} m/s")
        ax.legend()
    figures.append((fig, "velocity.png"))

    fig, ax = plt.subplots(figsize=(7, 4))
    for probe in summary.get("probes", []):
        name = probe["name"]
        ax.plot(t, [p / 1e3 for p in column(f"{name} [Pa]")], lw=1,
                label=f"{name.upper()} (x = {probe['position']:.3g} m)")
    ax.set_xlabel("time after release [ms]")
    ax.set_ylabel("probe pressure [kPa]")
    ax.legend()
    figures.append((fig, "pressures.png"))

    for fig, name in figures:
        ax = fig.axes[0]
        ax.grid(alpha=0.3)
        ax.set_title(f"{summary.get('status', '')}: {run.name}", fontsize=9)
        fig.tight_layout()
        fig.savefig(out / name, dpi=110)
        plt.close(fig)
        print(out / name)


if __name__ == "__main__":
    main()
