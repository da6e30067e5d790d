#!/bin/sh
# Teacher-written expression exercises, judged from outside: every spec in specs/ is generated
# with the real binary and every key.json is re-solved by cas_check.py, an independent sympy
# judge that shares no code with the C++. Then the judge is shown able to fail: corrupted copies
# of a key (a numerator bumped, a sign flipped, a polar angle turned by pi, every expression
# question removed) must each be rejected. Exit nonzero on any generate error, any mismatch, or
# a mutant that passes.
# HAMILTON_BINARY and PYTHON override the defaults; python needs sympy (never skipped).
set -u
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
bin="${HAMILTON_BINARY:-$root/build/hamilton}"
py="${PYTHON:-python3}"
check="$here/cas_check.py"

command -v "$py" >/dev/null 2>&1 || { echo "expression: no $py" >&2; exit 1; }
"$py" -c 'import sympy' 2>/dev/null || { echo "expression: $py has no sympy (apt-get install python3-sympy)" >&2; exit 1; }
[ -x "$bin" ] || { echo "expression: no hamilton binary at $bin" >&2; exit 1; }

out="$(mktemp -d "${TMPDIR:-/tmp}/expression-check.XXXXXX")"
trap 'rm -rf "$out"' EXIT INT TERM

status=0
"$py" "$check" --selftest || status=1

# 1. every spec generates cleanly, and every key agrees with the judge
keys=""
nspecs=0
for spec in "$here"/specs/*.yaml; do
  name="$(basename "$spec" .yaml)"
  nspecs=$((nspecs + 1))
  if "$bin" generate "$spec" --out "$out/$name" >"$out/$name.log" 2>&1; then
    keys="$keys $out/$name/key.json"
  else
    echo "expression: GENERATE ERROR for specs/$name.yaml: $(cat "$out/$name.log")" >&2
    status=1
  fi
done
[ "$nspecs" -gt 0 ] || { echo "expression: no specs in $here/specs" >&2; status=1; }
if [ -n "$keys" ]; then
  # shellcheck disable=SC2086  # $keys is a list of paths without spaces (mktemp)
  "$py" "$check" $keys || status=1
fi

# 2. draws vary per variant (complex numbers and angles of the powers sheet, over 12 variants;
#    an integer draw is the same in every variant by design, docs/EXERCISES.md)
if "$bin" generate "$here/specs/06-powers.yaml" --variants 12 --out "$out/variety" >"$out/variety.log" 2>&1; then
  "$py" "$check" "$out/variety/key.json" >"$out/variety.txt" || status=1
  if grep '^DRAW' "$out/variety.txt" >&2; then
    echo "expression: a drawn parameter is the same in every variant (\"each variant draws its own random parameters\")" >&2
    status=1
  fi
else
  echo "expression: GENERATE ERROR for specs/06-powers.yaml --variants 12: $(cat "$out/variety.log")" >&2
  status=1
fi

# 3. the judge can fail: mutants of one key must be rejected
src="$out/01-quaternion-products/key.json"
polar_src="$out/05-polar/key.json"
if [ -f "$src" ] && [ -f "$polar_src" ]; then
  "$py" - "$src" "$polar_src" "$out" <<'EOF' || status=1
import json, re, sys
src, polar_src, out = sys.argv[1:4]

def first(key, pred):
    for v in key["variants"]:
        for q in v["questions"]:
            if not q.get("family", "").startswith("expression:"):
                continue
            answers = [q["answer"]] if "answer" in q else list(q.get("parts", {}).values())
            for a in answers:
                for i, c in enumerate(a["components"]):
                    if pred(a, i, c):
                        return q, a, i
    raise SystemExit("expression: no component to mutate in %s" % src)

def bump_numerator(a, i, c):  # "13" -> "14", "-1/30" -> "0/30"... any leading integer + 1
    m = re.match(r"^(-?)(\d+)(.*)$", c)
    return a["kind"] == "quaternion" and m is not None and c != "0"

def mutants():
    key = json.load(open(src))
    q, a, i = first(key, bump_numerator)
    m = re.match(r"^(-?)(\d+)(.*)$", a["components"][i])
    n = int(m.group(2)) * (-1 if m.group(1) else 1) + 1
    old = a["components"][i]
    a["components"][i] = "%d%s" % (n, m.group(3))
    yield "numerator %s -> %s in %s" % (old, a["components"][i], q["id"]), key

    key = json.load(open(src))
    q, a, i = first(key, lambda a, i, c: c != "0" and a["kind"] == "quaternion" and i == 3)
    old = a["components"][i]
    a["components"][i] = "-(%s)" % old
    yield "sign of %s flipped in %s" % (old, q["id"]), key

    key = json.load(open(polar_src))
    q, a, i = first(key, lambda a, i, c: a["kind"] == "polar" and i == 1)
    old = a["components"][i]
    a["components"][i] = "%s - pi" % old if "pi" in old else "%s + pi" % old
    yield "polar angle %s turned by pi in %s" % (old, q["id"]), key

    key = json.load(open(src))
    for v in key["variants"]:
        for q in v["questions"]:
            q["family"] = "quaternion.product"
    yield "no expression questions at all", key

for n, (what, key) in enumerate(mutants()):
    path = "%s/mutant-%d.json" % (out, n)
    json.dump(key, open(path, "w"))
    print("expression: mutant-%d: %s" % (n, what))
EOF
  nmut=0
  for m in "$out"/mutant-*.json; do
    [ -f "$m" ] || continue
    nmut=$((nmut + 1))
    if "$py" "$check" "$m" >"$m.txt" 2>&1; then
      echo "expression: MUTANT PASSED (the judge cannot fail): $m" >&2
      cat "$m.txt" >&2
      status=1
    else
      echo "expression: mutant $(basename "$m") rejected, as it must be: $(grep -m1 -E 'MISMATCH|no expression' "$m.txt" | cut -c1-200)"
    fi
  done
  [ "$nmut" -eq 4 ] || { echo "expression: expected 4 mutants, made $nmut" >&2; status=1; }
else
  echo "expression: no keys to mutate" >&2
  status=1
fi


[ "$status" -eq 0 ] && echo "expression: OK ($nspecs specs)" || echo "expression: FAILED" >&2
exit "$status"
