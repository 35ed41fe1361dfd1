#!/usr/bin/env bash
# The plugin workflow of docs/writing-a-plugin.md, end to end: install chladni into a temporary
# prefix, copy examples/plate_plugin as a user would (so it cannot lean on the source tree),
# build it against the prefix with find_package(chladni), and run its checks.
#   plugin_example.sh <cmake> <ctest> <generator> <chladni build dir> <chladni source dir> <work dir>
set -euo pipefail
cmake=$1 ctest=$2 generator=$3 build=$4 source=$5 work=$6
unset CHLADNI_PLUGIN_PATH
rm -rf "$work"
mkdir -p "$work"
"$cmake" --install "$build" --prefix "$work/prefix" > "$work/install.log"
cp -r "$source/examples/plate_plugin" "$work/plate_plugin"
rm -rf "$work/plate_plugin/build"  # someone's own build of the example must not leak in
"$cmake" -S "$work/plate_plugin" -B "$work/plate_plugin/build" -G "$generator" \
  -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
"$cmake" --build "$work/plate_plugin/build"
"$ctest" --test-dir "$work/plate_plugin/build" --output-on-failure -V
