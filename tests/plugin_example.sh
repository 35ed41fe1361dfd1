#!/usr/bin/env bash
# The plugin workflow of docs/writing-a-plugin.md, end to end: install chladni into a temporary
# prefix, copy an example plugin (examples/<name>) as a user would (so it cannot lean on the
# source tree), build it against the prefix with find_package(chladni), and run its checks.
#   plugin_example.sh <cmake> <ctest> <generator> <chladni build dir> <chladni source dir> \
#                     <work dir> <example name>
set -euo pipefail
cmake=$1 ctest=$2 generator=$3 build=$4 source=$5 work=$6 example=$7
unset CHLADNI_PLUGIN_PATH
rm -rf "$work"
mkdir -p "$work"
"$cmake" --install "$build" --prefix "$work/prefix" > "$work/install.log"
cp -r "$source/examples/$example" "$work/$example"
rm -rf "$work/$example/build"  # someone's own build of the example must not leak in
"$cmake" -S "$work/$example" -B "$work/$example/build" -G "$generator" \
  -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
"$cmake" --build "$work/$example/build"
"$ctest" --test-dir "$work/$example/build" --output-on-failure -V
