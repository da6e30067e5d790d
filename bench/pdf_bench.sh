#!/bin/bash
# The wall time of `generate --pdf` against one plain pdflatex pass per file (a benchmark,
# not a test; docs/PERFORMANCE.md):
#   bench/pdf_bench.sh [BINARY=build/hamilton] [VARIANTS=10] [RUNS=3] [BASELINE=] [SPEC=examples/sheet.yaml]
# Each run, in the same minutes:
#   reference  one plain pdflatex pass over each of the 2 x VARIANTS .tex files (sheets and
#              solutions), one after the other; the sum of their wall times / cores
#   new        BINARY generate SPEC --variants VARIANTS --pdf into a fresh folder
#   again      the same into the folder of `new` (its build folder holds the last .aux files)
#   old        BASELINE generate … --pdf (e.g. a build of main), when BASELINE is given
# and prints each wall time, its ratio to the reference, the CPU seconds of the children
# and the load average.
set -euo pipefail
binary=${1:-build/hamilton}; variants=${2:-10}; runs=${3:-3}; baseline=${4:-}
spec=${5:-$(dirname "$0")/../examples/sheet.yaml}
cores=$(nproc)
work=$(mktemp -d "${TMPDIR:-/tmp}/hamilton-pdf-bench.XXXXXX")
trap 'rm -rf "$work"' EXIT

# seconds of wall time, then user+system CPU of the command and its children
timed() {
    /usr/bin/time -f "%e %U %S" -o "$work/time" "$@" > /dev/null 2> "$work/stderr" || { cat "$work/stderr" >&2; exit 1; }
    awk '{ printf "%.2f %.2f\n", $1, $2 + $3 }' "$work/time"
}
load() { cut -d' ' -f1 /proc/loadavg; }

for run in $(seq "$runs"); do
    rm -rf "$work/tex" "$work/new" "$work/old"
    "$binary" generate "$spec" --variants "$variants" --out "$work/tex" > /dev/null
    sum=0; cpu=0
    for f in "$work"/tex/sheet-*.tex "$work"/tex/solutions-*.tex; do
        read -r w c < <(cd "$work/tex" && timed pdflatex -interaction=nonstopmode -halt-on-error -no-shell-escape "$(basename "$f")")
        sum=$(echo "$sum + $w" | bc); cpu=$(echo "$cpu + $c" | bc)
    done
    reference=$(echo "scale=3; $sum / $cores" | bc)
    echo "run $run: reference $(printf %.2f "$reference") s (one plain pass over 2 x $variants files: $sum s, CPU $cpu s, / $cores cores), load $(load)"
    read -r w c < <(timed "$binary" generate "$spec" --variants "$variants" --out "$work/new" --pdf)
    echo "  new   $w s  ratio $(echo "scale=2; $w / $reference" | bc)  CPU $c s  load $(load)"
    read -r w c < <(timed "$binary" generate "$spec" --variants "$variants" --out "$work/new" --pdf)
    echo "  again $w s  ratio $(echo "scale=2; $w / $reference" | bc)  CPU $c s  load $(load)"
    if [ -n "$baseline" ]; then
        read -r w c < <(timed "$baseline" generate "$spec" --variants "$variants" --out "$work/old" --pdf)
        echo "  old   $w s  ratio $(echo "scale=2; $w / $reference" | bc)  CPU $c s  load $(load)"
    fi
done
