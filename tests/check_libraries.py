#!/usr/bin/env python3
"""The chladni program keeps PETSc, SLEPc, MPI, HDF5, ScaLAPACK and gmsh out of every run that does
not use them (ctest: no_heavy_libraries). They live in run-time modules (docs/architecture.md), opened
only when their backend is chosen or listed, or under an MPI launch of several processes.

- `ldd chladni` lists none of them;
- `chladni --version`, `check`, `run` and `sweep` on the eigen backend load none of them, nor any
  module: every object the dynamic loader maps, dlopen()ed ones included, is read from its own
  account (LD_DEBUG=files);
- when the slepc module is built, `chladni list` and `run --backend slepc` do load it and PETSc,
  which shows that the check sees what a module brings in.

usage: check_libraries.py CHLADNI SCENARIO WORKDIR SLEPC_BUILT(0|1)
"""
import os
import re
import shutil
import subprocess
import sys

# Matched against file names only: the build's own path may contain any of these words.
HEAVY = re.compile(r"petsc|slepc|mpi|hdf5|scalapack|gmsh", re.IGNORECASE)


def heavy(paths):
    return sorted({p for p in paths if HEAVY.search(os.path.basename(p))})


def linked(chladni):
    out = subprocess.run(["ldd", chladni], stdout=subprocess.PIPE, text=True, check=True).stdout
    return [line.split()[0] for line in out.splitlines() if line.strip()]


def loaded(cmd, work):
    """Every object the dynamic loader maps while `cmd` runs, and its exit code."""
    log = os.path.join(work, "ld_debug")
    env = dict(os.environ, LD_DEBUG="files", LD_DEBUG_OUTPUT=log)
    env.pop("CHLADNI_MODULE_PATH", None)
    env.pop("CHLADNI_PLUGIN_PATH", None)
    done = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, timeout=240)
    files = set()
    for name in os.listdir(work):
        if name.startswith("ld_debug."):  # one file per process: LD_DEBUG_OUTPUT.<pid>
            with open(os.path.join(work, name), errors="replace") as f:
                for line in f:
                    m = re.search(r"\bfile=(\S+)\s+\[\d+\];\s+(?:needed by|dynamically loaded by)",
                                  line)
                    if m:
                        files.add(m.group(1))
            os.remove(os.path.join(work, name))
    return files, done.returncode, done.stdout


def main():
    chladni, scenario, work, slepc_built = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4] == "1"
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    failures = []

    bad = heavy(linked(chladni))
    print(f"ldd {chladni}: {len(linked(chladni))} libraries, heavy: {bad or 'none'}")
    if bad:
        failures.append(f"the chladni executable links {', '.join(bad)}")

    eigen_runs = {
        "--version": [chladni, "--version"],
        "check": [chladni, "check", scenario, "--backend", "eigen"],
        "run": [chladni, "run", scenario, "--backend", "eigen", "--modes", "6", "--figures", "none",
                "--quiet", "--out", os.path.join(work, "run")],
        "sweep": [chladni, "sweep", scenario, "--over", "Fs=1,2", "--modes", "4", "--figures",
                  "none", "--quiet", "--out", os.path.join(work, "sweep")],
    }
    for what, cmd in eigen_runs.items():
        files, code, output = loaded(cmd, work)
        bad = heavy(files)
        print(f"chladni {what}: exit {code}, {len(files)} objects loaded, heavy: {bad or 'none'}")
        if code != 0:
            failures.append(f"chladni {what} failed with exit code {code}:\n{output}")
        if bad:
            failures.append(f"chladni {what} on the eigen backend loads {', '.join(bad)}")

    if slepc_built:
        for what, cmd in {
            "list": [chladni, "list"],
            "run --backend slepc": [chladni, "run", scenario, "--backend", "slepc", "--modes", "6",
                                    "--figures", "none", "--quiet", "--out",
                                    os.path.join(work, "slepc")],
        }.items():
            files, code, output = loaded(cmd, work)
            names = [os.path.basename(f) for f in files]
            print(f"chladni {what}: exit {code}, {len(files)} objects loaded, "
                  f"{len(heavy(files))} heavy")
            if code != 0:
                failures.append(f"chladni {what} failed with exit code {code}:\n{output}")
            if not any(n.startswith("libchladni_backend_slepc") for n in names) or \
                    not any("petsc" in n for n in names):
                failures.append(f"chladni {what} did not load the slepc module and PETSc: "
                                "the check cannot see dlopen()ed libraries")

    if failures:
        sys.exit("\n".join(failures))
    print("no heavy library where none is needed")


if __name__ == "__main__":
    main()
