#!/usr/bin/env bash
# The main job from a fresh Debian 12 machine: install, build, and solve the seed's 150 x 150
# fixed-edge fabric sheet with all its figures into out/membrane_fixed_150 (open index.html).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
bash scripts/build.sh
./build/bin/chladni run scenarios/seed/membrane_fixed_150.yaml --out out/membrane_fixed_150 --figures all "$@"
echo "open out/membrane_fixed_150/index.html in a browser to see the figures"
