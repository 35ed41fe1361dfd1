#!/usr/bin/python3
"""The seed's 18-point sweep against 18 separate `chladni run` calls, in the same run.

  A: chladni sweep scenarios/seed/fabric_reinforced_sweep.yaml --out DIR        (fresh DIR)
  B: for each of the 18 points: chladni run fabric_reinforced_sweep.yaml --set Fs=.. --set Fc=..
     --set edge_springs=.. --out DIR/p<k>

Both write the same per-point results (eigenvalues.csv, summary.json, modes.vtu, mode CSVs and,
unless --figures none, each point's Chladni figures and gallery); the sweep adds its tracking,
sweep.csv and its own figures. A and B alternate REPEATS times; the medians and the median of the
pairwise ratios A/B are printed. The target of issue 6 is A/B <= 0.4.

It also runs the sweep with --no-reuse, to show what reusing the symbolic factorization and the
previous point's modes as the start vector saves (per-phase sums from the points' summary.json).

usage: bench/sweep_18.py [--chladni build/bin/chladni] [--repeats 3] [--figures chladni|none]
"""
import argparse
import itertools
import json
import os
import shutil
import statistics
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENARIO = os.path.join(ROOT, "scenarios/seed/fabric_reinforced_sweep.yaml")
POINTS = list(itertools.product(["1", "100"], ["1", "100", "1e4"], ["0", "3", "75"]))


def timed(commands):
    start = time.monotonic()
    for c in commands:
        subprocess.run(c, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.monotonic() - start


def sweep(args, out, *extra):
    shutil.rmtree(out, ignore_errors=True)
    return [[args.chladni, "sweep", SCENARIO, "--out", out, "-q", "--figures", args.figures, *extra]]


def runs(args, out):
    shutil.rmtree(out, ignore_errors=True)
    return [[args.chladni, "run", SCENARIO, "--set", f"Fs={fs}", "--set", f"Fc={fc}",
             "--set", f"edge_springs={es}", "--out", os.path.join(out, f"p{k}"), "-q",
             "--figures", args.figures] for k, (fs, fc, es) in enumerate(POINTS)]


def phase_sums(out):
    sums = {}
    for k in range(1, 19):
        with open(os.path.join(out, "points", f"point_{k:04}", "summary.json")) as f:
            s = json.load(f)
        for name, v in s["times_seconds"].items():
            sums[name] = sums.get(name, 0) + v
        sums["operations"] = sums.get("operations", 0) + s["convergence"]["operations"]
        sums["reused"] = sums.get("reused", 0) + (s["convergence"]["reused"] != "")
    return sums


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--chladni", default=os.path.join(ROOT, "build/bin/chladni"))
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--figures", default="chladni", choices=["chladni", "none"])
    args = ap.parse_args()
    a_times, b_times = [], []
    with tempfile.TemporaryDirectory() as work:
        for _ in range(args.repeats):
            a_times.append(timed(sweep(args, os.path.join(work, "sweep"))))
            b_times.append(timed(runs(args, os.path.join(work, "runs"))))
        ratios = [a / b for a, b in zip(a_times, b_times)]
        print(f"fabric_reinforced_sweep, 18 points x 20 modes, figures {args.figures}, "
              f"{args.repeats} alternating repeats, {os.cpu_count()} cores")
        print(f"  sweep          median {statistics.median(a_times):7.2f} s  (runs: "
              + ", ".join(f"{t:.2f}" for t in a_times) + ")")
        print(f"  18 x run       median {statistics.median(b_times):7.2f} s  (runs: "
              + ", ".join(f"{t:.2f}" for t in b_times) + ")")
        print(f"  ratio sweep/runs, median of pairs: {statistics.median(ratios):.3f}  (target <= 0.4)")

        reuse = phase_sums(os.path.join(work, "sweep"))
        t_fresh = timed(sweep(args, os.path.join(work, "fresh"), "--no-reuse"))
        fresh = phase_sums(os.path.join(work, "fresh"))
        print(f"  sweep --no-reuse: {t_fresh:.2f} s")
        print(f"  {'summed over points':<22} {'reuse':>9} {'no reuse':>9}")
        for name in ("factorization", "iteration", "operations", "reused"):
            print(f"  {name:<22} {reuse[name]:9.3f} {fresh[name]:9.3f}")


if __name__ == "__main__":
    main()
