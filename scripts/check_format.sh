#!/usr/bin/env bash
# clang-format (.clang-format: Google's style at 120 columns) over every C++ file in git. Any file
# that would change fails the run, with the list; `clang-format -i FILE` fixes one. Part of
# scripts/test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
echo "== clang-format: every .cpp, .hpp and .h in git"
differ=()
count=0
while IFS= read -r f; do
  count=$((count + 1))
  clang-format --dry-run -Werror "$f" >/dev/null 2>&1 || differ+=("$f")
done < <(git ls-files '*.cpp' '*.hpp' '*.h')
if [ ${#differ[@]} -gt 0 ]; then
  printf '  %s\n' "${differ[@]}" >&2
  echo "check_format: ${#differ[@]} of $count files are not formatted (clang-format -i FILE fixes one)" >&2
  exit 1
fi
echo "clang-format: $count files formatted"
