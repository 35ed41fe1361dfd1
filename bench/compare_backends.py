#!/usr/bin/python3
"""Times chladni's backends against Octave and SciPy on the fixed-edge membrane, in one run.

Cases: the fixed membrane at 150², 300², 600², 1000² (20 modes) with chladni `eigen`, chladni
`slepc` on 1 and 2 MPI processes, Octave `eigs(K, 20, 'sm')` (the seed's method, K built with
spdiags/kron, independent of chladni) and SciPy `eigsh(K, 20, sigma=σ)` shift-invert; the
reinforced fabric (scenarios/seed/fabric_reinforced.yaml) on both chladni backends; 2000² on the
chladni paths. Wall time and peak memory come from wait4() (what /usr/bin/time -f "%e %M" reads;
under mpirun it is the largest single process). Octave's and SciPy's eigenvalues are checked
against chladni's. Writes a Markdown table, the fitted growth exponents and an SVG plot.

Needs only python3, python3-scipy, octave and Open MPI (mpirun) from Debian 12.
usage: bench/compare_backends.py [--chladni build/bin/chladni] [--sizes 150,300,600,1000]
                                 [--big 2000] [--out bench/results] [--quick]
"""
import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MPI = ["mpirun", "--allow-run-as-root", "--oversubscribe", "--bind-to", "none"]
MODES = 20


def timed(cmd, log, env=None):
    """Runs cmd; returns (seconds, peak KiB, exit code)."""
    start = time.monotonic()
    with open(log, "w") as out:
        proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, env=env)
        _, status, usage = os.wait4(proc.pid, 0)
    return time.monotonic() - start, usage.ru_maxrss, os.waitstatus_to_exitcode(status)


def membrane_yaml(n, work, method=None):
    with open(os.path.join(ROOT, "scenarios/seed/membrane_fixed_150.yaml")) as f:
        text = f.read()
    text = re.sub(r"nx: 150, ny: 150", f"nx: {n}, ny: {n}", text)
    text = re.sub(r"(?m)^name: .*$", f"name: membrane_fixed_{n}", text)
    # Outputs off: the other tools write nothing either, and VTK at 10⁶ unknowns takes seconds.
    text += "\noutput: {figures: none, vtk: false, mode_csv: false}\n"
    if method:
        text = text.replace("solver:\n", f"solver:\n  options: {{method: {method}}}\n")
    path = os.path.join(work, f"membrane_fixed_{n}{'_' + method if method else ''}.yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


def eigenvalues_csv(directory):
    with open(os.path.join(directory, "eigenvalues.csv")) as f:
        return [float(r["eigenvalue"]) for r in csv.DictReader(f)]


def run_chladni(args, scenario, backend, np, work, label, extra=()):
    out = os.path.join(work, label)
    cmd = [args.chladni, "run", scenario, "--backend", backend, "--out", out, "--quiet",
           "--figures", "none", *extra]
    if np:
        cmd = MPI + ["-np", str(np)] + cmd
    secs, kib, rc = timed(cmd, out + ".log")
    values = eigenvalues_csv(out) if rc == 0 else None
    return {"seconds": secs, "peak_mib": kib / 1024, "rc": rc, "eigenvalues": values,
            "log": out + ".log"}


OCTAVE = r"""
n = {n}; e = ones(n, 1);
T = spdiags([-e 2*e -e], -1:1, n, n); I = speye(n);
K = kron(I, T) + kron(T, I);
opts.tol = 1e-10; opts.maxit = 1000;
d = sort(eigs(K, {modes}, 'sm', opts));
fid = fopen('{out}', 'w'); fprintf(fid, '%.17g\n', d); fclose(fid);
"""

SCIPY = r"""
import numpy as np, scipy.sparse as sp, scipy.sparse.linalg as sla
n = {n}
T = sp.diags([-np.ones(n - 1), 2 * np.ones(n), -np.ones(n - 1)], [-1, 0, 1], format='csc')
I = sp.identity(n, format='csc')
K = (sp.kron(I, T) + sp.kron(T, I)).tocsc()
d = np.sort(sla.eigsh(K, k={modes}, sigma={sigma}, which='LM', tol=1e-10,
                      return_eigenvectors=False))
np.savetxt('{out}', d, fmt='%.17g')
"""


def run_tool(kind, n, work):
    out = os.path.join(work, f"{kind}_{n}.txt")
    # The same shift as chladni's automatic one: −1e-7 · mean(K_ii / M_ii) = −4e-7.
    if kind == "octave":
        script = OCTAVE.format(n=n, modes=MODES, out=out)
        cmd = ["octave", "--no-gui", "--quiet", "--eval", script]
    else:
        script = SCIPY.format(n=n, modes=MODES, sigma=-4e-7, out=out)
        cmd = ["/usr/bin/python3", "-c", script]
    secs, kib, rc = timed(cmd, out + ".log")
    values = [float(x) for x in open(out).read().split()] if rc == 0 else None
    return {"seconds": secs, "peak_mib": kib / 1024, "rc": rc, "eigenvalues": values,
            "log": out + ".log"}


def max_relative_difference(a, b):
    if not a or not b:
        return None
    return max(abs(x - y) / max(abs(x), abs(y), 1e-300) for x, y in zip(a[:MODES], b[:MODES]))


def growth_exponent(points):
    """Least-squares slope of log(time) against log(unknowns)."""
    pts = [(math.log(u), math.log(t)) for u, t in points if t > 0]
    if len(pts) < 2:
        return None
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx if sxx else None


COLOURS = {"eigen": "#1f77b4", "slepc np1": "#d62728", "slepc np2": "#ff7f0e",
           "octave eigs": "#2ca02c", "scipy eigsh": "#9467bd", "slepc np2 factorization-free": "#8c564b"}


def svg_plot(series, path):
    """Log-log plot of wall time against unknowns, one line per tool (plain SVG)."""
    xs = [u for s in series.values() for u, _ in s]
    ys = [t for s in series.values() for _, t in s if t > 0]
    if not xs or not ys:
        return
    x0, x1 = math.log10(min(xs)) - 0.1, math.log10(max(xs)) + 0.1
    y0, y1 = math.floor(math.log10(min(ys))), math.ceil(math.log10(max(ys)))
    W, H, L, B = 640, 420, 70, 50
    px = lambda u: L + (math.log10(u) - x0) / (x1 - x0) * (W - L - 170)
    py = lambda t: H - B - (math.log10(t) - y0) / max(y1 - y0, 1) * (H - B - 20)
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" '
             f'font-family="sans-serif" font-size="12"><rect width="100%" height="100%" fill="white"/>']
    for e in range(y0, y1 + 1):
        parts.append(f'<line x1="{L}" x2="{W-170}" y1="{py(10**e):.1f}" y2="{py(10**e):.1f}" stroke="#ddd"/>'
                     f'<text x="{L-8}" y="{py(10**e)+4:.1f}" text-anchor="end">1e{e}</text>')
    for e in range(math.ceil(x0), math.floor(x1) + 1):
        parts.append(f'<line y1="20" y2="{H-B}" x1="{px(10**e):.1f}" x2="{px(10**e):.1f}" stroke="#ddd"/>'
                     f'<text y="{H-B+16}" x="{px(10**e):.1f}" text-anchor="middle">1e{e}</text>')
    parts.append(f'<text x="{(W-170+L)/2}" y="{H-10}" text-anchor="middle">unknowns</text>'
                 f'<text x="16" y="{(H-B)/2}" transform="rotate(-90 16 {(H-B)/2})" '
                 f'text-anchor="middle">wall time [s]</text>')
    for i, (name, pts) in enumerate(series.items()):
        pts = sorted(p for p in pts if p[1] > 0)
        colour = COLOURS.get(name, "#333")
        path_d = " ".join(f"{'M' if k == 0 else 'L'}{px(u):.1f},{py(t):.1f}" for k, (u, t) in enumerate(pts))
        parts.append(f'<path d="{path_d}" fill="none" stroke="{colour}" stroke-width="2"/>')
        parts += [f'<circle cx="{px(u):.1f}" cy="{py(t):.1f}" r="3" fill="{colour}"/>' for u, t in pts]
        parts.append(f'<line x1="{W-160}" x2="{W-135}" y1="{30+18*i}" y2="{30+18*i}" stroke="{colour}" '
                     f'stroke-width="2"/><text x="{W-130}" y="{34+18*i}">{name}</text>')
    parts.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(parts))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--chladni", default=os.path.join(ROOT, "build/bin/chladni"))
    p.add_argument("--sizes", default="150,300,600,1000")
    p.add_argument("--big", default="2000", help="size run on chladni only ('' to skip)")
    p.add_argument("--out", default=os.path.join(ROOT, "bench/results"))
    p.add_argument("--factorization-free", type=int, default=1000,
                   help="size at which the factorization-free paths are timed (0: none)")
    p.add_argument("--skip-tools", action="store_true", help="no Octave/SciPy")
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)
    work = tempfile.mkdtemp(prefix="chladni-bench-")
    rows, series = [], {}

    def record(case, unknowns, tool, result, reference=None):
        diff = max_relative_difference(result["eigenvalues"], reference) if reference else None
        rows.append({"case": case, "unknowns": unknowns, "tool": tool, **{k: v for k, v in result.items() if k != "eigenvalues"},
                     "max_rel_diff_vs_eigen": diff})
        if result["rc"] == 0 and case.startswith("membrane"):
            series.setdefault(tool, []).append((unknowns, result["seconds"]))
        print(f"{case:>22} {tool:>28}: {result['seconds']:8.2f} s {result['peak_mib']:8.0f} MiB rc={result['rc']}"
              + (f" Δλ={diff:.1e}" if diff is not None else ""), flush=True)

    sizes = [int(s) for s in args.sizes.split(",") if s]
    big = [int(s) for s in args.big.split(",") if s]
    for n in sizes + big:
        scenario, case, u = membrane_yaml(n, work), f"membrane {n}²", n * n
        ref = run_chladni(args, scenario, "eigen", 0, work, f"eigen_{n}")
        record(case, u, "eigen", ref)
        ref_values = ref["eigenvalues"]
        for np_ in ([1, 2] if n not in big else [2]):
            record(case, u, f"slepc np{np_}", run_chladni(args, scenario, "slepc", np_, work, f"slepc{np_}_{n}"), ref_values)
        if n == args.factorization_free:
            # The two factorization-free paths: LOBPCG + BoomerAMG (method: factorization-free)
            # and Krylov–Schur shift-invert with an inner CG + BoomerAMG solve.
            record(case, u, "slepc np2 LOBPCG+AMG",
                   run_chladni(args, membrane_yaml(n, work, "factorization-free"), "slepc", 2, work,
                               f"slepc_lobpcg_{n}"), ref_values)
            record(case, u, "slepc np2 KS+CG+AMG",
                   run_chladni(args, scenario, "slepc", 2, work, f"slepc_cg_{n}",
                               ["-st_ksp_type", "cg", "-st_pc_type", "hypre", "-st_ksp_rtol", "1e-12"]),
                   ref_values)
        if n in big or args.skip_tools:
            continue
        for tool, kind in (("octave eigs", "octave"), ("scipy eigsh", "scipy")):
            record(case, u, tool, run_tool(kind, n, work), ref_values)

    fabric = os.path.join(ROOT, "scenarios/seed/fabric_reinforced.yaml")
    fabric_note = ""
    if os.path.exists(fabric):
        ref = run_chladni(args, fabric, "eigen", 0, work, "fabric_eigen")
        record("fabric_reinforced", 0, "eigen", ref)
        for np_ in (1, 2):
            record("fabric_reinforced", 0, f"slepc np{np_}",
                   run_chladni(args, fabric, "slepc", np_, work, f"fabric_slepc{np_}"), ref["eigenvalues"])
    else:
        fabric_note = "scenarios/seed/fabric_reinforced.yaml is missing: the fabric case was skipped."
        print(fabric_note)

    exponents = {tool: growth_exponent([pt for pt in pts if pt[0] >= 300 ** 2]) for tool, pts in series.items()}
    with open(os.path.join(args.out, "results.json"), "w") as f:
        json.dump({"rows": rows, "exponents": exponents, "note": fabric_note}, f, indent=2)
    svg_plot(series, os.path.join(args.out, "backends.svg"))
    print(markdown(rows, exponents, fabric_note))


def markdown(rows, exponents, note):
    octave = {r["case"]: r["seconds"] for r in rows if r["tool"] == "octave eigs" and r["rc"] == 0}
    lines = ["| case | unknowns | tool | wall [s] | peak [MiB] | × Octave time | max rel. Δλ vs eigen |",
             "|---|---:|---|---:|---:|---:|---:|"]
    for r in rows:
        ratio = f"{r['seconds'] / octave[r['case']]:.2f}" if r["case"] in octave and r["rc"] == 0 else ""
        diff = "" if r["max_rel_diff_vs_eigen"] is None else f"{r['max_rel_diff_vs_eigen']:.1e}"
        wall = f"{r['seconds']:.2f}" if r["rc"] == 0 else f"failed (rc {r['rc']})"
        lines.append(f"| {r['case']} | {r['unknowns'] or ''} | {r['tool']} | {wall} | {r['peak_mib']:.0f} | {ratio} | {diff} |")
    lines.append("")
    lines.append("Fitted growth exponent of wall time vs unknowns (300² and up): " + ", ".join(
        f"{t} {e:.2f}" for t, e in exponents.items() if e is not None) + ".")
    if note:
        lines.append("")
        lines.append(note)
    return "\n".join(lines)


if __name__ == "__main__":
    main()
