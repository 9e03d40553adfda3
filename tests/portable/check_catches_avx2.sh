#!/usr/bin/env bash
# The baseline check can fail: a program built with -mavx2 is caught, the same without is not.
#   check_catches_avx2.sh CXX
set -euo pipefail
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cat >"$dir/sum.cc" <<'CC'
float sum_of_squares(const float* a, int n) { float s = 0; for (int i = 0; i < n; ++i) s += a[i] * a[i]; return s; }
int main(int argc, char**) { float a[64] = {}; return static_cast<int>(sum_of_squares(a, 64 / argc)); }
CC
"$1" -O3 -ffast-math -mavx2 "$dir/sum.cc" -o "$dir/avx2"
"$1" -O3 -ffast-math "$dir/sum.cc" -o "$dir/baseline"
check=$(dirname "$0")/check_baseline_isa.sh
if bash "$check" "$dir/avx2" 2>/dev/null; then echo "an -mavx2 program passed the check" >&2; exit 1; fi
bash "$check" "$dir/baseline"
