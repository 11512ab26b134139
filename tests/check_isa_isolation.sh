#!/usr/bin/env bash
# Kernel objects must define no weak (COMDAT) code built for a wider instruction set: the
# linker could pick such a copy for baseline callers and crash a CPU without it.
# AVX-512 kernel objects: no weak symbols at all (mps_add_variant passes only the kernel
# objects, not the folder's baseline ones). With --dispatched (Highway objects, which hold baseline code too):
# no weak function may contain a VEX or EVEX instruction (v-prefixed: AVX and later), or in
# aarch64 objects an SVE one (z or p registers, or the vector-length instructions).
# NM and OBJDUMP name the binutils for the objects' architecture (default nm, objdump).
set -euo pipefail
NM=${NM:-nm}
OBJDUMP=${OBJDUMP:-objdump}
dispatched=0
if [ "${1:-}" = --dispatched ]; then dispatched=1; shift; fi
bad=0
checked=0
for obj in "$@"; do
  checked=$((checked + 1))
  weak=$("$NM" --defined-only "$obj" | awk '$2 ~ /^[WVu]$/ && $3 !~ /^DW\.ref\.__gxx_personality_v0$/ {print $3}')
  [ -n "$weak" ] || continue
  if [ $dispatched = 0 ]; then
    echo "FAIL: $obj defines weak symbols compiled for AVX-512:"
    echo "$weak" | c++filt
    bad=1
    continue
  fi
  # Each weak function's instructions: any v-prefixed mnemonic is AVX code; on aarch64 an
  # operand z0-z31 or p0-p15 (its text before any <symbol>), or rdvl, addvl, addpl, cnt[bhwd],
  # inc[bhwd], dec[bhwd], is SVE code.
  arm=0
  "$OBJDUMP" -f "$obj" | grep -q 'architecture: aarch64' && arm=1
  wide=$("$OBJDUMP" -d --no-show-raw-insn "$obj" | awk -v arm=$arm -v list="$(echo "$weak" | tr '\n' ' ')" '
    BEGIN { n = split(list, w, " "); for (i = 1; i <= n; i++) weak[w[i]] = 1 }
    /^[0-9a-f]+ <.*>:$/ { name = substr($2, 2, length($2) - 3); inside = (name in weak) }
    inside && !arm && $2 ~ /^v[a-z0-9]+$/ { print name; inside = 0 }
    inside && arm && NF >= 2 && $1 ~ /^[0-9a-f]+:$/ {
      ops = ""; for (i = 3; i <= NF && $i !~ /^</; i++) ops = ops " " $i
      if ($2 ~ /^(rdvl|addvl|addpl|(cnt|inc|dec)[bhwd])$/ || ops ~ /(^|[^a-z0-9_])[zp]([0-9]|[12][0-9]|3[01])([.\/]|[],}]|$)/) { print name; inside = 0 }
    }')
  if [ -n "$wide" ]; then
    echo "FAIL: $obj: weak functions with $([ $arm = 1 ] && echo SVE || echo AVX) instructions:"
    echo "$wide" | c++filt
    bad=1
  fi
done
[ "$checked" -gt 0 ] || { echo "FAIL: no kernel objects given"; exit 1; }
echo "$checked kernel objects define no weak code for a wider instruction set"
exit $bad
