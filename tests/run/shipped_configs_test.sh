#!/usr/bin/env bash
# Every configuration and sweep file shipped in examples/ passes validation (`--dry-run`), so a
# renamed key or a range change cannot leave a documented command broken; the dry runs write
# nothing; and a bad value is still refused by name with a non-zero exit.
set -euo pipefail
capsflow="$1"
examples="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
count=0
for config in "$examples"/*.toml; do
  "$capsflow" run --dry-run "$config" > out.toml || { echo "FAIL: $config does not validate"; exit 1; }
  grep -q "^\[time\]" out.toml || { echo "FAIL: no resolved configuration printed for $config"; exit 1; }
  count=$((count + 1))
done
while IFS= read -r sweep; do
  "$capsflow" sweep --dry-run "$sweep" > plan.txt || { echo "FAIL: $sweep does not validate"; exit 1; }
  grep -q "^point_000 " plan.txt || { echo "FAIL: no points listed for $sweep:"; cat plan.txt; exit 1; }
  count=$((count + 1))
done < <(find "$examples/sweeps" -name '*.toml' | sort)
[ "$count" -ge 10 ] || { echo "FAIL: only $count shipped files found under $examples"; exit 1; }
leftovers=$(find . -mindepth 1 -not -name out.toml -not -name plan.txt)
[ -z "$leftovers" ] || { echo "FAIL: a dry run wrote files:"; echo "$leftovers"; exit 1; }
set +e
"$capsflow" run --dry-run "$examples/small.toml" --set time.dt=2 > /dev/null 2> err.txt
rc=$?
set -e
[ "$rc" -ne 0 ] || { echo "FAIL: time.dt = 2 was accepted"; exit 1; }
grep -q "time.dt" err.txt || { echo "FAIL: the error does not name time.dt:"; cat err.txt; exit 1; }
echo "ok: $count shipped files validate"
