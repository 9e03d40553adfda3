#!/usr/bin/env bash
# Installs vpf's dev and gateway components from BUILD_DIR into a temporary prefix, builds the
# project beside this script against it (find_package(vpf CONFIG)), and runs its node while
# the build tree's `vpf sim` publishes the test path (145 observations) on DOMAIN.
#   run_consumer_test.sh BUILD_DIR DOMAIN
set -euo pipefail
build_dir=$1
domain=$2
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d /tmp/vpf_package_test.XXXXXX)
trap 'kill "${sim:-}" "${node:-}" 2>/dev/null || true; rm -rf "$work"' EXIT

for component in dev gateway; do
  cmake --install "$build_dir" --prefix "$work/prefix" --component "$component" >/dev/null
done
test -f "$work/prefix/lib/cmake/vpf/vpfConfig.cmake" || test -f "$work/prefix/lib/x86_64-linux-gnu/cmake/vpf/vpfConfig.cmake"
cmake -S "$here" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" -j 2 >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }

"$work/build/observation_counter" "$domain" 145 >"$work/node.log" 2>&1 &
node=$!
for _ in $(seq 100); do grep -q ready "$work/node.log" && break; sleep 0.1; done
"$build_dir/bin/vpf-sim" --mode expert --path test --domain "$domain" --quiet &
sim=$!
status=0
wait "$node" || status=$?
cat "$work/node.log"
wait "$sim" || true
exit $status
