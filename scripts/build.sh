#!/usr/bin/env bash
# Installs what is missing (scripts/setup.sh), then configures and builds vpf into build/.
# Incremental: a second run only rebuilds what changed.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
if [ ! -f build/CMakeCache.txt ]; then
  cmake --preset default >/dev/null
fi
# Two cores here: -j2 (libtorch translation units need ~1.2 GB each).
cmake --build build -j2
