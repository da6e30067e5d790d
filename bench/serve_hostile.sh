#!/bin/bash
# 10,000 hostile requests at a fresh course (a benchmark, not a test; bench/serve_hostile.js).
#   bench/serve_hostile.sh [BINARY=build/hamilton] [STUDENTS=300]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/serve_course.sh"
binary=${1:-build/hamilton}; students=${2:-300}
port=${PORT:-18433}
work=$(mktemp -d /tmp/hamilton-serve-hostile.XXXXXX)
trap 'kill -9 ${SERVER_PID:-} 2>/dev/null || true; rm -rf "$work"' EXIT
echo "$binary; load: $(cut -d' ' -f1-3 /proc/loadavg)"
make_course "$work" "$students"
start_server "$binary" "$work" "$port"
status=0
node "$here/serve_hostile.js" "$work/links.csv" "$port" "$SERVER_PID" || status=$?
echo "server: $(ps -o rss=,nlwp= -p "$SERVER_PID" | awk '{printf "%d MB resident, %d threads", $1/1024, $2}')"
stop_server
exit $status
