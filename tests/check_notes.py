#!/usr/bin/env python3
"""End to end: mark the notes' own numbers for Rogers' example (tests/answers/notes-rogers.json,
read off shared/seeds/shading-notes.txt) and check each verdict against a hand analysis.

Usage: check_notes.py SHADESTEP PROBLEM ANSWERS
"""
import json
import subprocess
import sys

# Worked by hand from the notes' numbers (key values from the reference):
EXPECTED = {
    "given.Vhat": "incorrect",         # the notes write 0.78 for the k component of V/|V| = 0.58
    "flat.N_P": "correct",
    "flat.NdotL_P": "correct",
    "flat.R_P": "correct",             # 2 x 0.91 x (-0.21) = -0.38: within rounding of the key's -0.374
    "flat.RdotV_P": "correct",
    "flat.I_P": "correct",             # 0.15 + 10 (0.15 x 0.91 + 0.8 x 0.55^2) = 3.935: what rounding every
                                       # step to 2 places reaches (3.94), though the exact value is 3.86
    "gouraud.N_A": "correct",
    "gouraud.N_B": "correct",
    "gouraud.N_C": "correct",
    "gouraud.I_A": "correct",          # 4.25 against 4.204: the issue's own requirement
    "gouraud.I_B": "incorrect",        # 0.15 + 10 (0.15 + 0.30): the key's terms are 0.1452 and 0.2949, so 0.29,
                                       # and 0.30 only from R.V first rounded to 0.61: a slip; the key is 4.55
    "gouraud.I_C": "correct",          # 0.15 + 10 (0.14 + 0.29) = 4.45: the key's terms 0.1441 and 0.2887 each
                                       # rounded to 2 places inside the formula (issue 18); the key is 4.478
    "gouraud.I_Q": "follow-through",   # 0.4 x 4.25 + 0.6 x 4.65 = 4.49: from their own I_B; rounding every step
                                       # to 2 places reaches only 4.41 to 4.48
    "gouraud.I_R": "follow-through",   # 0.7 x 4.65 + 0.3 x 4.45 = 4.59
    "gouraud.I_P": "follow-through",   # 0.5 x 4.49 + 0.5 x 4.59 = 4.54
    "phong.N_Q": "correct",
    "phong.N_R": "correct",
    "phong.N_P": "correct",
    "phong.NdotL_P": "incorrect",      # 0.97 is their N_P's z used as it is: the key's unit normal gives 0.9614,
                                       # and from their N_P renormalised, 0.97/1.009 = 0.96 (named: no-renormalize)
    "phong.R_P": "follow-through",     # z = 0.87: from their N.L = 0.97 (incorrect) and their N_P made unit,
                                       # 2 x 0.97 x 0.9615 - 1 = 0.8653, which rounds to 0.87 (issue 28: and their
                                       # 0.97 stands for anything in [0.965, 0.975])
    "phong.I_P": "incorrect",          # the notes' 4.65; from their R_P and N.L it would be 4.60, the key is 4.49
}


def main():
    binary, problem, answers = sys.argv[1:4]
    run = subprocess.run([binary, "check", problem, answers, "--format", "json"], capture_output=True, text=True)
    failures = []
    if run.returncode != 1:
        failures.append(f"exit status {run.returncode}, expected 1 (some answers wrong): {run.stderr}")
    report = json.loads(run.stdout)
    got = {v["id"]: v["status"] for v in report["verdicts"]}
    for step, status in EXPECTED.items():
        if got.get(step) != status:
            failures.append(f"{step}: {got.get(step)}, expected {status}")
    if (report["score"], report["max"]) != (2, 3):
        failures.append(f"score {report['score']} of {report['max']}, expected 2 of 3")
    for f in failures:
        print("FAIL", f)
    print(f"{len(EXPECTED) - len(failures)} verdicts as expected, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
