#!/usr/bin/env bash
# The unit tests (every test that needs no RouDi: ctest label "unit") built with AddressSanitizer
# and UndefinedBehaviorSanitizer, and the runtime's own tests (threads, executors, logging, the
# in-process bus and its WaitSet) and the whole pipeline's threads in real time (fault_test's six
# real-time drives, on the in-process bus) with ThreadSanitizer. Any report fails the run. Part of
# scripts/test.sh; build-asan/ and build-tsan/ sit beside build/.
# Under the sanitizers the threads run SCHED_OTHER (the executor's own fallback, reported as
# degraded): their runtimes take spin locks that yield, and a yield never lets a lower SCHED_FIFO
# priority run. Under TSan, as the pipeline's threads exit, safety, sim_base and sensing spun on
# TSan's clock allocator lock while localization, which held it, sat preempted below them: one
# drive spun on both CPUs for 10 minutes (gdb), two timed out in CI. With SCHED_FIFO refused,
# 66/66 pass, three drives at once on one CPU included.
# Usage: scripts/check_sanitizers.sh [asan|tsan]...   (default: both)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"

# Runs a command with SCHED_FIFO refused: no rtprio limit, and no CAP_SYS_NICE either.
without_fifo() (
  ulimit -r 0
  no_nice=(setpriv --bounding-set=-sys_nice --inh-caps=-sys_nice --)
  if "${no_nice[@]}" true 2>/dev/null; then exec "${no_nice[@]}" "$@"; fi
  [ "$(id -u)" -ne 0 ] || echo "check_sanitizers: cannot drop CAP_SYS_NICE (setpriv): SCHED_FIFO under the sanitizer" >&2
  exec "$@"
)
wanted=("$@")
[ ${#wanted[@]} -gt 0 ] || wanted=(asan tsan)

for which in "${wanted[@]}"; do
  case "$which" in
    asan)
      echo "== sanitizers: address,undefined: the unit tests"
      cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DPICOPILOT_SANITIZE=address,undefined >/dev/null
      cmake --build build-asan -j"$jobs" --target unit_tests
      # The property test's first 250 seeds only: the other 750 run the same code (as they do in
      # the plain build), and under ASan they would add 6 minutes of CPU.
      ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        without_fifo ctest --test-dir build-asan -L unit -E 'safety_property_test\..*seeds (251|501|751)-' -j"$jobs" \
        --output-on-failure --timeout 600
      ;;
    tsan)
      echo "== sanitizers: thread: the runtime's tests and the real-time drives"
      cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=Release -DPICOPILOT_SANITIZE=thread >/dev/null
      cmake --build build-tsan -j"$jobs" --target rt_core_test rt_inproc_bus_test fault_test
      TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
        without_fifo ctest --test-dir build-tsan -R '^(rt_core_test|rt_inproc_bus_test)\.|^fault_test\.drive: .*real time$' -j"$jobs" --output-on-failure --timeout 600
      ;;
    *) echo "check_sanitizers: unknown build '$which' (asan or tsan)" >&2; exit 2 ;;
  esac
done
