#!/usr/bin/env python3
"""A lecturer's generated class for a problem, marked: bench/make_class.py writes N varied
submissions and one `shadestep check --gradebook` marks them all.

Checks that the script runs on the problem (one `point` or several `points`), that it writes N
answer files, and that the gradebook has a row for each: the final answers (flat.I_G, …) of
every row marked, never "missing" (with several points the bare aliases name no point, so a
final-answers-only submission must hand them in by id), and no row an error but a file the
script breaks on purpose (a vector step given one number). The class holds each kind of
student: some with every final correct, some marked incorrect, some follow-through.

Usage: make_class_check.py SHADESTEP SOURCE_DIR PROBLEM N
"""
import csv
import json
import os
import re
import subprocess
import sys
import tempfile


def main():
    shadestep, source, problem, n = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
    spec = json.load(open(problem))
    points = [spec["point"]] if "point" in spec else spec["points"]
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        folder, grades = os.path.join(tmp, "class"), os.path.join(tmp, "grades.csv")
        made = subprocess.run([sys.executable, os.path.join(source, "bench", "make_class.py"), problem, folder, str(n)],
                              capture_output=True, text=True)
        if made.returncode != 0:
            sys.exit(f"make_class.py failed ({made.returncode}): {made.stderr.strip()}")
        files = sorted(os.listdir(folder))
        if files != [f"s{i:05d}.json" for i in range(n)]:
            failures.append(f"expected {n} files s00000.json…, got {len(files)}")
        broken = set()
        for name in files:
            answers = json.load(open(os.path.join(folder, name)))["answers"]
            if len(points) > 1:
                bare = [a for a in ("flat", "gouraud", "phong", "lighting") if a in answers]
                if bare:
                    failures.append(f"{name}: bare aliases {bare} in a problem of several points")
            if any(v == 1.0 and not re.search(r"\.x", sid) for sid, v in answers.items()):
                broken.add(name)  # a candidate for the broken file; the error message confirms it
        marked = subprocess.run([shadestep, "check", problem, folder, "--gradebook", grades],
                                capture_output=True, text=True)
        if marked.returncode not in (0, 1):
            sys.exit(f"check --gradebook exited {marked.returncode}: {marked.stderr.strip()}")
        rows = list(csv.DictReader(open(grades, encoding="utf-8")))
    if len(rows) != n:
        failures.append(f"the gradebook has {len(rows)} rows, not {n}")
    sys.path.insert(0, os.path.join(source, "tests", "reference"))
    import scanline_reference  # the independent reference names the techniques the problem asks for
    techniques = scanline_reference.solve_problem(spec)["results"]
    finals = [f"{t}.I_{p['name']}" for t in techniques for p in points]
    if rows and [c for c in rows[0] if c in finals] != finals:
        failures.append(f"the gradebook's columns {list(rows[0])} do not include the finals {finals}")
    verdicts = set()
    full = 0
    for row in rows:
        name = os.path.basename(row["file"])
        if row["error"]:
            if name not in broken or not re.search(r": expected 3 numbers, got 1(\.0)?$", row["error"]):
                failures.append(f"{name}: an error on a file not broken on purpose: {row['error']}")
            continue
        cells = [row.get(f, "") for f in finals]
        if "missing" in cells or "" in cells:
            failures.append(f"{name}: a final answer not marked: {dict(zip(finals, cells))}")
        verdicts.update(cells)
        full += row["score"] == row["max"]
    for kind in ("correct", "incorrect", "follow-through"):
        if kind not in verdicts:
            failures.append(f'no final marked "{kind}" in a class of {n}')
    if not full:
        failures.append("no student with full marks")
    for f in failures:
        print(f)
    print(f"{len(rows)} submissions marked, {full} with full marks" if not failures else f"{len(failures)} failures")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
