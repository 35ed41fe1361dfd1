#!/usr/bin/python3
"""The plate against the membrane on the same mesh (docs/performance.md, issue 27).

A free unit square meshed by gmsh with `order: 2` (about 10^5 nodes at the default size 0.0068),
30 modes, once with the `plate` (D = 1, ρh = 1, ν = 0.3) and once with the `membrane`
(T = ρ = 1, free edges) on the same nodes: the membrane uses the mesh's linear sub-triangles.
Prints the median wall time of each, the phases from summary.json, K's nonzeros, and the ratio.

usage: bench/plate_vs_membrane.py [--chladni build/bin/chladni] [--size 0.0068] [--repeats 3]
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

NODES = "  plate: {{type: mesh, outline: {{rectangle: {{width: 1, height: 1}}}}, size: {size}, order: 2}}\n"
COMPONENTS = {
    "plate": "  - {type: plate, on: plate, E: 10.92, nu: 0.3, density: 1, thickness: 1}\n",
    "membrane": "  - {type: membrane, on: plate, T: 1, rho: 1, edges: {outline: free}}\n",
}


def run(chladni, scenario, out):
    start = time.monotonic()
    printed = subprocess.run([chladni, "run", scenario, "--out", out, "--figures", "none"],
                             check=True, capture_output=True, text=True).stdout
    wall = time.monotonic() - start
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    nnz = next((l.split("K has ")[1].split()[0] for l in printed.splitlines() if "K has " in l), "?")
    return wall, summary["times_seconds"], nnz


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--chladni", default=os.path.join(ROOT, "build/bin/chladni"))
    ap.add_argument("--size", type=float, default=0.0068)
    ap.add_argument("--modes", type=int, default=30)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    walls = {}
    with tempfile.TemporaryDirectory() as work:
        for name, component in COMPONENTS.items():
            scenario = os.path.join(work, name + ".yaml")
            with open(scenario, "w") as f:
                f.write(f"name: {name}\nnodes:\n" + NODES.format(size=args.size) +
                        "components:\n" + component + f"solver: {{modes: {args.modes}}}\n")
            results = [run(args.chladni, scenario, os.path.join(work, name)) for _ in range(args.repeats)]
            walls[name] = statistics.median(r[0] for r in results)
            times = results[-1][1]
            phases = ", ".join(f"{k} {v:.2f}" for k, v in times.items() if isinstance(v, (int, float)))
            print(f"{name:<9} wall {walls[name]:7.2f} s (median of {args.repeats}); K nnz {results[-1][2]}; "
                  f"last run: {phases}")
    print(f"plate / membrane: {walls['plate'] / walls['membrane']:.2f}x (target <= 6x)")


if __name__ == "__main__":
    main()
