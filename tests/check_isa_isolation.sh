#!/usr/bin/env bash
# AVX-512 kernel objects must define no weak (COMDAT) code: the linker could pick such a copy
# for baseline callers and crash a CPU without AVX-512. Each variant's variant.cpp and
# state.cpp are baseline by convention; every other object given here is an AVX-512 kernel.
set -euo pipefail
bad=0
checked=0
for obj in "$@"; do
  case "$(basename "$obj")" in variant.cpp.o | state.cpp.o) continue ;; esac
  checked=$((checked + 1))
  weak=$(nm -C --defined-only "$obj" | awk '$2 ~ /^[WVu]$/ && $3 !~ /^DW\.ref\.__gxx_personality_v0$/ {print}')
  if [ -n "$weak" ]; then
    echo "FAIL: $obj defines weak symbols compiled for AVX-512:"
    echo "$weak"
    bad=1
  fi
done
[ "$checked" -gt 0 ] || { echo "FAIL: no AVX-512 objects given"; exit 1; }
echo "$checked AVX-512 kernel objects define no weak code"
exit $bad
