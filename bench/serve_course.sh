# Sourced by bench/serve_bench.sh and bench/serve_kill9.sh: a course of $STUDENTS students
# in practice mode (unlimited attempts) with one quaternion product, and a server for it.
#   make_course DIR STUDENTS; start_server BINARY DIR PORT (sets SERVER_PID); wait_ready DIR PORT

make_course() {
    local dir=$1 students=$2
    mkdir -p "$dir"
    cat > "$dir/spec.yaml" <<'YAML'
title: Load test
seed: 7
exercises:
  - id: q1
    family: quaternion.product
    params: {p: "2+3i+k", q: "4+2i+3j"}
serve: {mode: practice}
YAML
    { printf 'student,name\n'; for i in $(seq 1 "$students"); do printf 's%d,Student %d\n' "$i" "$i"; done; } > "$dir/roster.csv"
}

start_server() {
    local binary=$1 dir=$2 port=$3
    "$binary" serve "$dir/spec.yaml" --roster "$dir/roster.csv" --db "$dir/course.db" \
        --listen "127.0.0.1:$port" --links "$dir/links.csv" 2>>"$dir/server.log" &
    SERVER_PID=$!
    wait_ready "$dir" "$port"
}

# up to 30 s for the port to answer
wait_ready() {
    local dir=$1 port=$2
    for _ in $(seq 300); do
        if curl -s -o /dev/null "http://127.0.0.1:$port/favicon.ico"; then return 0; fi
        sleep 0.1
    done
    echo "the server did not come up; see $dir/server.log" >&2
    return 1
}

stop_server() {
    kill -TERM "$SERVER_PID" 2>/dev/null
    wait "$SERVER_PID" 2>/dev/null
}

# user + system CPU seconds a process has used so far
cpu_seconds() {
    awk -v hz="$(getconf CLK_TCK)" '{ printf "%.2f", ($14 + $15) / hz }' "/proc/$1/stat"
}

# the common start of each script: a scratch folder (removed on exit, with the server
# killed if still running) in $work, the port in $port ($PORT, else the script's own), and
# the machine's load printed
bench_start() {
    local name=$1 binary=$2
    port=${PORT:-$3}
    work=$(mktemp -d "/tmp/hamilton-serve-$name.XXXXXX")
    trap 'kill -9 ${SERVER_PID:-} 2>/dev/null || true; rm -rf "$work"' EXIT
    echo "$binary; load: $(cut -d' ' -f1-3 /proc/loadavg)"
}
