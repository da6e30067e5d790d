#!/usr/bin/env python3
"""A class's submissions CSV for a key: every student answers every question of their variant,
about 70% right (the key's own text), the rest a wrong or unreadable answer.

    bench/make_class.py KEY.json STUDENTS [--answers N] > submissions.csv
--answers caps the answers per student (default: every question of the variant)."""
import argparse
import csv
import json
import random
import sys

ap = argparse.ArgumentParser()
ap.add_argument("key")
ap.add_argument("students", type=int)
ap.add_argument("--answers", type=int, default=0)
ap.add_argument("--seed", type=int, default=1)
a = ap.parse_args()
key = json.load(open(a.key))
rng = random.Random(a.seed)
out = csv.writer(sys.stdout, lineterminator="\n")
out.writerow(["student", "variant", "question", "answer"])
variants = key["variants"]
for s in range(a.students):
    v = variants[s % len(variants)]
    ids = []
    for q in v["questions"]:
        if "parts" in q:
            ids += [(q["id"] + "." + p, ans) for p, ans in q["parts"].items()]
        else:
            ids.append((q["id"], q["answer"]))
    if a.answers:
        ids = ids[: a.answers]
    for qid, ans in ids:
        r = rng.random()
        if r < 0.7:
            text = ans["text"]
        elif r < 0.9:
            text = "1 + 2i - k" if ans["kind"] in ("quaternion", "complex") else "(1, 2, 3)" if ans["kind"] == "point" else "7"
        else:
            text = "2 + (3"
        out.writerow(["s%04d" % s, v["variant"], qid, text])
