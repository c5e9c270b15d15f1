#!/usr/bin/env bash
# Instructions per call of one function inside a benchmark, counted by callgrind (valgrind runs
# the AVX2 path: its virtual CPU has no AVX-512). Counts do not depend on the machine's load, so
# they compare two builds while other work runs; they do not see stalls (docs/performance.md).
# Usage: scripts/callgrind_count.sh BUILD_DIR BENCH FILTER FUNCTION
#   e.g. scripts/callgrind_count.sh build capsule_step_bench 'MembraneSelf/level:3/threads:1' \
#          'capsflow::SingleLayerOperator::apply_self'
set -euo pipefail
if [[ $# -ne 4 ]]; then
  echo "usage: $0 BUILD_DIR BENCH FILTER FUNCTION" >&2
  exit 2
fi
build="$1" bench="$2" filter="$3" function="$4"
command -v valgrind > /dev/null || { echo "callgrind_count: valgrind not installed (apt-get install valgrind)" >&2; exit 1; }
make -C "$build" --no-print-directory hwy_timer_stub "$bench" > /dev/null
out="$(mktemp)"
trap 'rm -f "$out"' EXIT
OMP_NUM_THREADS=1 LD_PRELOAD="$build/bench/libhwy_timer_stub.so" \
  valgrind --tool=callgrind --callgrind-out-file="$out" --toggle-collect="$function*" \
  "$build/bench/$bench" --benchmark_filter="$filter" --benchmark_min_time=0.01 > /dev/null 2>&1 ||
  { echo "callgrind_count: valgrind failed" >&2; exit 1; }
# The function's own line in the caller tree carries its inclusive count; its callers' lines
# ("< caller (Nx)") carry the calls.
callgrind_annotate --tree=caller --inclusive=yes "$out" 2>/dev/null | /usr/bin/python3 -c '
import re, sys
function = sys.argv[1]
total, calls = None, 0
block = []
for line in sys.stdin:
    block.append(line)
    m = re.match(r"\s*([\d,]+) \([^)]*\)\s+\*\s+\S*?:(.*)", line)
    if m and m.group(2).startswith(function + "("):
        total = int(m.group(1).replace(",", ""))
        calls = sum(int(c) for l in block for c in re.findall(r"^\s*[\d,]+ \([^)]*\)\s+<.*\((\d+)x\)", l))
        break
    if not line.strip():
        block = []
if total is None or calls == 0:
    sys.exit(f"callgrind_count: {function} not found in the profile")
print(f"{function}: {calls} calls, {total / calls:,.0f} instructions per call")
' "$function"
