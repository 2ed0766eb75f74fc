#!/usr/bin/env bash
# Runs Reef's benchmarks and writes the results as JSON: tests/bench/run.sh [OUT.json] [REPETITIONS]
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-build/bench.json}
reps=${2:-5}
cmake --build build -j2 --target bench >/dev/null
./build/tests/bench --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true \
  --benchmark_out="$out" --benchmark_out_format=json
echo "bench: results in $out"
