#!/usr/bin/env bash
# Kernel objects must define no weak (COMDAT) code built for a wider instruction set: the
# linker could pick such a copy for baseline callers and crash a CPU without it.
# AVX-512 kernel objects: no weak symbols at all (each variant's variant.cpp and state.cpp are
# baseline by convention). With --dispatched (Highway objects, which hold baseline code too):
# no weak function may contain a VEX or EVEX instruction (v-prefixed: AVX and later).
set -euo pipefail
dispatched=0
if [ "${1:-}" = --dispatched ]; then dispatched=1; shift; fi
bad=0
checked=0
for obj in "$@"; do
  case "$(basename "$obj")" in variant.cpp.o | state.cpp.o) [ $dispatched = 1 ] || continue ;; esac
  checked=$((checked + 1))
  weak=$(nm --defined-only "$obj" | awk '$2 ~ /^[WVu]$/ && $3 !~ /^DW\.ref\.__gxx_personality_v0$/ {print $3}')
  [ -n "$weak" ] || continue
  if [ $dispatched = 0 ]; then
    echo "FAIL: $obj defines weak symbols compiled for AVX-512:"
    echo "$weak" | c++filt
    bad=1
    continue
  fi
  # Each weak function's instructions: any v-prefixed mnemonic is AVX code.
  wide=$(objdump -d --no-show-raw-insn "$obj" | awk -v list="$(echo "$weak" | tr '\n' ' ')" '
    BEGIN { n = split(list, w, " "); for (i = 1; i <= n; i++) weak[w[i]] = 1 }
    /^[0-9a-f]+ <.*>:$/ { name = substr($2, 2, length($2) - 3); inside = (name in weak) }
    inside && $2 ~ /^v[a-z0-9]+$/ { print name; inside = 0 }')
  if [ -n "$wide" ]; then
    echo "FAIL: $obj: weak functions with AVX instructions:"
    echo "$wide" | c++filt
    bad=1
  fi
done
[ "$checked" -gt 0 ] || { echo "FAIL: no kernel objects given"; exit 1; }
echo "$checked kernel objects define no weak code for a wider instruction set"
exit $bad
