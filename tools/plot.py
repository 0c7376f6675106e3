#!/usr/bin/python3
"""terraforce plots (PNG, matplotlib Agg). Called by the CLI and scripts/demo.

  plot.py indent   RESULT.csv OUT.png
  plot.py run      TIMESERIES.csv METRICS.json OUT_PREFIX
  plot.py compare  OUT_PREFIX NAME AC_TIMESERIES.csv AAC_TIMESERIES.csv [NAME AC AAC ...]
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PHASE_COLORS = {0: "#e8f0fe", 1: "#fef7e0", 2: "#e6f4ea"}
PHASE_NAMES = {0: "setting", 1: "drive", 2: "stop"}


PHASE_CODES = {"setting": 0, "drive": 1, "stop": 2}


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    cols = {}
    for k in (rows[0].keys() if rows else []):
        if k == "phase":
            cols[k] = [PHASE_CODES.get(r[k], -1) for r in rows]
        else:
            cols[k] = [float(r[k]) for r in rows]
    return cols


def save(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110, bbox_inches="tight")
    plt.close(fig)
    os.replace(tmp, path)


def plot_indent(result, out):
    d = read_csv(result)
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    a.plot(d["t"], d["F"], lw=1)
    a.set_xlabel("t [s]")
    a.set_ylabel("F [N]")
    a.set_title("force over time")
    a2 = a.twinx()
    a2.plot(d["t"], [1000 * z for z in d["z"]], color="gray", lw=0.8, ls="--")
    a2.set_ylabel("depth z [mm]", color="gray")
    b.plot([1000 * z for z in d["z"]], d["F"], lw=1)
    b.set_xlabel("depth z [mm]")
    b.set_ylabel("F [N]")
    b.set_title("force over depth")
    for ax in (a, b):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    save(fig, out)


def shade_phases(ax, d):
    t, ph = d["t"], d["phase"]
    start = 0
    for i in range(1, len(t) + 1):
        if i == len(t) or ph[i] != ph[start]:
            ax.axvspan(t[start], t[i - 1], color=PHASE_COLORS.get(int(ph[start]), "white"),
                       zorder=0, lw=0)
            start = i


def force_axes(ax, runs, title):
    base = runs[0][1]
    shade_phases(ax, base)
    f_des = base["f_des"]
    ax.fill_between(base["t"], [0.95 * f for f in f_des], [1.05 * f for f in f_des],
                    color="green", alpha=0.15, lw=0, label="$f_{des}$ ± 5 %")
    ax.plot(base["t"], f_des, color="green", lw=0.8)
    for label, d in runs:
        ax.plot(d["t"], d["F_mea"], lw=0.7, label=label)
    ax.set_ylabel("F [N]")
    ax.set_title(title)
    top = max(max(d["F_mea"]) for _, d in runs)
    ax.set_ylim(0, min(top * 1.05, 2.5 * max(f_des)))
    ax.legend(loc="lower right", fontsize=8)
    ax.grid(alpha=0.3)


def run_figure(runs, title, out):
    fig, axes = plt.subplots(4, 1, figsize=(11, 11), sharex=True)
    force_axes(axes[0], runs, title)
    for label, d in runs:
        axes[1].plot(d["t"], [1000 * (z) for z in d["z_w"]], lw=0.8, label=label)
    axes[1].set_ylabel("wheel depth $z_w$ [mm]")
    axes[1].invert_yaxis()
    axes[1].legend(fontsize=8)
    for label, d in runs:
        if any(g != d["A_gain"][0] for g in d["A_gain"]) or label.startswith("aac"):
            axes[2].plot(d["t"], d["k_NFE"], lw=0.7, label=f"{label} $k_{{NFE}}$")
            axes[2].plot(d["t"], d["k_WMC"], lw=0.7, label=f"{label} $k_{{WMC}}$")
            axes[2].plot(d["t"], d["k_NST"], lw=0.7, label=f"{label} $k_{{NST}}$")
    axes[2].set_ylabel("AAC gain factors")
    axes[2].set_yscale("symlog", linthresh=0.1)
    axes[2].legend(fontsize=7, ncol=3)
    for label, d in runs:
        axes[3].plot(d["t"], d["c_est"], lw=0.8, label=label)
    axes[3].set_yscale("log")
    axes[3].set_ylabel("$c_{est}$ [N/m]")
    axes[3].set_xlabel("t [s]")
    axes[3].legend(fontsize=8)
    for ax in axes[1:]:
        shade_phases(ax, runs[0][1])
        ax.grid(alpha=0.3)
    save(fig, out)


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    mode = argv[1]
    if mode == "indent":
        plot_indent(argv[2], argv[3])
    elif mode == "run":
        d = read_csv(argv[2])
        with open(argv[3]) as f:
            m = json.load(f)
        run_figure([(m["controller"], d)], f"{m['scenario']}: {m['controller']}",
                   argv[4] + ".png")
    elif mode == "compare":
        prefix = argv[2]
        rest = argv[3:]
        for i in range(0, len(rest), 3):
            name, ac, aac = rest[i:i + 3]
            run_figure([("ac", read_csv(ac)), ("aac", read_csv(aac))], f"{name}: AC vs AAC",
                       f"{prefix}{name}.png")
    else:
        print(__doc__)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
