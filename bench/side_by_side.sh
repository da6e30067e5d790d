#!/usr/bin/env bash
# hamilton and the baselines (SymPy, Maxima) side by side, in one run, on the same corpus and
# machine; prints the ratios. Needs no network beyond Debian's packages (python3-sympy, maxima).
#   bench/side_by_side.sh [--quick]      (--quick: 300 corpus cases for the slow baselines)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
shared=${HAMILTON_SHARED_BENCH:-$root/../shared/bench}
limit=0
[ "${1:-}" = "--quick" ] && limit=300

scripts/setup.sh
for p in python3-sympy maxima maxima-share hyperfine; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="${missing:-} $p"
done
if [ -n "${missing:-}" ]; then
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo=sudo
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends $missing
fi
cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release -DHAMILTON_BENCH=ON -DHAMILTON_TESTS=OFF >/dev/null
cmake --build build-bench -j2 --target hamilton bench_corpus bench_micro bench_solve >/dev/null

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$shared"/*.py "$shared"/*.mac "$shared"/corpus.jsonl "$work"/
cd "$work"

# hamilton is timed three times (before, between and after the baselines) and the median of
# the three runs is used: one run of a few seconds is at the mercy of a noisy machine's
# moment, while each baseline run lasts minutes
hamilton_pass() {
  echo "== hamilton, in process (per check, 5 passes over the corpus), run $1"
  "$root"/build-bench/bench/bench_corpus corpus.jsonl 5 --json | tee "hamilton$1.json"
}
hamilton_pass 1
echo "== hamilton compare, whole process (corpus repeated 20 times, start-up amortised)"
for _ in $(seq 20); do cat corpus.jsonl; done > corpus20.jsonl
hyperfine -w 1 -r 5 --export-json hamilton_process.json "$root/build-bench/hamilton compare corpus20.jsonl" >/dev/null
python3 -c "import json;t=json.load(open('hamilton_process.json'))['results'][0];print('   %.3f s median for %d checks: %.1f us per check' % (t['median'], 40000, t['median']/40000*1e6))"

lim=""; [ "$limit" -gt 0 ] && lim="--limit $limit"
echo "== SymPy simplify";         /usr/bin/python3 bench_sympy.py --method simplify --tag sbs $lim >/dev/null
echo "== SymPy equals";           /usr/bin/python3 bench_sympy.py --method equals --tag sbs $lim >/dev/null
hamilton_pass 2
echo "== Maxima persistent";      /usr/bin/python3 bench_maxima.py --method ratsimp --tag sbs $lim >/dev/null
echo "== Maxima STACK-like";      /usr/bin/python3 bench_maxima.py --method stackae --tag sbs $lim >/dev/null
echo "== SymPy, solve rotation exercises"; /usr/bin/python3 bench_gen_sympy.py --n 200 --tag sbs >/dev/null

hamilton_pass 3
echo "== hamilton, solve the same rotation exercises"
"$root"/build-bench/bench/bench_solve results/gen_sympy_sbs.json 3 --json | tee solve.json

/usr/bin/python3 - <<'PY'
import json, glob
runs = [json.load(open("hamilton%d.json" % k)) for k in (1, 2, 3)]
h = {m: sorted(r[m] for r in runs)[1] for m in ("median_us", "mean_us")}
h["accuracy"] = min(r["accuracy"] for r in runs)
print()
print("hamilton, three runs: median %s us, mean %s us (the middle value of each is used)" %
      (" / ".join("%.2f" % r["median_us"] for r in runs), " / ".join("%.2f" % r["mean_us"] for r in runs)))
print()
print("| tool | median per check | mean | accuracy | median ratio | mean ratio |")
print("|---|---|---|---|---|---|")
print("| hamilton (in process) | %.1f us | %.1f us | %.2f%% | 1 | 1 |" % (h["median_us"], h["mean_us"], 100 * h["accuracy"]))
for name, pat in [("SymPy simplify", "results/sympy_simplify_sbs.json"), ("SymPy equals", "results/sympy_equals_sbs.json"),
                  ("Maxima persistent ratsimp", "results/maxima_persistent_ratsimp_sbs.json"),
                  ("Maxima persistent STACK-like", "results/maxima_persistent_stackae_sbs.json")]:
    for p in glob.glob(pat):
        s = json.load(open(p))["summary"]
        t = s["time"]
        print("| %s | %.2f ms | %.2f ms | %.2f%% | %.0fx | %.0fx |" % (name, t["median_us"] / 1e3, t["mean_us"] / 1e3,
              100 * s["accuracy"], t["median_us"] / h["median_us"], t["mean_us"] / h["mean_us"]))
g = json.load(open("results/gen_sympy_sbs.json"))["summary"]
hs = json.load(open("solve.json"))
print()
print("Solve the same %d rotation.point exercises with every step (SymPy's draw):" % hs["n"])
print("| | median | mean | median ratio | mean ratio |")
print("|---|---|---|---|---|")
print("| hamilton | %.0f us | %.0f us | 1 | 1 |" % (hs["median_us"], hs["mean_us"]))
print("| SymPy | %.1f ms | %.1f ms | %.0fx | %.0fx |" % (g["time"]["median_us"] / 1e3, g["time"]["mean_us"] / 1e3,
      g["time"]["median_us"] / hs["median_us"], g["time"]["mean_us"] / hs["mean_us"]))
print("By angle (median us, hamilton / SymPy):", ", ".join("%s deg %.0f / %.0f" % (d, hs["median_us_by_angle"][d], g["median_us_by_angle"][d])
      for d in sorted(hs["median_us_by_angle"], key=int) if d in g["median_us_by_angle"]))
PY
