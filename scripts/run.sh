#!/usr/bin/env bash
# Installs what is missing, builds, and runs picopilot's main job with any arguments given.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
exec build/picopilot "$@"
