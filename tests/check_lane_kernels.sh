#!/usr/bin/env bash
# The lane kernels are compiled with instruction sets the baseline x86-64 lacks
# (core/CMakeLists.txt). Two things keep that safe and bit-exact, checked here on
# each kernel's object file:
#  1. every function it defines for the linker (T, or W: weak, which the linker may
#     pick for any caller) is its own: in its namespace (lanes_wW) or a template over
#     its vector type (mangled Dv<W>_), so no caller outside the kernel can get code
#     for the wider instruction set;
#  2. no fused multiply-add instruction (a·b + c rounded once would differ from the
#     one-landing path's two roundings).
# Usage: check_lane_kernels.sh WIDTH OBJECT [WIDTH OBJECT …]
set -euo pipefail
status=0
while [ $# -ge 2 ]; do
  width=$1 object=$2
  shift 2
  foreign=$(nm --defined-only "$object" | awk '$2 == "T" || $2 == "W" {print $3}' |
            grep -v -E "Dv${width}_|lanes_w${width}" || true)
  if [ -n "$foreign" ]; then
    echo "lane kernel $width: functions that callers outside the kernel could be linked to:"
    echo "$foreign" | c++filt | sed 's/^/  /'
    status=1
  fi
  fused=$(objdump -d --no-show-raw-insn "$object" | grep -c -E '\svfn?m(add|sub)' || true)
  if [ "$fused" != 0 ]; then
    echo "lane kernel $width: $fused fused multiply-add instructions"
    status=1
  fi
  [ $status = 0 ] && echo "lane kernel $width: $(nm --defined-only "$object" | awk '$2 == "T" || $2 == "W"' | wc -l) functions, all its own; no fused multiply-add"
done
exit $status
