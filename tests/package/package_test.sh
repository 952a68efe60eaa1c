#!/bin/sh
# The Debian package end to end (tests/package/CMakeLists.txt): clone SOURCE's committed HEAD into
# WORK, build it and `cpack -G DEB`, lintian (no errors), check the maintainer scripts' unit order
# with stand-in systemctl, then as root: dpkg -i, the installed single-process unit's command with
# --lockstep to success, a rebuild with a higher version (PICOPILOT_VERSION_SUFFIX, incremental)
# installed over it keeping an edited /etc/picopilot/picopilot.yaml, remove, purge, and nothing
# left but the user and group. Everything it made is removed on exit, also on failure.
# Usage: package_test.sh SOURCE_DIR WORK_DIR     (exit 77: cannot run here, skipped with the reason)
set -u
source_dir=$1
work=$2
suffix=+pkgtest1

skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }
step() { echo "== $(date +%H:%M:%S) $*"; }

[ "$(id -u)" -eq 0 ] || skip "needs root (dpkg -i); run as root or skip the label 'package'"
for tool in dpkg dpkg-deb dpkg-query cpack cmake git lintian systemd-sysusers; do
  command -v "$tool" > /dev/null || skip "$tool not found (scripts/setup.sh installs lintian)"
done
commit=$(git -C "$source_dir" rev-parse HEAD 2> /dev/null) || skip "$source_dir is not a git checkout"
if dpkg-query -W -f='${Status}' picopilot 2> /dev/null | grep -q "install\|config-files"; then
  skip "a picopilot package is installed on this machine; this test would replace it"
fi
for path in /usr/bin/picopilot /etc/picopilot /var/lib/picopilot /lib/systemd/system/picopilot.service; do
  [ -e "$path" ] && skip "$path exists (an install not made by the package?); this test would replace it"
done
had_user=0
getent passwd picopilot > /dev/null && had_user=1
had_group=0
getent group picopilot > /dev/null && had_group=1

installed=0
cleanup() {
  rc=$?
  if [ "$installed" = 1 ]; then dpkg --purge picopilot > /dev/null 2>&1 || echo "cleanup: dpkg --purge failed"; fi
  if [ "$had_user" = 0 ] && getent passwd picopilot > /dev/null; then userdel picopilot; fi
  if [ "$had_group" = 0 ] && getent group picopilot > /dev/null; then groupdel picopilot; fi
  rm -rf "$work"
  exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP

rm -rf "$work"
mkdir -p "$work" || fail "cannot make $work"
git -C "$source_dir" diff --quiet HEAD 2> /dev/null ||
  echo "note: $source_dir has uncommitted changes; the package is built from the commit $commit only"

# One build folder for both versions: the second configure changes only the version, so only
# rt/version.cpp recompiles and the two binaries relink.
build_package() {  # VERSION_SUFFIX -> prints the .deb's path
  cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF \
        "-DPICOPILOT_VERSION_SUFFIX=$1" > "$work/configure.log" 2>&1 ||
    { cat "$work/configure.log"; fail "cmake configure (suffix '$1')"; }
  nice -n 10 cmake --build "$work/build" -j"$(nproc)" > "$work/build.log" 2>&1 ||
    { tail -50 "$work/build.log"; fail "build (suffix '$1')"; }
  (cd "$work/build" && cpack -G DEB > "$work/cpack.log" 2>&1) || { cat "$work/cpack.log"; fail "cpack -G DEB"; }
}

step "clone $commit"
git clone --quiet --no-checkout "$source_dir" "$work/src" && git -C "$work/src" checkout --quiet "$commit" ||
  fail "git clone of $source_dir"
step "build and package (first build of the executable: several minutes)"
start=$(date +%s)
build_package ""
version=$(sed -n 's/^set(CPACK_PACKAGE_VERSION "\(.*\)")$/\1/p' "$work/build/CPackConfig.cmake")
arch=$(dpkg --print-architecture)
deb1=$work/build/picopilot_${version}_${arch}.deb
[ -f "$deb1" ] || { ls "$work/build"; fail "cpack made no picopilot_${version}_${arch}.deb"; }
cp "$deb1" "$work/" && deb1=$work/$(basename "$deb1")
echo "built $(basename "$deb1"): $(du -k "$deb1" | cut -f1) KiB in $(( $(date +%s) - start )) s"

step "contents"
dpkg-deb -c "$deb1" > "$work/contents1.txt" || fail "dpkg-deb -c"
for f in ./usr/bin/picopilot ./usr/lib/libemc-framework.so ./usr/include/emc/io.h \
         ./etc/picopilot/picopilot.yaml ./etc/picopilot/roudi.toml ./etc/picopilot/ros.env \
         ./etc/picopilot/picopilot.rviz ./etc/picopilot/robots/pico.yaml \
         ./usr/share/picopilot/maps/hospital.json ./usr/share/picopilot/maps/scenarios/hospital_demo.yaml \
         ./usr/share/doc/picopilot/README.md ./usr/share/doc/picopilot/copyright \
         ./usr/share/doc/picopilot/changelog.gz ./usr/share/man/man1/picopilot.1.gz \
         ./usr/lib/sysusers.d/picopilot.conf \
         ./lib/systemd/system/picopilot.service ./lib/systemd/system/picopilot-safety.service \
         ./lib/systemd/system/picopilot-controller.service ./lib/systemd/system/picopilot-roudi.service \
         ./lib/systemd/system/picopilot-roscore.service; do
  awk '{print $6}' "$work/contents1.txt" | grep -qx "$f" || fail "the package lacks $f"
done
dpkg-deb -e "$deb1" "$work/control1" || fail "dpkg-deb -e"
grep -qx /etc/picopilot/picopilot.yaml "$work/control1/conffiles" || fail "picopilot.yaml is not a conffile"
depends=$(dpkg-deb -f "$deb1" Depends)
echo "Depends: $depends"
case "$depends" in *-dev*) fail "a -dev package among the dependencies" ;; esac
for d in iceoryx libyaml-cpp libopencv libroscpp; do
  case "$depends" in *"$d"*) ;; *) fail "Depends lacks $d" ;; esac
done

step "lintian"
lintian --fail-on error --display-info "$deb1" > "$work/lintian.txt" 2>&1
lintian_rc=$?
cat "$work/lintian.txt"
echo "lintian: $(grep -c '^E:' "$work/lintian.txt") errors, $(grep -c '^W:' "$work/lintian.txt") warnings, $(grep -c '^I:' "$work/lintian.txt") info"
[ $lintian_rc -eq 0 ] || fail "lintian reports errors (rc $lintian_rc)"

step "install $(basename "$deb1")"
installed=1
dpkg -i "$deb1" < /dev/null || fail "dpkg -i $(basename "$deb1")"
getent passwd picopilot > /dev/null || fail "no user picopilot after the install"
getent group picopilot > /dev/null || fail "no group picopilot after the install"
ls /etc/systemd/system/*.wants/picopilot* 2> /dev/null && fail "the install enabled a unit"
out=$(/usr/bin/picopilot --version) || fail "picopilot --version"
echo "$out"
echo "$out" | grep -q "^picopilot $version (git [0-9a-f]" || fail "--version: '$out', expected $version and a commit"
# The services read their configuration but may not change it; RouDi gives its memory to the group.
for f in $(find /etc/picopilot -type f); do
  [ "$(stat -c %U "$f")" = root ] || fail "$f does not belong to root"
  runuser -u picopilot -- test -w "$f" && fail "the service user may write $f"
done
grep -q '^writer = "picopilot"' /etc/picopilot/roudi.toml || fail "the installed roudi.toml does not name the group"
echo "/etc/picopilot: root's, read-only to picopilot; roudi.toml names the group picopilot"

step "maintainer scripts: the unit order (stand-in systemctl)"
fake=$work/fakebin
mkdir -p "$fake"
cat > "$fake/systemctl" << 'FAKE'
#!/bin/sh
echo "systemctl $*" >> "$(dirname "$0")/calls"
if [ "$1" = is-active ]; then
  case " $FAKE_ACTIVE " in *" $3 "*) exit 0 ;; esac
  exit 3
fi
exit 0
FAKE
cat > "$fake/deb-systemd-invoke" << 'FAKE'
#!/bin/sh
echo "invoke $*" >> "$(dirname "$0")/calls"
FAKE
chmod +x "$fake/systemctl" "$fake/deb-systemd-invoke"
# The stops and starts, through either stand-in, in order: "stop controller,stop safety,...".
order() {
  grep -E '^(invoke|systemctl) (start|stop) ' "$fake/calls" |
    sed 's/^[a-z]* //; s/picopilot-//; s/\.service//' | tr '\n' ','
}
: > "$fake/calls"
FAKE_ACTIVE="picopilot-roudi.service picopilot-safety.service picopilot-controller.service" \
  PICOPILOT_PACKAGE_TEST_BIN=$fake sh "$work/control1/postinst" configure 0.0.1 > /dev/null ||
  fail "postinst configure (upgrade) with stand-ins"
got=$(order)
want="stop controller,stop safety,stop roudi,start roudi,start safety,start controller,"
[ "$got" = "$want" ] || fail "upgrade restart order: $got expected $want"
echo "upgrade restart order: $got"
: > "$fake/calls"
FAKE_ACTIVE="" PICOPILOT_PACKAGE_TEST_BIN=$fake sh "$work/control1/postinst" configure 0.0.1 > /dev/null
[ -z "$(order)" ] || fail "postinst started units that were not running: $(order)"
: > "$fake/calls"
FAKE_ACTIVE="" PICOPILOT_PACKAGE_TEST_BIN=$fake sh "$work/control1/postinst" configure "" > /dev/null
grep -q "is-active\|^invoke\|start" "$fake/calls" && fail "a first install looked at or started units: $(cat "$fake/calls")"
: > "$fake/calls"
PICOPILOT_PACKAGE_TEST_BIN=$fake sh "$work/control1/prerm" remove || fail "prerm remove with stand-ins"
got=$(order)
want="stop controller,stop picopilot,stop safety,stop roudi,stop roscore,"
[ "$got" = "$want" ] || fail "remove stop order: $got expected $want"
echo "remove stop order: $got"
: > "$fake/calls"
PICOPILOT_PACKAGE_TEST_BIN=$fake sh "$work/control1/prerm" upgrade 1.0 || fail "prerm upgrade"
[ -s "$fake/calls" ] && fail "prerm upgrade stopped units (the new postinst restarts them): $(cat "$fake/calls")"

step "the installed single-process unit's command, in lockstep"
exec_start=$(sed -n 's/^ExecStart=//p' /lib/systemd/system/picopilot.service)
case "$exec_start" in "/usr/bin/picopilot hospital "*) ;; *) fail "picopilot.service runs '$exec_start'" ;; esac
mkdir -p "$work/run"
lock=${PICOPILOT_ROUDI_LOCK:-}
# shellcheck disable=SC2086  # ExecStart is words
# The lock (when given) is waited for up to 30 minutes; the run itself is bounded to 15.
(cd "$work/run" && ${lock:+flock -w 1800 "$lock"} timeout 900 $exec_start --lockstep) > "$work/run.log" 2>&1
run_rc=$?
tail -25 "$work/run.log"
[ $run_rc -eq 0 ] || fail "$exec_start --lockstep: exit $run_rc"
grep -q "^hospital: SUCCESS" "$work/run.log" || fail "the hospital demo did not succeed (no 'hospital: SUCCESS')"
grep -q "^health (picopilot $version (git " "$work/run.log" || fail "the health table does not name the version"

step "rebuild as $version$suffix (incremental) and upgrade over the edited configuration"
echo "# edited by package_test.sh" >> /etc/picopilot/picopilot.yaml
start=$(date +%s)
build_package "$suffix"
deb2=$work/build/picopilot_${version}${suffix}_${arch}.deb
[ -f "$deb2" ] || { ls "$work/build"; fail "cpack made no $(basename "$deb2")"; }
echo "rebuilt $(basename "$deb2") in $(( $(date +%s) - start )) s"
dpkg --compare-versions "$version$suffix" gt "$version" || fail "$version$suffix is not higher than $version"
dpkg -i "$deb2" < /dev/null || fail "dpkg -i $(basename "$deb2") over $version"
[ "$(dpkg-query -W -f='${Version}' picopilot)" = "$version$suffix" ] || fail "installed version is not $version$suffix"
grep -q "^# edited by package_test.sh" /etc/picopilot/picopilot.yaml || fail "the upgrade lost the edit of picopilot.yaml"
ls /etc/picopilot/*.dpkg-* 2> /dev/null && fail "the upgrade left .dpkg-* copies for an unchanged conffile"
out=$(/usr/bin/picopilot --version)
echo "$out"
echo "$out" | grep -q "^picopilot $version$suffix (git " || fail "--version after the upgrade: '$out'"

step "remove and purge"
dpkg -r picopilot < /dev/null || fail "dpkg -r picopilot"
[ -e /usr/bin/picopilot ] && fail "/usr/bin/picopilot is still there after dpkg -r"
[ -f /etc/picopilot/picopilot.yaml ] || fail "dpkg -r removed the conffiles (only a purge may)"
dpkg --purge picopilot < /dev/null || fail "dpkg --purge picopilot"
installed=0
dpkg-query -W -f='${Status}' picopilot 2> /dev/null | grep -q "installed\|config-files" && fail "dpkg still knows picopilot"
left=""
for f in $(dpkg-deb -c "$deb2" | awk '{print $6}' | sed 's|^\.||'); do
  # Folders shared with other packages (/usr/bin, /usr/lib/sysusers.d...) stay; picopilot's own may not.
  case "$f" in *picopilot*/|*/emc/) [ -d "$f" ] && left="$left $f" ;; */) ;; *) [ -e "$f" ] && left="$left $f" ;; esac
done
for f in /etc/picopilot /var/lib/picopilot /var/lib/picopilot-ros; do [ -e "$f" ] && left="$left $f"; done
[ -z "$left" ] || fail "left after the purge:$left"
getent passwd picopilot > /dev/null && echo "after the purge: the system user and group picopilot stay (Debian leaves system users); this test removes them"
echo "PASS: built, lintian clean of errors, installed, ran, upgraded keeping the edit, removed, purged"
exit 0
