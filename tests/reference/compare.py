#!/usr/bin/env python3
"""Compare a shadestep binary against the independent Python reference.

Usage: python3 compare.py SHADESTEP_BINARY PROBLEM.json [extra flags...]
Runs `SHADESTEP_BINARY solve PROBLEM.json --format json [extra flags]` and
`shading_reference.py PROBLEM.json [extra flags]` (`scanline_reference.py` when the problem
uses what issue 9 adds: "points", or a point by "screen", "barycentric" or "centroid"; a
result may then be {point: I} per technique, compared entry by entry); every step id and result the
reference produces must appear in the binary's output with an equal value
(within 1e-9, relative or absolute), and where the binary says a step's "kind"
(number, vector or colour), the same kind.  Extra step ids in the binary are fine.
"""
import json
import math
import os
import subprocess
import sys

TOL = 1e-9
HERE = os.path.dirname(os.path.abspath(__file__))
REFERENCE = os.path.join(HERE, "shading_reference.py")
SCANLINE_REFERENCE = os.path.join(HERE, "scanline_reference.py")


def reference_for(problem):
    """shading_reference.py, or scanline_reference.py for a problem that uses issue 9."""
    try:
        with open(problem) as fh:
            spec = json.load(fh)
    except (OSError, ValueError):
        return REFERENCE                 # let the reference itself report the bad file
    point = spec.get("point") if isinstance(spec, dict) else None
    if isinstance(spec, dict) and ("points" in spec or (isinstance(point, dict) and any(
            k in point for k in ("screen", "barycentric", "centroid", "scanlines", "edge_names")))):
        return SCANLINE_REFERENCE
    return REFERENCE


def run_json(cmd):
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        sys.exit(f"command failed ({proc.returncode}): {' '.join(cmd)}\n{proc.stderr}")
    try:
        return json.loads(proc.stdout)
    except json.JSONDecodeError as err:
        sys.exit(f"not JSON from {' '.join(cmd)}: {err}")


def close(a, b):
    if isinstance(a, dict) or isinstance(b, dict):
        return (isinstance(a, dict) and isinstance(b, dict) and set(a) == set(b)
                and all(close(a[k], b[k]) for k in a))
    if isinstance(a, list) or isinstance(b, list):
        return (isinstance(a, list) and isinstance(b, list) and len(a) == len(b)
                and all(close(x, y) for x, y in zip(a, b)))
    if not isinstance(b, (int, float)) or isinstance(b, bool):
        return False
    return math.isclose(a, b, rel_tol=TOL, abs_tol=TOL)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    binary, problem, extra = sys.argv[1], sys.argv[2], sys.argv[3:]
    ref = run_json([sys.executable, reference_for(problem), problem] + extra)
    got = run_json([binary, "solve", problem, "--format", "json"] + extra)
    got_steps = {s["id"]: s.get("value") for s in got.get("steps", [])}
    got_kinds = {s["id"]: s["kind"] for s in got.get("steps", []) if "kind" in s}
    got_results = got.get("results", {})

    passed = failed = 0
    for key, want in ref.get("kinds", {}).items():   # checked once the binary says each step's kind
        if key in got_kinds and got_kinds[key] != want:
            print(f"MISMATCH kind {key}: reference {want}, binary {got_kinds[key]}")
            failed += 1
    checks = [("step", k, v, got_steps) for k, v in ref["steps"].items()]
    checks += [("result", k, v, got_results) for k, v in ref["results"].items()]
    for kind, key, want, table in checks:
        if key not in table:
            print(f"MISSING {kind} {key}: reference {want}")
            failed += 1
        elif not close(want, table[key]):
            print(f"MISMATCH {kind} {key}: reference {want}, binary {table[key]}")
            failed += 1
        else:
            passed += 1
    print(f"{passed} passed, {failed} failed")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
