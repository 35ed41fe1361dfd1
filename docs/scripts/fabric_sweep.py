#!/usr/bin/env python3
"""Seed §6 sweep of the consistent reinforced-fabric model (docs/seed-comparison.md).

Runs scenarios/seed/fabric_reinforced.yaml for Fs in {1, 100}, Fc in {1, 100, 1e4} and
edge_springs in {0, 3, 75} (18 runs), then compares every run with the baseline
(Fs = Fc = 1, v = 0):
  - eigenvalue ratios lambda_k / lambda_k(baseline);
  - mode shapes by the mass-weighted MAC. Repeated eigenvalues (relative gap < 1e-3) are
    compared as subspaces: for a cluster P of a run and a cluster Q of the baseline (both
    M-orthonormal) the subspace MAC is ||Q^T M P||_F^2 / dim P, the mean squared cosine of their principal angles; each run cluster
    is matched to the baseline cluster (among the first 20 modes) that maximises it.
  - the same against the fixed-edge membrane of the (n-2)^2 interior (the figures the seed
    shows, whose modes are sin(i pi a/(n-1)) sin(j pi b/(n-1))), on the interior nodes.
Standard library only (no numpy), so it runs wherever chladni builds.

usage: docs/scripts/fabric_sweep.py [--chladni build/bin/chladni] [--out out/fabric_sweep]
                                    [--reuse]   (skip runs whose results exist)
"""
import argparse
import csv
import itertools
import math
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENARIO = os.path.join(ROOT, "scenarios", "seed", "fabric_reinforced.yaml")
N = 150
MU = 2.52898e-2
FS_VALUES, FC_VALUES, V_VALUES = (1, 100), (1, 100, 10000), (0, 3, 75)
MODES = 20
GOOD_MAC = 0.9


def run(chladni, out, fs, fc, v, reuse):
    d = os.path.join(out, f"Fs{fs}_Fc{fc}_v{v}")
    if not (reuse and os.path.exists(os.path.join(d, "eigenvalues.csv"))):
        subprocess.run([chladni, "run", SCENARIO, "--out", d, "--figures", "none", "-q",
                        "--set", f"Fs={fs}", "--set", f"Fc={fc}", "--set", f"edge_springs={v}"],
                       check=True, stdout=subprocess.DEVNULL)
    return d


def read_run(d):
    with open(os.path.join(d, "eigenvalues.csv")) as f:
        rows = list(csv.DictReader(f))
    lam = [float(r["eigenvalue"]) for r in rows]
    cluster = [int(r["cluster"]) for r in rows]
    vectors = []
    for k in range(1, len(rows) + 1):
        with open(os.path.join(d, "modes", f"mode_{k:03d}_sheet.csv")) as f:
            vectors.append([float(x) for line in f for x in line.strip().split(",")])
    return lam, cluster, vectors


def mass_weights(n):
    """Lumped masses in the CSV's order (rows bottom first): wire mu*d on the boundary."""
    d, m = 1.0 / (n - 1), 0.25 / (n * n - 4 * n)
    return [MU * d if i in (0, n - 1) or j in (0, n - 1) else m
            for j in range(n) for i in range(n)]


def dot(w, x, y):
    return sum(wi * xi * yi for wi, xi, yi in zip(w, x, y))


def orthonormal(w, vectors):
    """M-orthonormal basis (Gram-Schmidt twice) of the span of vectors."""
    basis = []
    for v in vectors:
        v = list(v)
        for _ in range(2):
            for q in basis:
                c = dot(w, q, v)
                v = [vi - c * qi for vi, qi in zip(v, q)]
        s = math.sqrt(dot(w, v, v))
        basis.append([vi / s for vi in v])
    return basis


def clusters(lam, rtol=1e-3):
    """Consecutive modes whose eigenvalues differ by less than rtol (relative) form one group.
    Looser than chladni's own clusters (1e-8), so that pairs split slightly by the seed's
    off-symmetric spring placement are still compared as one subspace."""
    groups = [[0]]
    for k in range(1, len(lam)):
        if abs(lam[k] - lam[k - 1]) <= rtol * max(abs(lam[k]), abs(lam[k - 1])):
            groups[-1].append(k)
        else:
            groups.append([k])
    return groups


def subspace_mac(w, p_basis, q_basis):
    return sum(dot(w, q, p) ** 2 for p in p_basis for q in q_basis) / len(p_basis)


def best_match(w, p_basis, reference):
    """(MAC, modes of the reference cluster) of the best-matching reference cluster."""
    return max(((subspace_mac(w, p_basis, q), ks) for ks, q in reference), key=lambda t: t[0])


def membrane_reference(n, count):
    """Fixed-edge membrane of the (n-2)^2 interior: clusters of sin·sin modes, full-grid vectors."""
    pairs = sorted(((4 - 2 * math.cos(i * math.pi / (n - 1)) - 2 * math.cos(j * math.pi / (n - 1)),
                     i, j) for i in range(1, 12) for j in range(1, 12)))[:count]
    ones = [1.0] * (n * n)
    groups = {}
    for lam, i, j in pairs:
        groups.setdefault(round(lam, 12), []).append((i, j))
    ref, k = [], 0
    for modes in groups.values():
        vecs = [[math.sin(i * math.pi * a / (n - 1)) * math.sin(j * math.pi * b / (n - 1))
                 for b in range(n) for a in range(n)] for i, j in modes]
        ref.append((list(range(k, k + len(modes))), orthonormal(ones, vecs)))
        k += len(modes)
    return ref


def interior_only(n, x):
    return [0.0 if i in (0, n - 1) or j in (0, n - 1) else x[j * n + i]
            for j in range(n) for i in range(n)]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--chladni", default=os.path.join(ROOT, "build", "bin", "chladni"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "fabric_sweep"))
    ap.add_argument("--reuse", action="store_true")
    args = ap.parse_args()
    w = mass_weights(N)
    ones = [1.0] * (N * N)
    runs = {}
    for fs, fc, v in itertools.product(FS_VALUES, FC_VALUES, V_VALUES):
        runs[(fs, fc, v)] = read_run(run(args.chladni, args.out, fs, fc, v, args.reuse))
    lam0, cl0, x0 = runs[(1, 1, 0)]
    base = [(ks, orthonormal(w, [x0[k] for k in ks])) for ks in clusters(lam0)]
    membrane = membrane_reference(N, MODES + 10)

    print("| Fs | Fc | v | λ1 | λ1/λ1(base) | λ20/λ20(base) | modes with MAC<0.9 vs base |"
          " mean MAC vs base | modes with MAC>0.9 vs fixed membrane |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    details = []
    for (fs, fc, v), (lam, cl, x) in runs.items():
        macs, mem_macs = [0.0] * len(lam), [0.0] * len(lam)
        for ks in clusters(lam):
            p = orthonormal(w, [x[k] for k in ks])
            mac, matched = best_match(w, p, base)
            pi = orthonormal(ones, [interior_only(N, x[k]) for k in ks])
            mem, _ = best_match(ones, pi, membrane)
            for k in ks:
                macs[k], mem_macs[k] = mac, mem
            details.append((fs, fc, v, [k + 1 for k in ks], lam[ks[0]], mac,
                            [m + 1 for m in matched], mem))
        changed = sum(1 for m in macs if m < GOOD_MAC)
        fixed_like = sum(1 for m in mem_macs if m > GOOD_MAC)
        print(f"| {fs} | {fc:g} | {v} | {lam[0]:.6g} | {lam[0] / lam0[0]:.4g} |"
              f" {lam[-1] / lam0[-1]:.4g} | {changed}/{len(lam)} | {sum(macs) / len(macs):.3f} |"
              f" {fixed_like}/{len(lam)} |")
    print()
    print("| Fs | Fc | v | modes | λ | subspace MAC vs base | best base modes |"
          " MAC vs fixed membrane |")
    print("|---:|---:|---:|---|---:|---:|---|---:|")
    for fs, fc, v, ks, lam, mac, matched, mem in details:
        print(f"| {fs} | {fc:g} | {v} | {ks} | {lam:.6g} | {mac:.3f} | {matched} | {mem:.3f} |")


if __name__ == "__main__":
    sys.exit(main())
