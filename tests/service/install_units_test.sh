#!/bin/sh
# Installs picopilot into a fresh prefix and checks what `cmake --install` delivers: every systemd
# unit passes `systemd-analyze verify` with no complaint at all and `systemd-analyze security` rates
# its overall exposure 3.0 or lower, the units name the installed paths, and the installed
# executable finds its installed configuration, maps and scenarios.
# Usage: install_units_test.sh BUILD_DIR PREFIX   (exit 77: systemd-analyze missing, skipped)
set -u
build=$1
prefix=$2
fail() { echo "FAIL: $*"; exit 1; }

rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" > "$prefix.log" 2>&1 || { cat "$prefix.log"; fail "cmake --install"; }
units="$prefix/lib/systemd/system"
for u in picopilot.service picopilot-roudi.service picopilot-safety.service picopilot-controller.service \
         picopilot-roscore.service; do
  [ -f "$units/$u" ] || fail "$u not installed"
done
for f in bin/picopilot etc/picopilot/picopilot.yaml etc/picopilot/roudi.toml etc/picopilot/ros.env \
         etc/picopilot/robots/pico.yaml etc/picopilot/picopilot.rviz \
         share/picopilot/maps/hospital.json share/picopilot/maps/scenarios/hospital_demo.yaml; do
  [ -e "$prefix/$f" ] || fail "$f not installed"
done
grep -q "^ExecStart=$prefix/bin/picopilot safety --config $prefix/etc/picopilot/picopilot.yaml" \
  "$units/picopilot-safety.service" || fail "picopilot-safety.service does not name the installed paths"
grep -q "^WatchdogSec=" "$units/picopilot-controller.service" || fail "no watchdog on the controller"

if command -v systemd-analyze > /dev/null; then
  out=$(cd "$units" && systemd-analyze verify ./*.service 2>&1)
  rc=$?
  [ $rc -eq 0 ] && [ -z "$out" ] || { echo "$out"; fail "systemd-analyze verify (rc $rc)"; }
  echo "systemd-analyze verify: all units clean"
  for u in "$units"/*.service; do
    line=$(cd "$units" && systemd-analyze security --offline=yes "./$(basename "$u")" 2>&1 | tail -n 1)
    exposure=$(echo "$line" | sed -n 's/.*: \([0-9][0-9]*\.[0-9]\).*/\1/p')
    [ -n "$exposure" ] || { echo "$line"; fail "no exposure for $(basename "$u")"; }
    echo "$(basename "$u"): exposure $exposure"
    awk -v e="$exposure" 'BEGIN { exit !(e <= 3.0) }' || fail "$(basename "$u") exposure $exposure > 3.0"
  done
  grep -q "^CapabilityBoundingSet=$" "$units/picopilot-safety.service" || fail "the sandbox is not in the units"
else
  echo "systemd-analyze not found: unit verification skipped"
  skipped=1
fi

# The installed executable, run away from the source tree, loads the installed configuration and
# scenario (then stops: no RouDi runs here; the message says so).
out=$(cd / && "$prefix/bin/picopilot" controller --bus external "$prefix/share/picopilot/maps/scenarios/hospital_demo.yaml" 2>&1)
echo "$out" | grep -q "RouDi" || { echo "$out"; fail "installed picopilot did not get as far as the bus"; }
out=$(cd / && "$prefix/bin/picopilot" controller --config /nonexistent.yaml "$prefix/share/picopilot/maps/scenarios/hospital_demo.yaml" 2>&1)
echo "$out" | grep -q "/nonexistent.yaml" || { echo "$out"; fail "a bad --config is not named"; }
echo "installed picopilot finds its files"
[ "${skipped:-0}" = 1 ] && exit 77
exit 0
