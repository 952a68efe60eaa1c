#!/usr/bin/env bash
# Runs the shipped scenarios in lockstep with two picopilot builds and says, per scenario, whether
# their reports are byte-identical (wall_time_s aside): the check that a refactoring changed no
# behaviour. Usage: scripts/compare_lockstep.sh OLD_PICOPILOT [NEW_PICOPILOT (default build/picopilot)]
# A build from before the in-process bus (issue 20) starts an embedded RouDi for every run: on a
# shared machine, run it under `flock /tmp/picopilot-roudi.lock`.
set -uo pipefail
cd "$(dirname "$0")/.."
old=${1:?usage: scripts/compare_lockstep.sh OLD_PICOPILOT [NEW_PICOPILOT]}
new=${2:-build/picopilot}
for exe in "$old" "$new"; do
  [ -x "$exe" ] || { echo "compare_lockstep: $exe is not an executable" >&2; exit 2; }
done
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
differ=0
for scenario in maps/scenarios/*.yaml; do
  name=$(basename "$scenario" .yaml)
  for side in old new; do
    exe=$old; [ $side = new ] && exe=$new
    "$exe" run "$scenario" --lockstep --quiet --report "$out/$side.json" > /dev/null 2>&1
    grep -v '"wall_time_s"' "$out/$side.json" > "$out/$side.txt" 2>/dev/null || echo "no report" > "$out/$side.txt"
  done
  if cmp -s "$out/old.txt" "$out/new.txt"; then
    echo "$name: identical"
  else
    echo "$name: DIFFERENT ($(diff "$out/old.txt" "$out/new.txt" | grep -c '^[<>]') lines)"
    differ=1
  fi
done
exit $differ
