#!/usr/bin/env bash
# The verdict fuzzer's long campaign (issue 22, item 2; docs/VERDICT-FUZZ.md).
#   scripts/verdict_campaign.sh PAIRS [DIR]
# runs PAIRS fuzzed pairs in chunks of CHUNK (default 250,000) pairs, two shards (one
# process each, SHARDS overrides) taking alternate chunks. Chunk n uses seed BASE_SEED + n
# (default 1000 + n), its own keys (hamilton generate --seed) and writes DIR/chunk-NNNN/
# {summary.json,failures.jsonl,samples.json}. Resumable: a chunk whose summary.json exists
# is skipped, so the same command continues an interrupted campaign. At the end it writes
# DIR/summary.json (all chunks added up) and prints it. DIR defaults to out/verdict-campaign.
# HAMILTON_BINARY picks the binary (default build/hamilton; a copy is advised so a rebuild
# does not change it under the campaign). The fuzzer is copied to DIR at the first start.
# Exit 1 when any chunk found a failure.
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
pairs="${1:?usage: verdict_campaign.sh PAIRS [DIR]}"
dir="${2:-$root/out/verdict-campaign}"
chunk="${CHUNK:-250000}"
shards="${SHARDS:-2}"
base="${BASE_SEED:-1000}"
bin="${HAMILTON_BINARY:-$root/build/hamilton}"
py=/usr/bin/python3
mkdir -p "$dir"
# the campaign runs its own copy of the fuzzer, taken at its first start, so that editing
# bench/verdict_fuzz.py meanwhile changes no chunk (a resumed campaign keeps its copy)
[ -f "$dir/verdict_fuzz.py" ] || cp "$root/bench/verdict_fuzz.py" "$dir/verdict_fuzz.py"
fuzz="$dir/verdict_fuzz.py"
nchunks=$(( (pairs + chunk - 1) / chunk ))
echo "verdict campaign: $pairs pairs, $nchunks chunks of $chunk, $shards shards, binary $bin, into $dir"
start=$(date +%s)

shard() {
  local s="$1" n size
  for (( n = s; n < nchunks; n += shards )); do
    local cdir; cdir="$(printf '%s/chunk-%04d' "$dir" "$n")"
    [ -f "$cdir/summary.json" ] && continue
    size=$chunk
    (( (n + 1) * chunk > pairs )) && size=$(( pairs - n * chunk ))
    mkdir -p "$cdir"
    "$py" "$fuzz" --binary "$bin" --pairs "$size" --seed $(( base + n )) \
        --jobs 1 --check 40 --out "$cdir.tmp" --cache "$dir/keys" --quiet > "$cdir.log" 2>&1
    # the chunk counts only once complete: summary.json appears last, by rename
    if [ -f "$cdir.tmp/summary.json" ]; then
      rm -rf "$cdir" && mv "$cdir.tmp" "$cdir" && mv "$cdir.log" "$cdir/log.txt"
      echo "chunk $n (seed $(( base + n ))): $(grep -m1 '^pairs' "$cdir/log.txt"); $(grep -m1 'FALSE ACCEPTS' "$cdir/log.txt")"
    else
      echo "chunk $n failed to finish; see $cdir.log" >&2
    fi
  done
}

pids=()
for (( s = 0; s < shards; s++ )); do shard "$s" & pids+=($!); done
trap 'kill "${pids[@]}" 2>/dev/null' INT TERM
for p in "${pids[@]}"; do wait "$p"; done
end=$(date +%s)
"$py" "$fuzz" --aggregate "$dir" > "$dir/summary.json"
cat "$dir/summary.json" | "$py" -c '
import json, sys
s = json.load(sys.stdin)
print("campaign: %d chunks, %d pairs; false accepts %d, exact false rejects %d, check false accepts %d, undecided %d, errors %d, rejected within tolerance %d (under 3 figures %d)" % (
    s.get("chunks", 0), s.get("pairs", 0), s.get("false_accepts", 0), s.get("exact_false_rejects", 0),
    s.get("check", {}).get("false_accepts", 0),
    s.get("undecided", 0), s.get("errors", 0), s.get("rejected_within_tolerance", 0),
    s.get("rejected_within_tolerance_few_figures", 0)))'
echo "wall time this run: $(( end - start )) s"
cat "$dir"/chunk-*/failures.jsonl 2>/dev/null > "$dir/failures.jsonl"
[ -s "$dir/failures.jsonl" ] && { echo "failures: $dir/failures.jsonl" >&2; exit 1; }
exit 0
