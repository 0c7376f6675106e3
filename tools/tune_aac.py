#!/usr/bin/python3
"""Seeded random search for one AAC parameter set that works on *training* soils that are not
the benchmark suite (interpolations and extrapolations of loose..hard, other loads), so the
tuning is not fitted to the suite's exact parameters. Uses the built CLI:

  tools/tune_aac.py build/terraforce [N_CANDIDATES] [SEED] [KEY=VALUE ...]
  tools/tune_aac.py build/terraforce 0        # evaluate the defaults on the training soils

Prints the best candidate as --set arguments. AC is not tuned here: its gain (controller.A0,
shared by AC and AAC as A0_gain) is the largest that stays well damped on the stiffest soil
(see README, Tuning); AAC's schedule scales it.
"""
import json
import math
import os
import random
import subprocess
import sys
import tempfile

SOILS = {  # c1, c20, c2p, d, sigma_damp
    "loose": (1.0e7, 2.0e5, 5.0e6, 1.0e8, 5.0e3),
    "compacted": (1.0e8, 2.0e6, 1.5e7, 2.0e9, 5.0e3),
    "hard": (1.0e9, 5.0e7, 1.0e9, 5.0e10, 1.0e4),
}


def blend(a, b, w):
    return tuple(math.exp((1 - w) * math.log(x) + w * math.log(y)) for x, y in zip(a, b))


def training_set():
    lo, mid, hi = SOILS["loose"], SOILS["compacted"], SOILS["hard"]
    soils = {
        "very_loose": blend(lo, mid, -0.5),
        "loose_mid": blend(lo, mid, 0.5),
        "mid_hard": blend(mid, hi, 0.5),
        "harder": blend(mid, hi, 1.3),
    }
    cases = []
    for name, s in soils.items():
        for f_des, slip in ((150.0, 0.2), (250.0, 0.4), (80.0, 0.1)):
            cases.append((f"{name}_{int(f_des)}", s, f_des, slip))
    # digging in at high slip
    cases.append(("very_loose_dig", soils["very_loose"], 120.0, 0.85))
    cases.append(("loose_mid_dig", soils["loose_mid"], 200.0, 0.95))
    return cases


def write_case(dirname, name, soil, f_des, slip):
    c1, c20, c2p, d, sd = soil
    path = os.path.join(dirname, name + ".yaml")
    with open(path, "w") as f:
        f.write(f"name: {name}\nsoil: {{c1: {c1:.6g}, c20: {c20:.6g}, c2p: {c2p:.6g}, "
                f"d: {d:.6g}, sigma_damp: {sd:.6g}}}\n"
                "motion: {travel_refresh: true, slip_sinkage_k: 0.05}\n"
                "wheel: {grousers: {count: 20, height: 0.005}}\n"
                f"experiment: {{f_des: {f_des}, slip: {slip}}}\n")
    return path


def evaluate(cli, files, sets, out):
    args = [cli, "compare", *files, "--no-plot", "--out", out]
    for s in sets:
        args += ["--set", s]
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        return None
    with open(os.path.join(out, "comparison.json")) as f:
        return json.load(f)["scenarios"]


def score(results):
    """Lower is better; a broken acceptance criterion costs a lot."""
    total = 0.0
    for sc in results:
        ac, aac = sc["ac"], sc["aac"]
        if aac.get("aborted") or aac["overall"]["max_force_N"] > 2.5 * 250:
            return 1e9
        s_ac = ac["phases"]["setting"]["settling_time_s"]
        s_aac = aac["phases"]["setting"]["settling_time_s"]
        s_aac = 30.0 if s_aac is None else s_aac
        s_ac = 30.0 if s_ac is None else s_ac
        r_ac = ac["phases"]["drive"]["rms_error_N"]
        r_aac = aac["phases"]["drive"]["rms_error_N"]
        total += r_aac + 2.0 * s_aac
        if s_aac >= s_ac:
            total += 200.0
        if r_aac > 1.05 * r_ac:
            total += 50.0 + 10.0 * (r_aac - r_ac)
    return total


SPACE = {  # name: (low, high, log scale)
    "controller.aac.g0": (0.01, 0.1, False),
    "controller.aac.g1": (0.15, 0.8, False),
    "controller.aac.v0": (0.2, 3.0, True),
    "controller.aac.v1": (1.0, 10.0, True),
    "controller.aac.vm": (0.0, 3.0, False),
    "controller.aac.gs": (0.05, 0.6, True),
    "controller.aac.vs": (1.5, 12.0, True),
    "controller.aac.gh": (1.5, 20.0, True),
    "controller.aac.vh": (0.03, 0.7, True),
    "controller.aac.c0": (5e3, 2e5, True),
}


def sample(rng):
    p = {}
    for k, (lo, hi, log) in SPACE.items():
        p[k] = math.exp(rng.uniform(math.log(lo), math.log(hi))) if log else rng.uniform(lo, hi)
    if p["controller.aac.g1"] <= p["controller.aac.g0"]:
        p["controller.aac.g1"] = p["controller.aac.g0"] + 0.1
    return p


def main():
    cli = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 100
    rng = random.Random(int(sys.argv[3]) if len(sys.argv) > 3 else 1)
    extra = sys.argv[4:]
    tmp = tempfile.mkdtemp(prefix="tune_aac_")
    files = [write_case(tmp, *c) for c in training_set()]
    if n == 0:
        res = evaluate(cli, files, extra, os.path.join(tmp, "out"))
        print(f"score of the defaults{' with ' + ' '.join(extra) if extra else ''}: "
              f"{1e9 if res is None else score(res):.1f}")
        for sc in res or []:
            ac, aac = sc["ac"], sc["aac"]
            print(f"  {sc['scenario']:<20} settle AC {ac['phases']['setting']['settling_time_s']} "
                  f"AAC {aac['phases']['setting']['settling_time_s']}  drive RMS "
                  f"AC {ac['phases']['drive']['rms_error_N']:.2f} "
                  f"AAC {aac['phases']['drive']['rms_error_N']:.2f}")
        return
    best = (float("inf"), None)
    for i in range(n):
        p = sample(rng)
        sets = [f"{k}={v:.4g}" for k, v in p.items()] + extra
        res = evaluate(cli, files, sets, os.path.join(tmp, "out"))
        s = 1e9 if res is None else score(res)
        if s < best[0]:
            best = (s, sets)
            print(f"[{i}] score {s:.1f}: " + " ".join(sets), flush=True)
    print("best:", best[0])
    print(" ".join("--set " + s for s in best[1]))


if __name__ == "__main__":
    main()
