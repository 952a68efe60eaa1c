#!/bin/sh
# The emc course program end to end, as a course team would do it:
#   1. `cmake --install` the picopilot build into a temporary prefix (only emc-framework and its
#      headers have install rules), and check the .so needs nothing but system/Debian libraries;
#   2. build tests/emc/course_program with its own plain CMakeLists.txt (`target_link_libraries(main
#      emc-framework)`, C++11, -Werror). Installed to /usr/local the library and headers would be in
#      the compiler's default search paths; for the temporary prefix CPATH and LIBRARY_PATH (and
#      LD_LIBRARY_PATH to run it) put them there instead, so the CMakeLists.txt stays untouched;
#   3. start `picopilot sim emc_door.yaml --report`, wait until it waits for a program, run the
#      program, and let the run end when the program exits;
#   4. check the program's and the simulator's output and the referee's report (check_report.cmake).
# iceoryx allows one RouDi per machine: while another one runs (someone else's test), wait and retry.
#
# usage: run_course_program.sh BUILD_DIR SOURCE_DIR WORK_DIR PICOPILOT
set -u
build=$1 src=$2 work=$3 picopilot=$4
here="$src/tests/emc"
sim_pid=""

fail() {
  echo "FAIL: $*"
  for f in install.log configure.log build.log sim.log program.log; do
    [ -f "$work/$f" ] && { echo "--- $f"; tail -n 60 "$work/$f"; }
  done
  exit 1
}
cleanup() { [ -n "$sim_pid" ] && kill -INT "$sim_pid" 2>/dev/null; }
trap cleanup EXIT

rm -rf "$work" && mkdir -p "$work" || fail "cannot create $work"

# 1. Install.
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log" 2>&1 || fail "cmake --install"
so=$(find "$work/prefix" -name libemc-framework.so | head -n 1)
[ -n "$so" ] || fail "no libemc-framework.so under $work/prefix"
lib=$(dirname "$so")
inc="$work/prefix/include"
for h in api.h io.h data.h odom.h rate.h; do [ -f "$inc/emc/$h" ] || fail "not installed: include/emc/$h"; done
ldd "$so" > "$work/ldd.log" 2>&1 || fail "ldd $so"
if grep -q "not found" "$work/ldd.log"; then fail "unresolved libraries: $(grep 'not found' "$work/ldd.log")"; fi
if grep -q "$build" "$work/ldd.log"; then fail "the library needs files from the build tree: $(cat "$work/ldd.log")"; fi

# 2. Build the course program against the installed library only.
export CPATH="$inc" LIBRARY_PATH="$lib"
cmake -S "$here/course_program" -B "$work/program" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS=-Werror \
  > "$work/configure.log" 2>&1 || fail "configuring the course program"
cmake --build "$work/program" > "$work/build.log" 2>&1 || fail "building the course program"
unset CPATH LIBRARY_PATH

# 3. The simulator (retrying while another RouDi runs), then the program.
cd "$work" || fail "cd $work"
deadline=$(( $(date +%s) + 240 ))
while :; do
  "$picopilot" sim "$here/emc_door.yaml" --report "$work/report.json" > "$work/sim.log" 2>&1 &
  sim_pid=$!
  ready=""
  while kill -0 "$sim_pid" 2>/dev/null; do
    if grep -q "waiting for a program" "$work/sim.log"; then ready=yes; break; fi
    sleep 0.1
  done
  [ -n "$ready" ] && break
  wait "$sim_pid"
  sim_pid=""
  grep -q "another iceoryx RouDi is running" "$work/sim.log" || fail "picopilot sim did not start"
  [ "$(date +%s)" -lt "$deadline" ] || fail "another RouDi kept running for 4 minutes"
  echo "another iceoryx RouDi is running; retrying in 3 s"
  sleep 3
done

LD_LIBRARY_PATH="$lib" timeout -s INT 60 "$work/program/main" > "$work/program.log" 2>&1
program_rc=$?

# The program's end ends the run; give the simulator a little while to write its report.
i=0
while kill -0 "$sim_pid" 2>/dev/null && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
kill -0 "$sim_pid" 2>/dev/null && fail "picopilot sim still runs 10 s after the program ended"
wait "$sim_pid"
sim_rc=$?
sim_pid=""

# 4. Checks.
[ "$program_rc" -eq 0 ] || fail "the course program exited with $program_rc"
[ "$sim_rc" -eq 0 ] || fail "picopilot sim exited with $sim_rc"
grep -q "^odometry: x " "$work/program.log" || fail "the program printed no odometry"
grep -q "^wall ahead at 0.4[0-9]* m" "$work/program.log" || fail "the program did not stop 0.5 m before the door"
grep -q "^ahead after the door bell: 1\.[0-9]* m" "$work/program.log" || fail "the door did not open for the program"
grep -q "sim: door request: the door opens" "$work/sim.log" || fail "the simulator did not open the door"
grep -q "Pico says: I arrived at cabinet 0" "$work/sim.log" || fail "the simulator did not say the announcement"
grep -q "emc: program ended" "$work/sim.log" || fail "the run did not end with the program"
cmake -DREPORT="$work/report.json" -P "$here/check_report.cmake" || fail "the report"
echo "PASS: course program built against the installed emc-framework drove picopilot sim"
