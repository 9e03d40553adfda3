#!/usr/bin/env bash
# Runs a command as on another kind of x86-64 CPU, to see before CI (or a user) does what
# a machine without a feature does (docs/cpu.md):
#   scripts/as_cpu.sh no-bf16 -- COMMAND...  this CPU without native bfloat16
#   scripts/as_cpu.sh avx2 -- COMMAND...     an AVX2-only CPU (Zen 3, Haswell..Alder Lake): no AVX-512 at all
# vpf's own choices (--precision auto, the bf16 tests' skips) read VPF_CPU_FEATURES; libtorch
# picks its kernels from CPUID, so its two caps are set too: ATEN_CPU_CAPABILITY (ATen's vector
# kernels) and ONEDNN_MAX_CPU_ISA (oneDNN's convolutions and matrix products).
# Hiding a feature the CPU lacks changes nothing, so this is safe on any machine.
set -euo pipefail
if [ $# -lt 3 ] || [ "$2" != "--" ]; then
  echo "usage: scripts/as_cpu.sh no-bf16|avx2 -- COMMAND [ARGS...]" >&2
  exit 2
fi
kind=$1
shift 2
flags=$(grep -m1 '^flags' /proc/cpuinfo | cut -d: -f2)
hide() {  # the mask of every flag of this CPU that matches the pattern
  local mask=""
  for f in $flags; do [[ $f =~ $1 ]] && mask+="${mask:+,}-$f"; done
  echo "${mask:--avx512_bf16}"
}
case "$kind" in
  no-bf16)
    export VPF_CPU_FEATURES=$(hide '^(avx512_bf16|amx_bf16|amx_tile|amx_int8)$')
    # oneDNN below its bf16 instructions; AVX-512 stays (a Skylake/Cascade Lake server).
    grep -qw avx512f <<<"$flags" && export ONEDNN_MAX_CPU_ISA=AVX512_CORE_VNNI
    ;;
  avx2)
    export VPF_CPU_FEATURES=$(hide '^(avx512.*|amx_.*)$')
    export ONEDNN_MAX_CPU_ISA=AVX2
    export ATEN_CPU_CAPABILITY=avx2
    ;;
  *)
    echo "scripts/as_cpu.sh: unknown CPU kind '$kind' (no-bf16 or avx2)" >&2
    exit 2
    ;;
esac
echo "scripts/as_cpu.sh: as $kind: VPF_CPU_FEATURES=$VPF_CPU_FEATURES ONEDNN_MAX_CPU_ISA=${ONEDNN_MAX_CPU_ISA:-} ATEN_CPU_CAPABILITY=${ATEN_CPU_CAPABILITY:-}" >&2
exec "$@"
