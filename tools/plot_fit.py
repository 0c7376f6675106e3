#!/usr/bin/python3
"""Plot of a soil fit (terraforce fit): measured vs fitted force over time and over depth.

  plot_fit.py FIT_SERIES.csv FIT.json OUT.png
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(series, fit_json, out):
    with open(series, newline="") as f:
        rows = list(csv.DictReader(f))
    col = {k: [float(r[k]) for r in rows] for k in ("t", "z", "F", "F_fit")}
    with open(fit_json) as f:
        fit = json.load(f)
    p = fit["params"]
    title = "c1={:.3g} c20={:.3g} c2p={:.3g} d={:.3g}  RMS {:.3g} N".format(
        p["c1"], p["c20"], p["c2p"], p["d"], fit["rms_residual_N"])
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.5))
    a.plot(col["t"], col["F"], ".", ms=2, color="0.5", label="measured")
    a.plot(col["t"], col["F_fit"], lw=1.2, color="C3", label="fitted model")
    a.set_xlabel("t [s]")
    a.set_ylabel("F [N]")
    a.legend()
    a.grid(alpha=0.3)
    mm = [1e3 * z for z in col["z"]]
    b.plot(mm, col["F"], ".", ms=2, color="0.5", label="measured")
    b.plot(mm, col["F_fit"], lw=1.2, color="C3", label="fitted model")
    b.set_xlabel("z [mm]")
    b.set_ylabel("F [N]")
    b.grid(alpha=0.3)
    fig.suptitle(title, fontsize=10)
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=110, bbox_inches="tight")
    plt.close(fig)
    os.replace(tmp, out)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
