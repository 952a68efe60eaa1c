#!/usr/bin/env bash
# Installs what is missing, builds, and runs every check: the format and clang-tidy over the sources, every test
# (ctest), then the unit tests again under ASan+UBSan and the runtime's under TSan. Exits non-zero
# on the first failure.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/check_format.sh
scripts/check_tidy.sh
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 600
scripts/check_sanitizers.sh
