#!/usr/bin/env bash
# Whole-process time of the golden suite through `wrinkle check` (18 cases, 17 twins, every comparison and
# FLIP) against the same 18 cases as 18 `wrinkle render` processes (renders only), runs interleaved so that a
# shared machine's load falls on both alike. Prints each run and the median with min-max of wall time.
# Usage: scripts/bench_check.sh [BUILD_DIR] [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/env.sh
build="${1:-build/release}"
wrinkle="${WRINKLE:-$build/wrinkle}"
runs="${2:-7}"
suite=tests/golden/suite.toml
out="$(mktemp -d)"
# The cases as render command lines, from check's own JSON-free listing: name and flags per case.
"$wrinkle" check "$suite" --json "$out/warm.json" >/dev/null # warm Mesa's shader cache for both
python3 - "$suite" >"$out/renders.txt" <<'PY'
import sys, tomllib
suite = tomllib.load(open(sys.argv[1], "rb"))
defaults = suite.get("defaults", {}).get("render", {})
for case in suite["case"]:
    flags = dict(defaults, **case.get("render", {}))
    args = []
    for k, v in flags.items():
        if isinstance(v, bool):
            if v: args.append(f"--{k}")
        else:
            args += [f"--{k}", ",".join(map(str, v)) if isinstance(v, list) else str(v)]
    print(" ".join(args))
PY
now() { date +%s.%N; }
cpu() { awk '{printf "%.2f", $1 + $2}' "$out/cpu"; } # user + system seconds of the last timed command
check_times=() render_times=() check_cpu=() render_cpu=()
export wrinkle out
for i in $(seq "$runs"); do
  t0=$(now); /usr/bin/time -f "%U %S" -o "$out/cpu" "$wrinkle" check "$suite" >/dev/null; t1=$(now)
  check_cpu+=("$(cpu)")
  /usr/bin/time -f "%U %S" -o "$out/cpu" bash -c \
    'while read -r line; do "$wrinkle" render $line -o "$out/r.png" >/dev/null; done <"$out/renders.txt"'
  t2=$(now)
  render_cpu+=("$(cpu)")
  check_times+=("$(echo "$t1 - $t0" | bc)") render_times+=("$(echo "$t2 - $t1" | bc)")
  echo "run $i: check ${check_times[-1]} s (CPU ${check_cpu[-1]} s), 18 renders ${render_times[-1]} s (CPU ${render_cpu[-1]} s)"
done
stats() { printf '%s\n' "$@" | sort -n | awk '{a[NR]=$1} END {printf "median %.2f s (%.2f-%.2f)", a[int((NR+1)/2)], a[1], a[NR]}'; }
echo "wrinkle check, whole process: wall $(stats "${check_times[@]}"), CPU $(stats "${check_cpu[@]}")"
echo "18 wrinkle render processes:  wall $(stats "${render_times[@]}"), CPU $(stats "${render_cpu[@]}")"
rm -rf "$out"
