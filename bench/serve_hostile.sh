#!/bin/bash
# 10,000 hostile requests at a fresh course (a benchmark, not a test; bench/serve_hostile.js).
#   bench/serve_hostile.sh [BINARY=build/hamilton] [STUDENTS=300]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/serve_course.sh"
binary=${1:-build/hamilton}; students=${2:-300}
bench_start hostile "$binary" 18433
make_course "$work" "$students"
start_server "$binary" "$work" "$port"
status=0
node "$here/serve_hostile.js" "$work/links.csv" "$port" "$SERVER_PID" || status=$?
echo "server: $(ps -o rss=,nlwp= -p "$SERVER_PID" | awk '{printf "%d MB resident, %d threads", $1/1024, $2}')"
stop_server
exit $status
