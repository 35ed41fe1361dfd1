#!/usr/bin/env bash
# The screenshots of docs/explore.md: explore.html of seed scenarios in headless Chromium.
#   bash docs/scripts/explore_screenshots.sh [path/to/chladni]
# Needs chromium, chromium-driver and python3-selenium (scripts/setup-debian.sh).
set -euo pipefail
cd "$(dirname "$0")/../.."
chladni=${1:-build/bin/chladni}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$chladni" run scenarios/seed/membrane_fixed_150.yaml --out "$work/fixed150" -q > /dev/null
"$chladni" run scenarios/seed/fabric_reinforced.yaml --set edge_springs=3 --out "$work/fabric" -q \
  > /dev/null
python=/usr/bin/python3
"$python" - "$work" <<'PY'
import os, sys, time
from selenium import webdriver
from selenium.webdriver.chrome.service import Service

work = sys.argv[1]
options = webdriver.ChromeOptions()
options.binary_location = "/usr/bin/chromium"
for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1240,800"):
    options.add_argument(a)
driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)


def state(page, query, settle, name, amplitude=False):
    driver.get(f"file://{work}/{page}/explore.html{query}")
    while driver.execute_script("return document.body.dataset.state") != "ready":
        time.sleep(0.05)
    driver.execute_script("chladni.resetSand()")
    time.sleep(settle)
    if amplitude:
        driver.execute_script("chladni.showAmplitude(true)")
    print(name, driver.execute_script("return [chladni.sandStats(), chladni.fps(), chladni.state()]"))
    driver.save_screenshot(f"docs/images/{name}.png")


modes = lambda: driver.execute_script("return chladni.modes()")
driver.get(f"file://{work}/fixed150/explore.html")
time.sleep(1)
# A mode of its own (no pair) and light damping: the response is nearly that mode's standing wave.
single = [m for m in modes()[:14] if m["multiplicity"] == 1][-1]
f = single["frequency_hz"]
state("fixed150", f"?f={f}&at=0.3,0.7&zeta=0.002", 8, "explore_fixed150_sand")
state("fixed150", f"?f={f}&at=0.3,0.7&zeta=0.002", 0.5, "explore_fixed150_amplitude", True)
driver.get(f"file://{work}/fabric/explore.html")
time.sleep(1)
f5 = modes()[4]["frequency_hz"]
state("fabric", f"?f={f5}&at=0.5,0.02&zeta=0.01", 8, "explore_fabric_sand")
driver.quit()
PY
echo "docs/images: explore screenshots updated"
