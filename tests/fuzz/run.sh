#!/usr/bin/env bash
# Fuzzes the spec reader, validator and lowering (never the mesher) with libFuzzer.
#
#   tests/fuzz/run.sh SECONDS [JOBS]
#
# Builds build-fuzz/spec_fuzzer with clang, ASan and UBSan if needed, seeds the working
# corpus build-fuzz/corpus from examples/ (but the escape response and the reef bed: its 35
# frames and its 300 creatures take over 25 s under ASan on a loaded machine, past the
# per-input timeout; tests/fuzz/seeds/small_bed.yaml stands in for the bed), tests/specs/,
# tests/fuzz/seeds/, tests/fuzz/regressions/ and the committed minimised corpus
# tests/fuzz/corpus/, runs JOBS fuzzers (default 1) for SECONDS of wall time and prints
# the total number of executions. Crashes, timeouts and out-of-memory inputs go
# to build-fuzz/crashes/; each fuzzer is restarted after a finding until time is up.
# Reproduce one with: build-fuzz/spec_fuzzer build-fuzz/crashes/crash-...
# Exit status: 0 when nothing was found, 1 when something was, 2 on a usage error.
# REEF_FUZZ_NICE sets the niceness of the build and the fuzzers (default 19).
set -euo pipefail

if [[ $# -lt 1 || $# -gt 2 || ! "$1" =~ ^[0-9]+$ || ! "${2:-1}" =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: $0 SECONDS [JOBS]" >&2
  exit 2
fi
seconds=$1
jobs=${2:-1}
nice_level=${REEF_FUZZ_NICE:-19}

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$root/build-fuzz
fuzzer=$build/spec_fuzzer
corpus=$build/corpus
crashes=$build/crashes
logs=$build/logs

# Build (incrementally) with clang; the CGAL translation unit takes about a minute.
if [[ ! -f $build/CMakeCache.txt ]]; then
  CC=clang CXX=clang++ nice -n "$nice_level" cmake -S "$root" -B "$build" -DREEF_FUZZ=ON -DREEF_BUILD_TESTS=OFF \
    -DREEF_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
fi
nice -n "$nice_level" cmake --build "$build" --target spec_fuzzer -j2 >/dev/null

# The seed corpus: every spec in the repository, valid or not, named after its path, and
# the committed minimised corpus (tests/fuzz/corpus, inputs named by their SHA-1).
mkdir -p "$corpus" "$crashes" "$logs"
while IFS= read -r -d '' f; do
  rel=${f#"$root"/}
  cp -n "$f" "$corpus/seed_${rel//\//_}"
done < <(find "$root/examples" "$root/tests/specs" "$root/tests/fuzz/seeds" "$root/tests/fuzz/regressions" \
  -type f \( -name '*.yaml' -o -name '*.yml' -o -name '*.json' \) ! -name escape_response.yaml ! -name reef_bed.yaml -print0 2>/dev/null)
if [[ -d $root/tests/fuzz/corpus ]]; then
  cp -n "$root"/tests/fuzz/corpus/* "$corpus"/ 2>/dev/null || true
fi

export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=0:detect_leaks=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

start=$(date +%s)
deadline=$((start + seconds))
before=$(find "$crashes" -type f | wc -l)

# One worker: runs the fuzzer until the deadline, starting it again after each finding.
worker() {
  local id=$1 run=0 left began
  while left=$((deadline - $(date +%s))); ((left > 0)); do
    run=$((run + 1))
    began=$(date +%s)
    nice -n "$nice_level" "$fuzzer" "$corpus" -dict="$root/tests/fuzz/spec.dict" -max_len=65536 -timeout=60 \
      -rss_limit_mb=4096 -max_total_time="$left" -print_final_stats=1 -artifact_prefix="$crashes/" \
      >"$logs/worker$id.run$run.log" 2>&1 || true
    if (($(date +%s) - began < 5 && deadline - $(date +%s) > 5)); then
      echo "worker $id: the fuzzer stopped at once, see $logs/worker$id.run$run.log" >&2
      return
    fi
  done
}

rm -f "$logs"/worker*.log
pids=()
for ((i = 1; i <= jobs; i++)); do
  worker "$i" &
  pids+=($!)
done
trap 'kill "${pids[@]}" 2>/dev/null || true' INT TERM
wait "${pids[@]}"

total=0
for log in "$logs"/worker*.log; do
  n=$(sed -n 's/^stat::number_of_executed_units: *\([0-9]*\).*/\1/p' "$log" | tail -n 1)
  total=$((total + ${n:-0}))
done
after=$(find "$crashes" -type f | wc -l)
found=$((after - before))
echo "fuzzed for $(($(date +%s) - start)) s with $jobs job(s); corpus: $(find "$corpus" -type f | wc -l) inputs"
if ((found > 0)); then
  echo "new findings in $crashes:"
  find "$crashes" -type f -newermt "@$start" -printf '  %f\n'
fi
echo "total executions: $total"
((found == 0))
