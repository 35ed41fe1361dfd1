#!/bin/bash
# The command line parses options and prints; every flow (reading, the memory guard, model
# building, assembly, solving, the drive and the sweep) lives in framework/studies (issue 25,
# docs/architecture.md). A call of that machinery under framework/cli fails this test.
# Usage: no_flow_in_cli.sh SOURCE_DIR
set -u
cli="$1/framework/cli"
pattern='build_model|assemble(_scenario)?\(|prepare_model|check_resources|scenario_size|'
pattern+='model_size|solve_system|solve_verified|\.solve\(|->solve\(|count_below\(|compute_drive|'
pattern+='write_drive_outputs|run_sweep_points|track_sweep|write_sweep_|load_scenario\(|'
pattern+='\.factory\(\)'
found=$(grep -rnE "$pattern" "$cli" --include='*.cpp' --include='*.hpp')
if [ -n "$found" ]; then
  echo "flow logic under framework/cli (it belongs in framework/studies):"
  echo "$found"
  exit 1
fi
# The check must be able to fail: the same pattern finds the flows where they do live.
if ! grep -rqE "$pattern" "$1/framework/studies"; then
  echo "the pattern finds nothing in framework/studies either; it has gone stale"
  exit 1
fi
echo "framework/cli holds no flow logic"
