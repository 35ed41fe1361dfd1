#!/usr/bin/python3
"""The progress line of `chladni run`: shown on a terminal, absent when piped, on request there.

Runs a 400 x 400 fixed membrane for 40 modes (an iteration of about a second, so that it
outlasts the half second before a phase is shown) four ways:
  - under a pseudo-terminal: stderr must carry a status line redrawn in place ("\\r" and a
    phase name), and the last one must be erased;
  - piped: stderr must hold no progress at all;
  - piped with --progress: plain "progress: <phase> …" lines, and none with -q.

usage: progress_terminal.py CHLADNI SOURCE_DIR WORK_DIR
"""
import os
import pty
import subprocess
import sys

PHASES = ("assembly", "factorization", "iteration", "completeness", "outputs")


def scenario(source, work):
    with open(os.path.join(source, "scenarios/seed/membrane_fixed_150.yaml")) as f:
        text = f.read().replace("nx: 150, ny: 150", "nx: 400, ny: 400")
    text = text.replace("solver:\n  modes: 20", "solver:\n  modes: 40\n  verify: none")
    text += "\noutput: {figures: none, vtk: false}\n"
    path = os.path.join(work, "membrane_400.yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


def under_terminal(argv):
    """Runs argv with stdout and stderr on a pseudo-terminal; returns what it printed."""
    pid, fd = pty.fork()
    if pid == 0:
        os.execv(argv[0], argv)
    chunks = []
    while True:
        try:
            data = os.read(fd, 65536)
        except OSError:  # the child closed the terminal
            break
        if not data:
            break
        chunks.append(data)
    _, status = os.waitpid(pid, 0)
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"run under a terminal failed: {b''.join(chunks).decode(errors='replace')}")
    return b"".join(chunks).decode(errors="replace")


def piped(argv):
    done = subprocess.run(argv, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"piped run failed: {done.stderr}")
    return done.stderr


def fail(what, text):
    sys.exit(f"FAIL: {what}\n--- output ---\n{text!r}")


def main():
    binary, source, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    sc = scenario(source, work)
    run = [binary, "run", sc, "--out", os.path.join(work, "out")]

    shown = under_terminal(run)
    # (A terminal turns each "\n" into "\r\n", so a status line is "\r" then a phase name.)
    drawn = [shown.rfind(f"\r{p} ") for p in PHASES]
    last = max(drawn)
    if last < 0 or "\x1b[K" not in shown:
        fail("no status line naming a phase was redrawn in place on a terminal", shown)
    if "\r\x1b[K" not in shown[last:]:
        fail("the last status line was not erased", shown)

    quiet = piped(run)
    if "progress" in quiet or "\r" in quiet:
        fail("progress was printed to a pipe without --progress", quiet)

    asked = piped(run + ["--progress"])
    lines = [l for l in asked.splitlines() if l.startswith("progress: ")]
    if not lines or "\r" in asked:
        fail("--progress on a pipe gave no plain progress lines", asked)
    if not any(" done in " in l for l in lines):
        fail("--progress on a pipe did not say when a phase ended", asked)

    silenced = piped(run + ["--progress", "-q"])
    if "progress" in silenced:
        fail("-q did not silence the progress", silenced)
    print(f"ok: terminal status line, {len(lines)} plain lines with --progress, none piped or -q")


if __name__ == "__main__":
    main()
