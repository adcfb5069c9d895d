#!/usr/bin/env python3
"""Every problem under every mistake, in one process.

Usage: python3 mistakes_batch.py MISTAKE[,MISTAKE...] PROBLEM.json...
Prints {PROBLEM: {MISTAKE: {"steps": {id: value}, "results": {technique: I}}}} as JSON,
each entry exactly what `shading_reference.py PROBLEM --mistake MISTAKE` prints.  The
mistakes test of the C++ suite reads it: one interpreter instead of one per problem and
mistake, which took most of the suite's time.
"""
import json
import sys

import scanline_reference
import shading_reference


def solve(path, mistake):
    """What the reference prints for the problem at path (issue 9's placements included)."""
    with open(path) as fh:
        out = scanline_reference.solve_problem(json.load(fh), mistake=mistake)
    out.pop("located", None)
    return out


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    mistakes, problems = sys.argv[1].split(","), sys.argv[2:]
    unknown = [m for m in mistakes if m not in shading_reference.MISTAKES]
    if unknown:
        sys.exit(f"mistakes_batch.py: unknown mistake {', '.join(unknown)}")
    out = {p: {m: solve(p, m) for m in mistakes} for p in problems}
    json.dump(out, sys.stdout)
    print()


if __name__ == "__main__":
    main()
