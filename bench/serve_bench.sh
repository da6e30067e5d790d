#!/bin/bash
# Throughput and latency of hamilton serve (a benchmark, not a test): STUDENTS students each
# post ANSWERS graded answers over their own keep-alive connection, all at once.
#   bench/serve_bench.sh [BINARY=build/hamilton] [STUDENTS=300] [ANSWERS=20] [RUNS=3] [serve_load.js options…]
# Each run uses a fresh course database in a temporary folder (removed after).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/serve_course.sh"
binary=${1:-build/hamilton}; students=${2:-300}; answers=${3:-20}; runs=${4:-3}
bench_start bench "$binary" 18431
for run in $(seq "$runs"); do
    make_course "$work/$run" "$students"
    start_server "$binary" "$work/$run" "$port"
    before=$(cpu_seconds "$SERVER_PID")
    node "$here/serve_load.js" "$work/$run/links.csv" "$answers" "${@:5}"
    echo "server CPU: $(echo "$(cpu_seconds "$SERVER_PID") - $before" | bc) s; load: $(cut -d' ' -f1-3 /proc/loadavg)"
    stop_server
done
