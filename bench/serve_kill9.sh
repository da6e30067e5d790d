#!/bin/bash
# kill -9 under load (a benchmark, not a test): STUDENTS students post ANSWERS answers each,
# all at once; the server is SIGKILLed once KILL_AFTER answers are acknowledged, restarted,
# and every acknowledged answer must be in the database (checked through the restarted
# server's own /api/attempts as the teacher, and PRAGMA integrity_check after it stops).
#   bench/serve_kill9.sh [BINARY=build/hamilton] [STUDENTS=300] [ANSWERS=20] [KILL_AFTER=3000]
# Exit 0 when nothing acknowledged is missing, 1 otherwise.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/serve_course.sh"
binary=${1:-build/hamilton}; students=${2:-300}; answers=${3:-20}; kill_after=${4:-3000}
bench_start kill9 "$binary" 18432
make_course "$work" "$students"
start_server "$binary" "$work" "$port"
node "$here/serve_load.js" "$work/links.csv" "$answers" --acks "$work/acks.tsv" --kill-pid "$SERVER_PID" --kill-after "$kill_after" || echo "serve_load.js: exit $?"
wait "$SERVER_PID" 2>/dev/null || true
teacher=$(sed -n 's/.*teacher link[^:]*: //p' "$work/server.log" | head -1)
start_server "$binary" "$work" "$port"
status=0
node "$here/serve_verify.js" "$teacher" "$work/acks.tsv" || status=$?
stop_server
echo "integrity_check: $(sqlite3 "$work/course.db" 'PRAGMA integrity_check')"
exit $status
