#!/usr/bin/python3
"""What figures add to a 20-mode run of the 150 x 150 fixed-edge membrane.

Runs `chladni run scenarios/seed/membrane_fixed_150.yaml` REPEATS times each with
--figures none, chladni (seed gray + sand per mode) and all (adds surfaces and animations), and
prints the median wall time, the figures phase from summary.json, and the bytes written.

usage: bench/figures_cost.py [--chladni build/bin/chladni] [--repeats 5]
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def du(path):
    return sum(os.path.getsize(os.path.join(d, f)) for d, _, fs in os.walk(path) for f in fs)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--chladni", default=os.path.join(ROOT, "build/bin/chladni"))
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    scenario = os.path.join(ROOT, "scenarios/seed/membrane_fixed_150.yaml")
    print(f"membrane_fixed_150, 20 modes, median of {args.repeats} runs")
    print(f"{'figures':<8} {'wall [s]':>9} {'figures [s]':>12} {'solve [s]':>10} {'written [MB]':>13}")
    with tempfile.TemporaryDirectory() as work:
        for kind in ("none", "chladni", "all"):
            walls, figs, solves = [], [], []
            out = os.path.join(work, kind)
            for _ in range(args.repeats):
                start = time.monotonic()
                subprocess.run([args.chladni, "run", scenario, "--out", out, "-q", "--figures", kind],
                               check=True, stdout=subprocess.DEVNULL)
                walls.append(time.monotonic() - start)
                with open(os.path.join(out, "summary.json")) as f:
                    t = json.load(f)["times_seconds"]
                figs.append(t["figures"])
                solves.append(t["factorization"] + t["iteration"])
            print(f"{kind:<8} {statistics.median(walls):9.3f} {statistics.median(figs):12.3f} "
                  f"{statistics.median(solves):10.3f} {du(out) / 1e6:13.1f}")


if __name__ == "__main__":
    main()
