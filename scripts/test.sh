#!/usr/bin/env bash
# The whole test suite: installs and builds what is missing, then runs every unit and
# integration test (real processes over DDS, each test on its own domain id).
#   scripts/test.sh            all tests
#   scripts/test.sh -R Sim     only tests whose name matches (ctest arguments)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
# Shared-memory segments left by a participant that crashed would only waste space.
command -v fastdds >/dev/null && fastdds shm clean >/dev/null 2>&1 || true
ctest --test-dir build --output-on-failure -j2 --timeout 300 "$@"
