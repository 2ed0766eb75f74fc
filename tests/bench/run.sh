#!/usr/bin/env bash
# Runs Reef's benchmarks and writes the results as JSON: tests/bench/run.sh [OUT.json] [REPETITIONS] [FILTER]
# Medians (and means, spreads) over the repetitions; the mesh cases pair each lever with
# the configuration before it, all in the same run; repetitions are interleaved at random
# so that a machine that speeds up or slows down during the run favours no case.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-build/bench.json}
reps=${2:-5}
filter=${3:-.}
cmake --build build -j2 --target bench >/dev/null
./build/tests/bench --benchmark_filter="$filter" --benchmark_repetitions="$reps" --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true \
  --benchmark_out="$out" --benchmark_out_format=json
echo "bench: results in $out"
