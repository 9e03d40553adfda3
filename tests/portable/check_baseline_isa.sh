#!/usr/bin/env bash
# vpf's own programs use only the x86-64 baseline (SSE2): no AVX, AVX2 or AVX-512 instruction
# (a VEX/EVEX 'v...' instruction on xmm/ymm/zmm registers) in their code, so a build or a .deb
# made on any x86-64 machine runs on any other. libtorch and oneDNN choose AVX2 or AVX-512
# kernels at run time themselves (docs/cpu.md).
#   check_baseline_isa.sh PROGRAM...     fails naming each program and its first such instruction
set -euo pipefail
failed=0
for program in "$@"; do
  [ -f "$program" ] || continue   # not part of this build (e.g. VPF_WITH_TORCH=OFF)
  first=$(objdump -d --no-show-raw-insn "$program" | grep -m1 -E '^\s+[0-9a-f]+:\s+v[a-z0-9]+\s.*%[xyz]mm' || true)
  if [ -n "$first" ]; then
    echo "$program: uses an instruction beyond the x86-64 baseline:$first" >&2
    failed=1
  fi
done
[ "$failed" -eq 0 ] && echo "checked $# programs: x86-64 baseline only"
exit "$failed"
