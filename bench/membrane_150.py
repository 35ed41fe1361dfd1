#!/usr/bin/python3
"""The seed's 150 x 150 fixed-edge membrane, 20 modes: chladni against Octave's eigs, one run.

chladni solves scenarios/seed/membrane_fixed_150.yaml (default backend, outputs off) REPEATS
times; the time per phase comes from its summary.json and the wall time from the process.
Octave builds the same matrix itself (K = kron(I,T) + kron(T,I), T = tridiag(-1, 2, -1)) and
runs the seed's method, eigs(K, 20, 'sm'), timed inside Octave (tic/toc, solve only) and as a
whole process. The eigenvalues of both are checked against the closed form
4 - 2cos(i*pi/151) - 2cos(j*pi/151).

usage: bench/membrane_150.py [--chladni build/bin/chladni] [--repeats 5] [--n 150]
"""
import argparse
import csv
import json
import math
import os
import statistics
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

OCTAVE = r"""
n = {n};
e = ones(n, 1);
T = spdiags([-e 2*e -e], -1:1, n, n);
K = kron(speye(n), T) + kron(T, speye(n));
tic; d = eigs(K, 20, 'sm'); t = toc;
d = sort(d);
printf('%.17g\n', t);
printf('%.17g\n', d);
"""


def exact(n, count):
    values = sorted(4 - 2 * math.cos(i * math.pi / (n + 1)) - 2 * math.cos(j * math.pi / (n + 1))
                    for i in range(1, 40) for j in range(1, 40))
    return values[:count]


def run_chladni(binary, n, work):
    with open(os.path.join(ROOT, "scenarios/seed/membrane_fixed_150.yaml")) as f:
        text = f.read().replace("nx: 150, ny: 150", f"nx: {n}, ny: {n}")
    text += "\noutput: {figures: none, vtk: false, mode_csv: false}\n"
    scenario = os.path.join(work, f"membrane_fixed_{n}.yaml")
    with open(scenario, "w") as f:
        f.write(text)
    out = os.path.join(work, "out")
    start = time.monotonic()
    subprocess.run([binary, "run", scenario, "--out", out, "-q"], check=True,
                   stdout=subprocess.DEVNULL)
    wall = time.monotonic() - start
    with open(os.path.join(out, "summary.json")) as f:
        times = json.load(f)["times_seconds"]
    with open(os.path.join(out, "eigenvalues.csv")) as f:
        values = [float(r["eigenvalue"]) for r in csv.DictReader(f)]
    return wall, times, values


def run_octave(n, work):
    script = os.path.join(work, "eigs_bench.m")
    with open(script, "w") as f:
        f.write(OCTAVE.format(n=n))
    start = time.monotonic()
    done = subprocess.run(["octave-cli", "--no-gui", "-q", script], check=True,
                          capture_output=True, text=True)
    wall = time.monotonic() - start
    lines = [float(x) for x in done.stdout.split()]
    return wall, lines[0], lines[1:]


def max_rel_error(values, reference):
    return max(abs(a - b) / b for a, b in zip(values, reference))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--chladni", default=os.path.join(ROOT, "build/bin/chladni"))
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--n", type=int, default=150)
    args = ap.parse_args()
    ref = exact(args.n, 20)
    with tempfile.TemporaryDirectory() as work:
        ch = [run_chladni(args.chladni, args.n, work) for _ in range(args.repeats)]
        oc = [run_octave(args.n, work) for _ in range(args.repeats)]
    med = lambda xs: statistics.median(xs)
    ch_wall = med([c[0] for c in ch])
    ch_solve = med([c[1]["factorization"] + c[1]["iteration"] for c in ch])
    oc_wall = med([o[0] for o in oc])
    oc_solve = med([o[1] for o in oc])
    print(f"membrane {args.n}x{args.n}, 20 modes, median of {args.repeats} runs")
    for phase in ("build", "assembly", "factorization", "iteration", "output", "total"):
        print(f"  chladni {phase:<13} {med([c[1][phase] for c in ch]):8.3f} s")
    print(f"  chladni process       {ch_wall:8.3f} s   max rel. error vs closed form {max_rel_error(ch[0][2], ref):.1e}")
    print(f"  octave eigs (solve)   {oc_solve:8.3f} s   max rel. error vs closed form {max_rel_error(oc[0][2], ref):.1e}")
    print(f"  octave process        {oc_wall:8.3f} s")
    print(f"  ratio, solve only:     octave / chladni = {oc_solve / ch_solve:5.2f}x")
    print(f"  ratio, whole process:  octave / chladni = {oc_wall / ch_wall:5.2f}x")


if __name__ == "__main__":
    main()
