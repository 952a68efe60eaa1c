#!/usr/bin/env bash
# clang-tidy (.clang-tidy: bug patterns and performance) over every production, benchmark and test
# source of the build (modules/, rt/, perf/, tests/) and the headers they include from there, from
# build/compile_commands.json. Any finding fails the run. Part of scripts/test.sh; run it after a
# build.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -f build/compile_commands.json ]; then
  echo "check_tidy: build/compile_commands.json is missing: build first (scripts/setup.sh)" >&2
  exit 2
fi
echo "== clang-tidy: modules/, rt/, perf/, tests/"
status=0
run-clang-tidy -p build -j"$(nproc)" -quiet "$PWD/(modules|rt|perf|tests)/" 2>&1 | sed 's/\x1b\[[0-9;]*m//g' > build/clang-tidy.log ||
  status=$?
if [ "$status" -ne 0 ] || grep -qE "(error|warning): " build/clang-tidy.log; then
  grep -E "(error|warning): " build/clang-tidy.log | sort -u >&2 || true
  echo "check_tidy: clang-tidy found the above (whole log: build/clang-tidy.log)" >&2
  exit 1
fi
echo "clang-tidy: no findings ($(grep -c '^clang-tidy' build/clang-tidy.log || true) files)"
