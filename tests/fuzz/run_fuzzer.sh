#!/usr/bin/env bash
# Fuzz smoke (CTest label fuzz-smoke): first every committed regression input of the target (crashes found
# before, each must now pass), then SECONDS of fuzzing from the seed corpora into a scratch corpus, so nothing
# is written into the tree. Prints libFuzzer's final stats (executions, coverage).
# usage: run_fuzzer.sh FUZZER SECONDS REGRESSION_DIR SEED_DIR...
set -u
fuzzer=$1 seconds=$2 regressions=$3
shift 3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [ -d "$regressions" ] && [ -n "$(ls -A "$regressions" 2>/dev/null)" ]; then
  "$fuzzer" "$regressions"/* || { echo "run_fuzzer: a regression input fails again"; exit 1; }
fi
seeds=()
for d in "$@"; do [ -d "$d" ] && seeds+=("$d"); done
cd "$work" || exit 1  # crash-* files go here; they are printed below, not left in the tree
"$fuzzer" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$work/" "$work" "${seeds[@]}"
rc=$?
for f in "$work"/crash-* "$work"/leak-* "$work"/timeout-* "$work"/oom-*; do
  [ -e "$f" ] || continue
  echo "run_fuzzer: $(basename "$f") (base64, add it under $regressions once fixed):"
  base64 -w0 "$f"; echo
done
exit $rc
