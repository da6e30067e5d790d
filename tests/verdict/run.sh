#!/bin/sh
# ctest entry point `verdict_fuzz` (issue 22, item 2): the judge's self-test, the stored regressions, then
# 100,000 fuzzed (exercise, answer) pairs through `hamilton compare` and a sample through
# `hamilton check`, each judged by bench/verdict_fuzz.py's own mpmath judge. Fails on any
# false accept or false reject of an exactly equal answer; fails (never skips) when
# python3-mpmath or the binary is missing. PAIRS, SEED and JOBS override the defaults.
set -u
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
bin="${HAMILTON_BINARY:-$root/build/hamilton}"
py=/usr/bin/python3
pairs="${PAIRS:-100000}"
seed="${SEED:-20261224}"
jobs="${JOBS:-2}"

[ -x "$py" ] || { echo "verdict_fuzz: $py is missing" >&2; exit 1; }
"$py" -c 'import mpmath' 2>/dev/null || { echo "verdict_fuzz: python3-mpmath is not installed (scripts/setup.sh installs it)" >&2; exit 1; }
[ -x "$bin" ] || { echo "verdict_fuzz: no hamilton binary at $bin" >&2; exit 1; }

out="$(mktemp -d "${TMPDIR:-/tmp}/verdict-fuzz.XXXXXX")"
trap 'rm -rf "$out"' EXIT INT TERM

status=0
"$py" "$root/bench/verdict_fuzz.py" --selftest || status=1
"$py" "$root/bench/verdict_fuzz.py" --binary "$bin" --regressions "$here/regressions.jsonl" || status=1
"$py" "$root/bench/verdict_fuzz.py" --binary "$bin" --pairs "$pairs" --seed "$seed" --jobs "$jobs" \
    --check 60 --out "$out" || status=1
if [ "$status" -ne 0 ] && [ -s "$out/failures.jsonl" ]; then
  echo "verdict_fuzz: failures (compare input lines, with the judge's reasons):" >&2
  head -n 50 "$out/failures.jsonl" >&2
fi
exit "$status"
