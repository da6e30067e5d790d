#!/usr/bin/env bash
# Run one libFuzzer harness in process until it has executed a target number of inputs.
#
#   scripts/fuzz_campaign.sh reader|spec|csv TARGET_EXECUTIONS WORKDIR [CHUNK_SECONDS]
#
# In-process libFuzzer is 3-5x faster than fork mode here (fork mode reloads the corpus for
# every job), but it stops at the first crash, timeout, leak or OOM. So the campaign runs it
# in chunks: after every stop it keeps the artifact, adds the chunk's executions to the tally
# and starts again on the grown corpus. WORKDIR holds the corpus (new inputs land there; the
# checked-in corpus is read as seeds), one log per chunk, the artifacts and `total`.
# libFuzzer's timeout is wall-clock time: a niced fuzzer starved by a build is not a slow
# input (a -j2 build left one 10 s behind on a 0.5 s input). So the hard timeout is 60 s,
# any input slower than 1 s is saved as a slow-unit artifact without stopping the run, and
# the release build judges them: bench/bench_hostile WORKDIR/artifacts WORKDIR/corpus.
# SIGTERM or SIGINT stops the campaign after counting the running chunk.
# Needs the fuzz build: see docs/HOSTILE-INPUT.md §2.
set -euo pipefail

harness=${1:?harness: reader, spec or csv}
target=${2:?target number of executions}
work=${3:?work directory}
chunk=${4:-1800}
root=$(cd "$(dirname "$0")/.." && pwd)
binary="$root/build-fuzz/tests/fuzz/fuzz_$harness"
[[ -x $binary ]] || { echo "fuzz_campaign: $binary not built (docs/HOSTILE-INPUT.md §2)" >&2; exit 2; }

mkdir -p "$work/corpus" "$work/artifacts"
total=$(cat "$work/total" 2>/dev/null || echo 0)
run=$(find "$work" -maxdepth 1 -name 'run-*.log' | wc -l)
export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0"
# no allocation stacks: recording them into ASan's stack depot took half of the spec harness's
# time, more as the depot grew; replay an artifact without this for a report with stacks
export ASAN_OPTIONS="malloc_context_size=0:quarantine_size_mb=32"

stopping=0
fuzzer=
trap 'stopping=1; [[ -n $fuzzer ]] && kill -INT "$fuzzer" 2>/dev/null' TERM INT

while (( total < target && !stopping )); do
    run=$((run + 1))
    log="$work/run-$run.log"
    status=0
    nice -n 19 "$binary" -max_len=512 -timeout=60 -report_slow_units=1 -rss_limit_mb=4096 -max_total_time="$chunk" \
        -runs=$((target - total)) -print_final_stats=1 -artifact_prefix="$work/artifacts/run$run-" \
        "$work/corpus" "$root/tests/fuzz/corpus/$harness" >"$log" 2>&1 &
    fuzzer=$!
    # a trapped signal interrupts wait: wait again for the fuzzer's final stats
    wait "$fuzzer" || status=$?
    while kill -0 "$fuzzer" 2>/dev/null; do wait "$fuzzer" || status=$?; done
    fuzzer=
    # the final stats when libFuzzer printed them, else its last progress line (an undercount)
    executed=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    [[ -n $executed ]] || executed=$(grep -oE '^#[0-9]+' "$log" | tail -1 | tr -d '#')
    total=$((total + ${executed:-0}))
    echo "$total" >"$work/total"
    echo "$(date -u +%H:%M:%S) $harness run $run: ${executed:-0} executions, exit $status, total $total" \
        | tee -a "$work/campaign.log"
    if (( stopping )); then break; fi
    if (( status != 0 )) && ! compgen -G "$work/artifacts/run$run-*" >/dev/null; then
        echo "fuzz_campaign: run $run stopped (exit $status) without an artifact; see $log" >&2
        exit 1
    fi
done
