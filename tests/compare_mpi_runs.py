#!/usr/bin/env python3
"""Runs a scenario with the slepc backend on 1 and on N MPI processes and checks that the
eigenvalues agree to 1e-10 relative (ctest: slepc_mpirun_np2).

usage: compare_mpi_runs.py MPIEXEC CHLADNI SCENARIO WORKDIR [NP]
"""
import csv
import os
import subprocess
import sys


def run(cmd):
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          timeout=600)
    print("$", " ".join(cmd))
    print(done.stdout)
    if done.returncode != 0:
        sys.exit(f"failed with exit code {done.returncode}")


def eigenvalues(directory):
    with open(os.path.join(directory, "eigenvalues.csv")) as f:
        return [float(row["eigenvalue"]) for row in csv.DictReader(f)]


def main():
    mpiexec, chladni, scenario, work = sys.argv[1:5]
    np = sys.argv[5] if len(sys.argv) > 5 else "2"
    # CI runs as root; Open MPI refuses that unless told, and the machine may have fewer cores.
    launch = [mpiexec, "--allow-run-as-root", "--oversubscribe", "-np"]
    common = [chladni, "run", scenario, "--backend", "slepc", "--figures", "none", "--quiet"]
    one, many = os.path.join(work, "np1"), os.path.join(work, "np" + np)
    run(launch + ["1"] + common + ["--out", one])
    run(launch + [np] + common + ["--out", many])
    a, b = eigenvalues(one), eigenvalues(many)
    if len(a) != len(b) or not a:
        sys.exit(f"mode counts differ: {len(a)} on 1 process, {len(b)} on {np}")
    for k, (x, y) in enumerate(zip(a, b), start=1):
        scale = max(abs(x), abs(y))
        if scale > 0 and abs(x - y) / scale > 1e-10:
            sys.exit(f"mode {k}: {x!r} on 1 process but {y!r} on {np}")
    print(f"{len(a)} eigenvalues agree to 1e-10 on 1 and {np} processes")


if __name__ == "__main__":
    main()
