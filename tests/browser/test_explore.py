#!/usr/bin/env python3
"""The explore page (docs/explore.md) in real headless Chromium.

    test_explore.py CHLADNI SCENARIO_DIR WORK_DIR

Runs chladni on small seed scenarios, opens explore.html and the sweep's index.html from file://
and checks the contract of issue 18: no console error; window.chladni.amplitudeAt agrees with
`chladni drive --method modal --no-residual-correction` (frf.csv) within 2 % at several points;
the sand settles on the still places at a resonance (sandStats() < 0.2); the figure changes when
the frequency crosses an eigenfrequency; the URL holds the state; the sweep slider loads every
point. Screenshots of each state are kept in WORK_DIR/screenshots.
"""
import csv
import math
import os
import shutil
import subprocess
import sys
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service

CHLADNI, SCENARIOS, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
SHOTS = os.path.join(WORK, "screenshots")
FAILURES = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        FAILURES.append(what)


def chladni(*args):
    subprocess.run([CHLADNI, *args], check=True, stdout=subprocess.DEVNULL)


def eigenfrequencies(result):
    with open(os.path.join(result, "eigenvalues.csv")) as f:
        return [float(r["frequency_hz"]) for r in csv.DictReader(f)]


def frf(result):
    """{(point, frequency): amplitude} from frf.csv."""
    with open(os.path.join(result, "frf.csv")) as f:
        return {(r["point"], float(r["frequency_hz"])): float(r["amplitude"]) for r in csv.DictReader(f)}


def browser():
    options = webdriver.ChromeOptions()
    options.binary_location = shutil.which("chromium") or "/usr/bin/chromium"
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1240,900",
              "--disable-dev-shm-usage"):
        options.add_argument(a)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=Service(shutil.which("chromedriver")), options=options)


def open_page(driver, path, query=""):
    driver.get("file://" + os.path.abspath(path) + query)
    for _ in range(200):
        if driver.execute_script("return document.body && document.body.dataset.state") == "ready":
            break
        time.sleep(0.05)
    check(driver.execute_script("return document.body.dataset.state") == "ready",
          f"{os.path.basename(path)}{query} reaches data-state=ready")
    errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
    check(not errors, f"{os.path.basename(path)}{query}: no console error {errors[:3]}")


def shot(driver, name):
    driver.save_screenshot(os.path.join(SHOTS, name + ".png"))


def js(driver, code):
    return driver.execute_script("return " + code)


def field_correlation(a, b):
    ma, mb = sum(a) / len(a), sum(b) / len(b)
    num = sum((x - ma) * (y - mb) for x, y in zip(a, b))
    den = math.sqrt(sum((x - ma) ** 2 for x in a) * sum((y - mb) ** 2 for y in b))
    return num / den


def settle(driver, limit_steps=3000):
    """Lets the sand run in real time for 1 s (measuring the frame rate), then steps it until
    sandStats() < 0.2 or limit_steps; returns (ratio, steps, frames per second)."""
    js(driver, "chladni.resetSand()")
    time.sleep(1.0)
    fps = js(driver, "chladni.fps()")
    steps = 0
    ratio = js(driver, "chladni.sandStats()")
    while ratio >= 0.2 and steps < limit_steps:
        js(driver, "chladni.step(20)")
        steps += 20
        ratio = js(driver, "chladni.sandStats()")
    return ratio, steps, fps


def amplitudes_agree(driver, drive_dir, f_res, points, zeta, label):
    """amplitudeAt at the drive point and probes against frf.csv (modal, no residual correction)."""
    table = frf(drive_dir)
    for f in sorted({k[1] for k in table}):
        js(driver, f"chladni.setFrequency({f!r})")
        for name, (x, y) in points.items():
            page = js(driver, f"chladni.amplitudeAt({x}, {y})")
            want = table[(name, f)]
            rel = abs(page - want) / want
            check(rel < 0.02, f"{label}: |x| at {name} ({x},{y}), {f:.6g} Hz, zeta {zeta}: page "
                              f"{page:.6g}, chladni drive {want:.6g} (rel {rel:.1e})")


def bound_holds(driver, full_dir, points, label):
    """The page's truncation bound covers what the modes left out add: against chladni drive with
    its residual correction (the default, close to the exact answer), at every point
    | |x_page| − |x_full| | ≤ ‖x_exact − x_page‖_M / sqrt(M_pp) ≤ bound / sqrt(M_pp)."""
    table = frf(full_dir)
    for f in sorted({k[1] for k in table}):
        js(driver, f"chladni.setFrequency({f!r})")
        bound = js(driver, "chladni.truncation().bound")
        for name, (x, y) in points.items():
            page, full = js(driver, f"chladni.amplitudeAt({x}, {y})"), table[(name, f)]
            allowed = 1.02 * bound / math.sqrt(js(driver, f"chladni.massAt({x}, {y})"))
            check(abs(page - full) <= allowed, f"{label}: at {name}, {f:.6g} Hz the page differs "
                  f"from the residual-corrected drive by {abs(page - full):.3g} <= {allowed:.3g}")


def explore_sheet(driver, scenario, extra, label, at=(0.3, 0.7), zeta=0.02):
    """One lattice scenario: run, drive (modal, no residual correction) and the page's checks."""
    run_dir = os.path.join(WORK, label + "_run")
    chladni("run", scenario, *extra, "--out", run_dir, "--quiet")
    freqs = eigenfrequencies(run_dir)
    k = next(i for i, f in enumerate(freqs) if f > 0 and i >= 4)  # a mode with neighbours
    f_res, f_low, f_high = freqs[k], freqs[k - 2], freqs[k + 2]
    probes = [(0.5, 0.5), (0.12, 0.81), (0.77, 0.33)]
    drive_dir = os.path.join(WORK, label + "_drive")
    above = next(f for f in freqs if f > f_res * (1 + 1e-6))  # the next cluster's
    mid = 0.5 * (f_res + above)
    chladni("drive", scenario, *extra, "--method", "modal", "--no-residual-correction",
            "--at", f"{at[0]},{at[1]}", *sum((["--probe", f"{x},{y}"] for x, y in probes), []),
            "--zeta", str(zeta), "--frequency-range", f"{f_res!r}:{mid!r}:2", "--out", drive_dir,
            "--figures", "none")
    points = {"drive": at, **{f"probe{i + 1}": p for i, p in enumerate(probes)}}
    full_dir = os.path.join(WORK, label + "_drive_full")
    chladni("drive", scenario, *extra, "--method", "modal", "--at", f"{at[0]},{at[1]}",
            *sum((["--probe", f"{x},{y}"] for x, y in probes), []), "--zeta", str(zeta),
            "--frequency-range", f"{f_res!r}:{mid!r}:2", "--out", full_dir, "--figures", "none")

    open_page(driver, os.path.join(run_dir, "explore.html"),
              f"?f={f_res!r}&at={at[0]},{at[1]}&zeta={zeta}")
    state = js(driver, "chladni.state()")
    check(abs(state["f"] - f_res) < 1e-9 * f_res and abs(state["zeta"] - zeta) < 1e-12,
          f"{label}: the URL's f and zeta are the page's state {state}")
    check(len(js(driver, "chladni.modes()")) == len(freqs), f"{label}: modes() lists every mode")
    amplitudes_agree(driver, drive_dir, f_res, points, zeta, label)
    bound_holds(driver, full_dir, points, label)

    js(driver, f"chladni.setFrequency({f_res!r})")
    ratio, steps, fps = settle(driver)
    print(f"     {label}: {state['grains']} grains, {fps:.1f} frames/s in headless Chromium; sand "
          f"ratio {ratio:.3f} after 1 s + {steps} steps", flush=True)
    check(ratio < 0.2, f"{label}: sandStats() = {ratio:.3f} < 0.2 after settling at mode {k + 1}")
    shot(driver, f"{label}_sand_mode{k + 1}")
    js(driver, "chladni.showAmplitude(true)")
    below = js(driver, f"chladni.setFrequency({f_low!r}), chladni.field()")
    shot(driver, f"{label}_amplitude_{f_low:.4g}Hz")
    above = js(driver, f"chladni.setFrequency({f_high!r}), chladni.field()")
    shot(driver, f"{label}_amplitude_{f_high:.4g}Hz")
    r = field_correlation(below, above)
    check(r < 0.9, f"{label}: the figure changes across {freqs[k]:.5g} Hz (correlation of |x| at "
                   f"{f_low:.5g} and {f_high:.5g} Hz: {r:.3f} < 0.9)")
    js(driver, "chladni.showAmplitude(false)")

    open_page(driver, os.path.join(run_dir, "explore.html"), "?mode=3")
    check(js(driver, "chladni.state().mode") == 3, f"{label}: ?mode=3 opens mode 3")
    time.sleep(0.3)
    shot(driver, f"{label}_mode3")
    return run_dir


def drive_page(driver, scenario, extra, label):
    """The page of a drive result starts at the drive's point, frequency and damping."""
    out = os.path.join(WORK, label + "_drivepage")
    chladni("drive", scenario, *extra, "--at", "0.3,0.2", "--mode", "5", "--zeta", "0.03",
            "--method", "modal", "--no-residual-correction", "--out", out)
    freqs = eigenfrequencies(out)
    open_page(driver, os.path.join(out, "explore.html"))
    s = js(driver, "chladni.state()")
    check(abs(s["f"] - freqs[4]) < 1e-6 * freqs[4] and s["zeta"] == 0.03,
          f"{label}: the drive's page starts at mode 5's frequency and zeta 0.03 ({s})")
    time.sleep(0.5)
    shot(driver, f"{label}_drive_result")


def sweep(driver, scenario):
    out = os.path.join(WORK, "sweep")
    shutil.rmtree(out, ignore_errors=True)
    chladni("sweep", scenario, "--over", "Fs=1,4", "--over", "Fc=1,100,10000", "--set", "n=24",
            "--modes", "6", "--figure-size", "240", "--jobs", "2", "--out", out)
    open_page(driver, os.path.join(out, "index.html"))
    points = js(driver, "chladniSweep.points()")
    seen = set()
    for a in range(2):
        for b in range(3):
            want = js(driver, f"chladniSweep.select([{a}, {b}])")
            for _ in range(100):
                if js(driver, "chladniSweep.figureLoaded()") == want:
                    break
                time.sleep(0.02)
            if js(driver, "chladniSweep.figureLoaded()") == want:
                seen.add(want)
            if (a, b) in ((0, 0), (1, 2)):
                shot(driver, f"sweep_point{want}")
    check(len(points) == 6 and seen == {p["point"] for p in points},
          f"sweep: the sliders load every point's figure ({sorted(seen)} of {len(points)})")


def explore_mesh(driver, scenario):
    """A gmsh mesh (skipped when the mesh module is not built): the page samples the linear field
    of the triangles, lists every mode, the sand settles at a resonance, and the figure changes
    across an eigenfrequency."""
    run_dir = os.path.join(WORK, "mesh_run")
    done = subprocess.run([CHLADNI, "run", scenario, "--out", run_dir, "--quiet"],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if done.returncode != 0 and "node source 'mesh'" in done.stdout:
        print("skip mesh: the mesh module is not built", flush=True)
        return
    check(done.returncode == 0, f"mesh: chladni run {scenario} ({done.stdout[-300:]})")
    freqs = eigenfrequencies(run_dir)
    k = 4
    open_page(driver, os.path.join(run_dir, "explore.html"), f"?f={freqs[k]!r}")
    check(js(driver, "CHLADNI_EXPLORE.header.lattice.kind") == "mesh", "mesh: the page knows a mesh")
    check(len(js(driver, "chladni.modes()")) == len(freqs), "mesh: modes() lists every mode")
    js(driver, f"chladni.setFrequency({freqs[k]!r})")
    ratio, steps, fps = settle(driver)
    check(ratio < 0.2, f"mesh: sandStats() = {ratio:.3f} < 0.2 after settling at mode {k + 1}")
    shot(driver, f"mesh_sand_mode{k + 1}")
    js(driver, "chladni.showAmplitude(true)")
    below = js(driver, f"chladni.setFrequency({freqs[k - 2]!r}), chladni.field()")
    above = js(driver, f"chladni.setFrequency({freqs[k + 2]!r}), chladni.field()")
    shot(driver, "mesh_amplitude")
    r = field_correlation(below, above)
    check(r < 0.9, f"mesh: the figure changes across {freqs[k]:.5g} Hz (correlation {r:.3f} < 0.9)")


def frequency_field(driver, run_dir):
    """The frequency field refuses what is not a positive number with a point, says why next to
    the field, and keeps the last valid frequency; a valid entry is taken."""
    open_page(driver, os.path.join(run_dir, "explore.html"))
    f0 = js(driver, "chladni.state().f")
    field = driver.find_element("id", "freqNum")
    for text, why in (("", "enter a frequency"), ("abc", "is not a number"),
                      ("-0.01", "above 0 Hz"), ("0,0165", "as a point: 0.0165")):
        field.clear()
        field.send_keys(text)
        driver.execute_script("document.getElementById('freqNum').dispatchEvent(new Event('change'))")
        message = js(driver, "document.getElementById('freqError').textContent")
        check(why in message and js(driver, "chladni.state().f") == f0,
              f"frequency field: {text!r} is refused ({message!r}), the frequency stays {f0:g} Hz")
    field.clear()
    field.send_keys("0.0165")
    driver.execute_script("document.getElementById('freqNum').dispatchEvent(new Event('change'))")
    check(abs(js(driver, "chladni.state().f") - 0.0165) < 1e-15 and
          js(driver, "document.getElementById('freqError').textContent") == "",
          "frequency field: 0.0165 is taken and the message goes")


def first_view(driver, scenario, label):
    """The page as it opens (no query): at a resonance the drive point excites, with a neutral
    note on the truncation where the figure is faithful, and the sand on the nodal lines."""
    run_dir = os.path.join(WORK, label + "_first")
    done = subprocess.run([CHLADNI, "run", scenario, "--out", run_dir, "--quiet"],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if done.returncode != 0 and "node source 'mesh'" in done.stdout:
        print(f"skip {label}: the mesh module is not built", flush=True)
        return run_dir
    freqs = eigenfrequencies(run_dir)
    open_page(driver, os.path.join(run_dir, "explore.html"))
    state = js(driver, "chladni.state()")
    check(min(abs(state["f"] - f) for f in freqs) < 1e-9 * state["f"],
          f"{label}: the first view sits at an eigenfrequency ({state['f']:.6g} Hz)")
    note = js(driver, "document.getElementById('truncation').textContent")
    check("Bound on what they miss" not in note and
          ("faithful" in note or "Warning" in note or "not lumped" in note),
          f"{label}: the truncation note is plain ({note[:80]!r}...)")
    ratio, steps, fps = settle(driver)
    check(ratio < 0.2, f"{label}: the first view's sand settles on the lines (sandStats() = "
                       f"{ratio:.3f} < 0.2)")
    shot(driver, f"{label}_first_view")
    return run_dir


def timed(what, step, *args, **kwargs):
    timed_value(what, step, *args, **kwargs)


def timed_value(what, step, *args, **kwargs):
    start = time.time()
    value = step(*args, **kwargs)
    print(f"     {what}: {time.time() - start:.1f} s", flush=True)
    return value


def main():
    shutil.rmtree(SHOTS, ignore_errors=True)
    os.makedirs(SHOTS, exist_ok=True)
    start = time.time()
    driver = browser()
    try:
        seed = os.path.join(SCENARIOS, "seed")
        timed("fixed-edge sheet", explore_sheet, driver,
              os.path.join(seed, "membrane_fixed_50.yaml"), [], "fixed50")
        timed("reinforced fabric", explore_sheet, driver,
              os.path.join(seed, "fabric_reinforced.yaml"),
              ["--set", "n=40", "--set", "edge_springs=3"], "fabric40", at=(0.5, 0.02))
        timed("drive result", drive_page, driver,
              os.path.join(seed, "membrane_fixed_corners_50.yaml"), [], "corners50")
        timed("sweep", sweep, driver, os.path.join(seed, "fabric_reinforced.yaml"))
        timed("mesh", explore_mesh, driver, os.path.join(SCENARIOS, "mesh", "annulus.yaml"))
        first = timed_value("first view, sheet", first_view, driver,
                            os.path.join(seed, "membrane_fixed_corners_50.yaml"), "corners50")
        timed("first view, drum", first_view, driver, os.path.join(SCENARIOS, "drum_disc.yaml"),
              "drum")
        timed("frequency field", frequency_field, driver, first)
    finally:
        driver.quit()
    print(f"{len(FAILURES)} failure(s) in {time.time() - start:.1f} s; screenshots in {SHOTS}")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
