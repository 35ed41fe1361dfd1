#!/usr/bin/env python3
"""`mpirun -np N chladni sweep` against the same sweep on one process (ctest: sweep_mpirun_np2):
every point is computed exactly once, by the rank it belongs to, and sweep.csv agrees row by row
(eigenvalues to 1e-10 relative, identical tracks).

usage: compare_mpi_sweep.py MPIEXEC CHLADNI SCENARIO WORKDIR [NP]
"""
import csv
import json
import os
import shutil
import subprocess
import sys


def run(cmd):
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          timeout=600)
    print("$", " ".join(cmd))
    print(done.stdout)
    if done.returncode != 0:
        sys.exit(f"failed with exit code {done.returncode}")


def rows(directory):
    with open(os.path.join(directory, "sweep.csv")) as f:
        return list(csv.DictReader(f))


def main():
    mpiexec, chladni, scenario, work = sys.argv[1:5]
    np = sys.argv[5] if len(sys.argv) > 5 else "2"
    shutil.rmtree(work, ignore_errors=True)
    common = [chladni, "sweep", scenario, "--over", "Fs=1:4:1", "--over", "m=1,2",
              "--figures", "none", "--quiet"]
    one, many = os.path.join(work, "serial"), os.path.join(work, "np" + np)
    run(common + ["--out", one])
    run([mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", np] + common + ["--out", many])
    a, b = rows(one), rows(many)
    if len(a) != len(b) or not a:
        sys.exit(f"row counts differ: {len(a)} serial, {len(b)} on {np} processes")
    for x, y in zip(a, b):
        lx, ly = float(x["eigenvalue"]), float(y["eigenvalue"])
        if abs(lx - ly) > 1e-10 * max(abs(lx), abs(ly)) or x["track"] != y["track"]:
            sys.exit(f"point {x['point']} mode {x['mode']}: {x} serial but {y} on {np}")
    with open(os.path.join(many, "sweep.json")) as f:
        summary = json.load(f)
    if not summary["complete"] or summary["computed"] != 8 or summary["resumed"] != 0:
        sys.exit(f"expected 8 points computed once each: {summary['computed']} computed, "
                 f"{summary['resumed']} resumed")
    print(f"{len(a)} rows agree on 1 and {np} processes")


if __name__ == "__main__":
    main()
