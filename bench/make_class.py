#!/usr/bin/env python3
"""Writes N varied submissions for one problem into a folder, deterministically: a class.

Usage: bench/make_class.py PROBLEM DIR N [SEED]

The values come from the independent Python reference (tests/reference/), never from
shadestep. Each student, at random:
  - right: every step from a calculator, rounded to the problem's K places (some keep K + 2);
  - rounded by hand: the derivation worked with every step rounded to K and carried on;
  - a named mistake: the derivation worked with one of the reference's mistakes (some by hand);
  - an error carried forward: one step slipped (off by a few tenths, a sign, a factor), and
    every later step worked correctly from the slip;
  - a slip in one step alone, the rest right.
Most hand in every step; some only a subset, some only the final answers (by the aliases
"flat", "gouraud", "phong", "lighting", or by their ids, gouraud.I_G, when the problem has
several points), a few an id with a typo. One in 500 files is broken
(a vector given as a number), which the gradebook reports as not marked.
"""
import json
import os
import random
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "reference"))
import scanline_reference  # noqa: E402
import shading_reference  # noqa: E402

# A slip made on purpose inside the reference: (step id, how the value goes wrong). The
# reference carries the value a step returns into every later step, so the error is
# carried forward exactly as a student who slips once and then works correctly carries it.
SLIP = None
_step = shading_reference.Solver.step


def _slipping_step(self, sid, value, computed=True):
    value = _step(self, sid, value, computed)
    if SLIP and SLIP[0] == sid:
        value = SLIP[1](value)
        self.steps[sid] = value
    return value


shading_reference.Solver.step = _slipping_step


def solve(spec, **kw):
    global SLIP
    SLIP = kw.pop("slip", None)
    try:
        return scanline_reference.solve_problem(spec, **kw)
    finally:
        SLIP = None


def rounded(x, places):
    return [round(v, places) + 0.0 for v in x] if isinstance(x, list) else round(x, places) + 0.0


def slips(r):
    """Ways a number goes wrong: a few tenths off, the sign, a factor, a digit dropped.

    The slip is drawn once per value: with several points the reference works a shared step
    (gouraud.I_A) again for each point, and the student's one slip there is the same each time."""
    def each(f):
        return lambda v: [f(x) for x in v] if isinstance(v, list) else f(v)
    slip = r.choice([each(lambda x: x + r.choice([-0.3, 0.2, 0.5])), each(lambda x: -x),
                     each(lambda x: 1.25 * x), each(lambda x: x / 10)])
    drawn = {}

    def once(v):
        if repr(v) not in drawn:
            drawn[repr(v)] = slip(v)
        return drawn[repr(v)]
    return once


def final_answers(spec, key):
    """What a student hands in for the final answers, each with the step id it stands for.

    One point: the bare aliases ("gouraud" for gouraud.I_P). Several ("points"): the aliases
    name no point, so the final answers are handed in by their ids (gouraud.I_G, gouraud.I_P)."""
    if "point" in spec:
        return {t: t + ".I_" + spec["point"]["name"] for t in key["results"]}
    return {f"{t}.I_{p}": f"{t}.I_{p}" for t, by_point in key["results"].items() for p in by_point}


def main():
    if len(sys.argv) not in (4, 5):
        sys.exit(__doc__)
    problem, folder, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
    r = random.Random(int(sys.argv[4]) if len(sys.argv) == 5 else 10)
    spec = json.load(open(problem))
    K = spec.get("precision", {}).get("decimals", 2)
    key = solve(spec)
    ids = list(key["steps"])
    finals = final_answers(spec, key)
    by_hand = solve(spec, carry="displayed", decimals=K)
    mistaken = {}
    for m in shading_reference.MISTAKES:
        try:
            worked = solve(spec, mistake=m)
        except shading_reference.BadInput:
            continue
        if any(worked["steps"].get(i) != key["steps"][i] for i in ids):
            mistaken[m] = worked
    os.makedirs(folder, exist_ok=True)
    for i in range(n):
        kind = r.choices(["right", "hand", "mistake", "carried", "slip"], [25, 15, 30, 20, 10])[0]
        places = K + 2 if kind == "right" and r.random() < 0.3 else K
        steps = key["steps"]
        if kind == "hand":
            steps = by_hand["steps"]
        elif kind == "mistake" and mistaken:
            m = r.choice(sorted(mistaken))
            steps = solve(spec, mistake=m, carry="displayed", decimals=K)["steps"] if r.random() < 0.3 else mistaken[m]["steps"]
        elif kind in ("carried", "slip"):
            at = r.choice(ids)
            if kind == "carried":
                try:
                    steps = solve(spec, slip=(at, slips(r)))["steps"]
                except (shading_reference.BadInput, ArithmeticError, ValueError):  # a slip no one can carry on from
                    pass
            else:
                steps = dict(steps)
                steps[at] = slips(r)(steps[at])
        answers = {sid: rounded(steps[sid], places) for sid in ids if sid in steps}
        shape = r.random()
        if shape < 0.15:  # only the final answers, by their aliases
            answers = {t: answers[f] for t, f in finals.items() if f in answers}
        elif shape < 0.35:  # a subset of the steps, the finals among them
            answers = {sid: v for sid, v in answers.items() if r.random() < 0.5 or sid in finals.values()}
        if r.random() < 0.03:  # an id with a typo
            answers[r.choice(ids).replace(".", ".x", 1)] = 1.0
        if r.random() < 0.002:  # a broken file: a vector step given one number
            vector = [sid for sid in answers if isinstance(answers[sid], list)]
            if vector:
                answers[vector[0]] = 1.0
        json.dump({"student": f"s{i:05d}", "answers": answers}, open(os.path.join(folder, f"s{i:05d}.json"), "w"))


if __name__ == "__main__":
    main()
