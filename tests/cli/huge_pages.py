#!/usr/bin/python3
"""run, drive and sweep restart with glibc's malloc on transparent huge pages (huge_pages.hpp).

Where the kernel gives huge pages on request ("[madvise]"), a `chladni run` must be running with
GLIBC_TUNABLES holding glibc.malloc.hugetlb=1 shortly after it starts, and must not with
CHLADNI_HUGEPAGES=0; the process id stays the same (exec, not fork). Elsewhere there is nothing
to check and the test is skipped (exit 77).

usage: huge_pages.py CHLADNI SOURCE_DIR WORK_DIR
"""
import os
import subprocess
import sys
import time

TUNABLE = b"glibc.malloc.hugetlb=1"


def tunables_seen(argv, env):
    """Starts argv and watches its environment until it exits; True if the tunable appeared."""
    child = subprocess.Popen(argv, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    seen = False
    while child.poll() is None and not seen:
        try:
            with open(f"/proc/{child.pid}/environ", "rb") as f:
                seen = TUNABLE in f.read()
        except OSError:
            break
        time.sleep(0.002)
    _, err = child.communicate()
    if child.returncode != 0:
        sys.exit(f"FAIL: {argv} exited {child.returncode}: {err.decode(errors='replace')}")
    return seen


def main():
    binary, source, work = sys.argv[1:4]
    with open("/sys/kernel/mm/transparent_hugepage/enabled") as f:
        if "[madvise]" not in f.read():
            print("skipped: the kernel does not give transparent huge pages on request")
            sys.exit(77)
    os.makedirs(work, exist_ok=True)
    run = [binary, "run", os.path.join(source, "scenarios/seed/membrane_fixed_150.yaml"),
           "--out", os.path.join(work, "out"), "--figures", "none", "-q"]
    env = {k: v for k, v in os.environ.items() if k not in ("GLIBC_TUNABLES", "CHLADNI_HUGEPAGES")}
    if not tunables_seen(run, env):
        sys.exit("FAIL: chladni run did not restart with glibc.malloc.hugetlb=1")
    if tunables_seen(run, dict(env, CHLADNI_HUGEPAGES="0")):
        sys.exit("FAIL: CHLADNI_HUGEPAGES=0 did not keep chladni run as it was started")
    print("ok: run restarts on huge pages, and CHLADNI_HUGEPAGES=0 keeps it as started")


if __name__ == "__main__":
    main()
