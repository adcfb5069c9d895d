#!/usr/bin/env python3
"""Tests of scanline_reference.py, the independent reference for issue 9.

Run with `python3 tests/reference/test_scanline_reference.py`.  Standard library only.  The
hand-worked values are worked in the comments beside them.
"""
import copy
import glob
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
EXAMPLES = os.path.join(HERE, "examples")
sys.path.insert(0, HERE)

import shading_reference as ref  # noqa: E402
import scanline_reference as scan  # noqa: E402

MISTAKES = ["unnormalized-normal", "unnormalized-view", "unnormalized-light", "swapped-weights",
            "missing-ambient", "reflection-sign", "missing-exponent", "unclamped-specular",
            "halfway-vector", "interpolated-intensity", "no-renormalize", "phong-for-blinn", "wrong-length",
            "face-normal-at-vertices"]


def load(path):
    with open(path) as fh:
        return json.load(fh)


def close(a, b, tol=1e-9):
    if isinstance(a, dict) or isinstance(b, dict):
        return isinstance(a, dict) and isinstance(b, dict) and set(a) == set(b) and all(
            close(a[k], b[k], tol) for k in a)
    if isinstance(a, list) or isinstance(b, list):
        return (isinstance(a, list) and isinstance(b, list) and len(a) == len(b)
                and all(close(x, y, tol) for x, y in zip(a, b)))
    return math.isclose(a, b, rel_tol=tol, abs_tol=tol)


# A triangle whose vertex intensities are easy: diffuse only, light straight down the z axis,
# I_l = 1, k_d = 1, so I_X is the z component of the unit normal at X:
#   I_A = 1 (N = (0, 0, 1)), I_B = 0.8 (N = (0.6, 0, 0.8)), I_C = 0.6 (N = (0.8, 0, 0.6)).
# On the screen (y upwards) A = (0, 8), B = (0, 0), C = (8, 0): AB is vertical, BC horizontal.
EASY = {
    "title": "An easy triangle",
    "faces": [{"name": "T", "normal": [0, 0, 1]}],
    "vertices": [{"name": "A", "normal": [0, 0, 1]}, {"name": "B", "normal": [0.6, 0, 0.8]},
                 {"name": "C", "normal": [0.8, 0, 0.6]}],
    "lights": [{"direction": [0, 0, 1], "intensity": 1}],
    "ambient": 0,
    "viewer": [0, 0, 1],
    "material": {"ka": 0, "kd": 1, "ks": 0, "n": 1},
    "point": {"name": "P", "face": "T", "screen": {"A": [0, 8], "B": [0, 0], "C": [8, 0], "P": [2, 4]}},
}
I_VERT = {"A": 1.0, "B": 0.8, "C": 0.6}
N_VERT = {"A": [0, 0, 1], "B": [0.6, 0, 0.8], "C": [0.8, 0, 0.6]}

# A shinier triangle with a point light and an eye position, so that Phong lights every pixel
# at its own interpolated position; the vertices not in any order of height.
LAMP = {
    "title": "A triangle under a lamp",
    "faces": [{"name": "T", "normal": [0.1, 0.2, 1]}],
    "vertices": [{"name": "A", "normal": [0.2, -0.1, 1], "position": [0, 0, 0]},
                 {"name": "B", "normal": [-0.3, 0.2, 1], "position": [4, 0, 0.5]},
                 {"name": "C", "normal": [0.1, 0.4, 1], "position": [1, 3, 0]}],
    "lights": [{"position": [1, 1, 5], "intensity": 8}, {"direction": [1, 0, 1], "intensity": 2}],
    "ambient": 0.5,
    "eye": [2, -1, 6],
    "material": {"ka": 0.2, "kd": 0.5, "ks": 0.4, "n": 5},
    "point": {"name": "P", "face": "T",
              "screen": {"A": [1.5, 2.25], "B": [17.75, 6.5], "C": [6.2, 19.4], "P": [8, 9]},
              "scanlines": {"from": 3, "to": 19}},
}


def with_point(spec, **point):
    s = copy.deepcopy(spec)
    s["point"] = dict({"name": "P", "face": "T"}, **point)
    return s


def barycentric_to_screen(tri, w):
    return [sum(w[v] * tri[v][i] for v in w) for i in range(2)]


class HandWorkedTest(unittest.TestCase):
    def test_easy_screen_point(self):
        # Sorted from the top: A (y 8), then B and C (y 0; B first, it is further left).  The
        # scan line y = 4 lies above B, so it meets the edges from A: AB and AC.
        # AB: u = (8 - 4)/(8 - 0) = 0.5, x = 0 + 0.5(0 - 0) = 0.
        # AC: u = (8 - 4)/(8 - 0) = 0.5, x = 0 + 0.5(8 - 0) = 4.   AB is left: Q on AB, R on AC.
        # t = (2 - 0)/(4 - 0) = 0.5.
        # Gouraud: I_Q = 0.5(1) + 0.5(0.8) = 0.9, I_R = 0.5(1) + 0.5(0.6) = 0.8, I_P = 0.85.
        # Phong: N_Q = (0.3, 0, 0.9), N_R = (0.4, 0, 0.8), N_P = (0.35, 0, 0.85),
        #   |N_P| = sqrt(0.845), I_P = 0.85/sqrt(0.845) = 0.924678.
        # Barycentric: (2, 4) = 0.5 A + 0.25 B + 0.25 C, and 0.5 + 0.2 + 0.15 = 0.85.
        out = scan.solve_problem(EASY)
        s = out["steps"]
        for sid, want in {"screen.u_Q": 0.5, "screen.u_R": 0.5, "screen.x_Q": 0, "screen.x_R": 4,
                          "screen.t_P": 0.5, "gouraud.I_Q": 0.9, "gouraud.I_R": 0.8, "gouraud.I_P": 0.85,
                          "phong.N_P": [0.35, 0, 0.85]}.items():
            self.assertTrue(close(s[sid], want), (sid, s[sid]))
        self.assertTrue(close(out["results"]["phong"], 0.85 / math.sqrt(0.845)))
        self.assertEqual(out["located"]["P"]["edges"],
                         [{"name": "Q", "from": "A", "to": "B", "ratio": 0.5},
                          {"name": "R", "from": "A", "to": "C", "ratio": 0.5}])
        self.assertEqual(out["kinds"]["screen.x_Q"], "number")

    def test_scan_line_through_the_horizontal_edge(self):
        # P = (6, 0) on BC.  The scan line y = 0 runs along BC; it is the lowest scan line of the
        # edges from A, which it meets at their lower ends: Q = B on AB (u = 1), R = C on AC
        # (u = 1).  t = (6 - 0)/(8 - 0) = 0.75, I_P = 0.25(0.8) + 0.75(0.6) = 0.65.
        out = scan.solve_problem(with_point(EASY, screen={"A": [0, 8], "B": [0, 0], "C": [8, 0], "P": [6, 0]}))
        s = out["steps"]
        self.assertEqual((s["screen.u_Q"], s["screen.u_R"], s["screen.x_Q"], s["screen.x_R"]), (1, 1, 0, 8))
        self.assertTrue(close(s["screen.t_P"], 0.75))
        self.assertTrue(close(out["results"]["gouraud"], 0.65))
        # A horizontal top edge: A = (0, 8), C = (8, 8), B = (0, 0); P = (3, 8) on AC.  A and C tie
        # at the top; A is further left, so T = A, M = C, and the scan line y = 8 is not below M:
        # as T and M have the same height the edges are those to B: CB (u = 0, x = 8) and AB
        # (u = 0, x = 0).  Q = A, R = C, t = 3/8, I_P = (5/8)(1) + (3/8)(0.6) = 0.85.
        out = scan.solve_problem(with_point(EASY, screen={"A": [0, 8], "B": [0, 0], "C": [8, 8], "P": [3, 8]}))
        self.assertEqual(out["located"]["P"]["edges"],
                         [{"name": "Q", "from": "A", "to": "B", "ratio": 0.0},
                          {"name": "R", "from": "C", "to": "B", "ratio": 0.0}])
        self.assertTrue(close(out["results"]["gouraud"], 0.85))

    def test_scan_line_through_a_vertex(self):
        # C moved to (8, 4): sorted A (8), C (4), B (0).  P = (4, 4) is on C's scan line, which
        # counts with the upper part: edges AB and AC.  AB: u = (8 - 4)/8 = 0.5, x = 0; AC: u = 1,
        # x = 8 (R is C itself).  Left is decided at the middle of the common range, y = 6:
        # x_AB = 0 < x_AC = 4, so Q on AB.  t = 4/8 = 0.5.
        # I_Q = 0.9, I_R = I_C = 0.6, I_P = 0.75; barycentric (0.25, 0.25, 0.5): 0.25 + 0.2 + 0.3.
        out = scan.solve_problem(with_point(EASY, screen={"A": [0, 8], "B": [0, 0], "C": [8, 4], "P": [4, 4]}))
        s = out["steps"]
        self.assertEqual(out["located"]["P"]["edges"][1], {"name": "R", "from": "A", "to": "C", "ratio": 1.0})
        self.assertTrue(close(s["screen.x_R"], 8))
        self.assertTrue(close(out["results"]["gouraud"], 0.75))
        # P at a vertex: both edges meet there, x_Q = x_R and t = 0 (P = Q = R).
        for p, vertex in (([0, 8], "A"), ([0, 0], "B"), ([8, 4], "C")):
            out = scan.solve_problem(with_point(EASY, screen={"A": [0, 8], "B": [0, 0], "C": [8, 4], "P": p}))
            self.assertTrue(close(out["results"]["gouraud"], I_VERT[vertex]), (vertex, out["results"]))
            self.assertTrue(close(out["results"]["phong"], I_VERT[vertex]), vertex)
        # P = C, the middle vertex: Q = (0, 4) on AB, R = C on AC, t = 1 (not a span of one point).
        self.assertEqual(out["steps"]["screen.t_P"], 1.0)
        out = scan.solve_problem(with_point(EASY, screen={"A": [0, 8], "B": [0, 0], "C": [8, 4], "P": [0, 8]}))
        self.assertEqual(out["steps"]["screen.t_P"], 0.0)   # P = A, the top: Q = R = A, t = 0

    def test_barycentric_and_centroid(self):
        # Issue 22: P = αA + βB + γC is interpolated in one step, I_P = αI_A + βI_B + γI_C, and
        # N_P = αN̂_A + βN̂_B + γN̂_C; no step locates it (no Q, R or t).  EASY's vertex intensities
        # are I_A = 1, I_B = 0.8, I_C = 0.6.
        # (0.5, 0.25, 0.25): 0.5 + 0.2 + 0.15 = 0.85, the point (2, 4) of test_easy_screen_point.
        out = scan.solve_problem(with_point(EASY, barycentric={"A": 0.5, "B": 0.25, "C": 0.25}))
        s = out["steps"]
        self.assertFalse([k for k in s if k.startswith("barycentric.") or k.endswith(("_Q", "_R"))], s)
        self.assertTrue(close(s["gouraud.I_P"], 0.85))
        self.assertTrue(close(out["results"]["gouraud"], 0.85))
        n = [0.5 * a + 0.25 * b + 0.25 * c for a, b, c in zip(s["phong.Nhat_A"], s["phong.Nhat_B"], s["phong.Nhat_C"])]
        self.assertTrue(close(s["phong.N_P"], n))
        # The centroid: I = (1 + 0.8 + 0.6)/3 = 0.8.
        out = scan.solve_problem(with_point(EASY, centroid=True))
        self.assertTrue(close(out["results"]["gouraud"], 0.8))
        # At A itself (1, 0, 0).
        out = scan.solve_problem(with_point(EASY, barycentric={"A": 1, "B": 0, "C": 0}))
        self.assertTrue(close(out["results"]["gouraud"], 1))
        # Weights as expressions are data, exact under carry displayed: (1 + 0.8 + 0.6)/3 = 0.8.
        out = scan.solve_problem(with_point(EASY, barycentric={"A": "1/3", "B": "1/3", "C": "1/3"}),
                                 carry="displayed")
        self.assertEqual(out["steps"]["gouraud.I_P"], 0.8)
        # Under a lamp Phong needs where P is: p_P = 0.5 (0, 0, 0) + 0.25 (4, 0, 0.5) + 0.25 (1, 3, 0)
        # = (1.25, 0.75, 0.125), one step as well.
        lamp = copy.deepcopy(LAMP)
        lamp["point"] = {"name": "P", "face": "T", "barycentric": {"A": 0.5, "B": 0.25, "C": 0.25}}
        self.assertTrue(close(scan.solve_problem(lamp)["steps"]["phong.pos_P"], [1.25, 0.75, 0.125]))
        # The weights are never swapped: swapped-weights has no two ends to swap here.
        swapped = scan.solve_problem(with_point(EASY, barycentric={"A": 0.5, "B": 0.25, "C": 0.25}),
                                     mistake="swapped-weights")
        self.assertTrue(close(swapped["results"]["gouraud"], 0.85))

    def test_easy_scan_lines(self):
        # Scan lines 8 down to 0.  Edges AB and AC throughout (A is the only vertex above 0).
        # dx/dy: AB (0 - 0)/8 = 0, AC (0 - 8)/8 = -1.  dI/dy: AB (1 - 0.8)/8 = 0.025,
        # AC (1 - 0.6)/8 = 0.05.  Going down, I' = I - dI: on y = 4, I_AB = 1 - 4(0.025) = 0.9,
        # I_AC = 1 - 4(0.05) = 0.8, x from 0 to 4, dI/dx = (0.8 - 0.9)/4 = -0.025, so the
        # pixels x = 0..4 are 0.9, 0.875, 0.85, 0.825, 0.8.  y = 8 is the single pixel (0, 8) = 1.
        spec = with_point(EASY, screen=EASY["point"]["screen"], scanlines={"from": 8, "to": 0})
        out = scan.solve_problem(spec)
        s = out["steps"]
        self.assertTrue(close(s["scan.dx_AB"], 0))
        self.assertTrue(close(s["scan.dx_AC"], -1))
        self.assertTrue(close(s["gouraud.dI_AB"], 0.025))
        self.assertTrue(close(s["gouraud.dI_AC"], 0.05))
        self.assertTrue(close(s["gouraud.I_AB[4]"], 0.9))
        self.assertTrue(close(s["gouraud.I_AC[4]"], 0.8))
        self.assertTrue(close(s["scan.x_AC[4]"], 4))
        self.assertTrue(close(s["gouraud.dIdx[4]"], -0.025))
        for x, want in enumerate([0.9, 0.875, 0.85, 0.825, 0.8]):
            self.assertTrue(close(s[f"gouraud.I[{x},4]"], want), x)
        self.assertNotIn("gouraud.I[5,4]", s)
        self.assertTrue(close(s["gouraud.I[0,8]"], 1))
        self.assertNotIn("gouraud.dIdx[8]", s)              # a span of one point
        # The pixel at P is P's own answer, in both techniques.
        self.assertTrue(close(s["gouraud.I[2,4]"], out["results"]["gouraud"]))
        self.assertTrue(close(s["phong.I[2,4]"], out["results"]["phong"]))
        pixels = [k for k in s if k.startswith("gouraud.I[")]
        self.assertEqual(len(pixels), sum(9 - y for y in range(9)))    # 45 pixels, edges included
        # Phong, the normal's components: dN/dy on AB = ((0,0,1) - (0.6,0,0.8))/8.
        self.assertTrue(close(s["phong.dN_AB"], [-0.075, 0, 0.025]))
        self.assertTrue(close(s["phong.N[2,4]"], [0.35, 0, 0.85]))
        # The check on the last pixel (8, 0): direct = incremental = I_C.
        self.assertTrue(close(s["gouraud.I_direct[8,0]"], s["gouraud.I[8,0]"]))
        self.assertTrue(close(s["gouraud.I_direct[8,0]"], 0.6))
        # Going up instead, I' = I + dI: the same values.
        up = scan.solve_problem(with_point(EASY, screen=EASY["point"]["screen"], scanlines={"from": 0, "to": 8}))
        for sid, value in s.items():
            if sid.startswith("gouraud.I["):
                self.assertTrue(close(up["steps"][sid], value), sid)


class SameProblemTest(unittest.TestCase):
    """A point located from the screen or by barycentric weights is the ratio form of the
    same problem."""

    def test_rogers_screen_is_the_ratio_form(self):
        screen = scan.solve_problem(load(os.path.join(EXAMPLES, "rogers-screen.json")))
        ratios = ref.solve_problem(load(os.path.join(EXAMPLES, "rogers-screen-ratios.json")))
        for sid, value in ratios["steps"].items():
            self.assertTrue(close(screen["steps"][sid], value, 1e-12), sid)
        self.assertEqual(set(screen["steps"]) - set(ratios["steps"]),
                         {"screen.u_Q", "screen.u_R", "screen.x_Q", "screen.x_R", "screen.t_P"})
        self.assertTrue(close(screen["results"], ratios["results"], 1e-12))
        # And it is the notes' own problem (rogers-surface.json, notes' weights): the notes'
        # u = 0.4 multiplies I_A, which in their coordinate formula is QB/AB, not AQ/AB.
        notes = ref.solve_problem(load(os.path.join(ROOT, "problems", "rogers-surface.json")))
        self.assertTrue(close(screen["results"], notes["results"], 1e-12))
        # With the notes' own vertex intensities I_A = 4.25, I_B = 4.65, I_C = 4.45, these
        # ratios give the notes' 4.49, 4.59 and 4.54.
        iq = (1 - 0.4) * 4.65 + 0.4 * 4.25
        ir = (1 - 0.3) * 4.65 + 0.3 * 4.45
        self.assertEqual([round(iq, 2), round(ir, 2), round((iq + ir) / 2, 2)], [4.49, 4.59, 4.54])

    def test_screen_under_every_variant(self):
        # The weights convention does not change a located point; every other variant and
        # mistake gives what the ratio form gives under linear weights.
        screen, ratios = (load(os.path.join(EXAMPLES, n)) for n in ("rogers-screen.json", "rogers-screen-ratios.json"))
        for variant in ({}, {"carry": "displayed"}, {"weights": "notes"}, {"decimals": 3, "carry": "displayed"}):
            for mistake in [None] + MISTAKES:
                a = scan.solve_problem(screen, mistake=mistake, **variant)
                b = ref.solve_problem(ratios, mistake=mistake, **dict(variant, weights="linear"))
                with self.subTest(variant=variant, mistake=mistake):
                    for sid, value in b["steps"].items():
                        self.assertTrue(close(a["steps"][sid], value, 1e-12), sid)
                    self.assertTrue(close(a["results"], b["results"], 1e-12))

    def test_barycentric_is_the_weighted_sum(self):
        # Gouraud at P = α A + β B + γ C is α I_A + β I_B + γ I_C; Phong's N_P is α N̂_A + β N̂_B
        # + γ N̂_C; and a screen point at α A + β B + γ C gives the same answers.
        tri = {"A": [1.5, 2.25], "B": [17.75, 6.5], "C": [6.2, 19.4]}
        weights = [(0.2, 0.3, 0.5), (1 / 3, 1 / 3, 1 / 3), (0.7, 0.3, 0), (0, 0.6, 0.4), (0.05, 0.05, 0.9),
                   (1, 0, 0), (0, 1, 0), (0, 0, 1), (0.45, 0.1, 0.45)]
        for spec in (EASY, LAMP, load(os.path.join(EXAMPLES, "rogers-screen.json"))):
            for a, b, c in weights:
                w = dict(zip(("A", "B", "C"), (a, b, c)))
                bary = scan.solve_problem(with_point(spec, barycentric=w, face=spec["point"]["face"]))
                s = bary["steps"]
                with self.subTest(problem=spec["title"], weights=w):
                    want = sum(w[v] * s[f"gouraud.I_{v}"] for v in w)
                    self.assertTrue(close(bary["results"]["gouraud"], want, 1e-12))
                    n = [sum(w[v] * s[f"phong.Nhat_{v}"][i] for v in w) for i in range(3)]
                    self.assertTrue(close(s["phong.N_P"], n, 1e-12))
                    p = barycentric_to_screen(tri, w)
                    on_screen = scan.solve_problem(with_point(spec, face=spec["point"]["face"],
                                                              screen=dict(tri, P=p)))
                    self.assertTrue(close(on_screen["results"], bary["results"], 1e-9))
        # The centroid of the notes' triangle.
        rogers = load(os.path.join(EXAMPLES, "rogers-barycentric.json"))
        out = scan.solve_problem(rogers)
        s = out["steps"]
        self.assertTrue(close(out["results"]["gouraud"]["G"], sum(s[f"gouraud.I_{v}"] for v in "ABC") / 3, 1e-12))
        self.assertTrue(close(out["results"]["gouraud"]["P"],
                              0.2 * s["gouraud.I_A"] + 0.3 * s["gouraud.I_B"] + 0.5 * s["gouraud.I_C"], 1e-12))


class IncrementalTest(unittest.TestCase):
    """The incremental table equals direct interpolation at every pixel."""

    def check(self, spec):
        out = scan.solve_problem(spec)
        s = out["steps"]
        pt = spec["point"]
        coords = {v: pt["screen"][v] for v in pt["screen"] if v != pt["name"]}
        tri = scan.Triangle({v: tuple(xy) for v, xy in coords.items()}, list(coords), "/")
        y0, y1 = pt["scanlines"]["from"], pt["scanlines"]["to"]
        gouraud = {v: s[f"gouraud.I_{v}"] for v in coords}
        normals = {v: s[f"phong.Nhat_{v}"] for v in coords}
        solver = ref.ExtendedSolver(ref.resolve(out_sub(spec, out)), "linear", "exact", 2)
        solver.given()
        count = 0
        for y in range(min(y0, y1), max(y0, y1) + 1):
            for x in tri.span(y):
                count += 1
                # Inside (or on) the triangle, by barycentric coordinates.
                w = barycentric(coords, x, y)
                self.assertTrue(all(c >= -1e-9 for c in w.values()), (x, y, w))
                direct_i = tri.direct(gouraud, x, y, "linear")
                self.assertTrue(close(s[f"gouraud.I[{x},{y}]"], direct_i), (x, y))
                self.assertTrue(close(direct_i, sum(w[v] * gouraud[v] for v in w)), (x, y))
                n = tri.direct(normals, x, y, "linear")
                self.assertTrue(close(s[f"phong.N[{x},{y}]"], n), (x, y))
                pos = None
                if solver.positions:
                    pos = [sum(w[v] * solver.vertex[v]["position"][i] for v in w) for i in range(3)]
                    self.assertTrue(close(s[f"phong.pos[{x},{y}]"], pos), (x, y))
                solver.steps = {}
                self.assertTrue(close(s[f"phong.I[{x},{y}]"], solver.model_at("phong", "X", ref.unit(n), pos)))
        # Every pixel of the table is one of these, and every integer point inside is a pixel.
        self.assertEqual(count, len([k for k in s if k.startswith("gouraud.I[")]))
        xs = [xy[0] for xy in coords.values()]
        for y in range(min(y0, y1), max(y0, y1) + 1):
            for x in range(math.floor(min(xs)) - 1, math.ceil(max(xs)) + 2):
                inside = all(c >= -1e-12 for c in barycentric(coords, x, y).values())
                self.assertEqual(inside, f"gouraud.I[{x},{y}]" in s, (x, y))
        return count

    def test_every_pixel(self):
        self.assertEqual(self.check(with_point(EASY, screen=EASY["point"]["screen"],
                                               scanlines={"from": 8, "to": 0})), 45)
        self.assertGreater(self.check(LAMP), 100)
        lamp = copy.deepcopy(LAMP)
        lamp["point"]["scanlines"] = {"from": 19, "to": 3}       # downwards, across B's scan line
        self.check(lamp)
        self.assertGreater(self.check(load(os.path.join(EXAMPLES, "rogers-scanlines.json"))), 100)
        # A long thin triangle over 400 scan lines: the sums drift, but by far less than 1e-9.
        big = copy.deepcopy(LAMP)
        big["point"]["screen"] = {"A": [0.5, 0.25], "B": [30.5, 200.75], "C": [3.25, 400.5], "P": [10, 100]}
        big["point"]["scanlines"] = {"from": 1, "to": 400}
        self.check(big)

    def test_colour_table(self):
        spec = copy.deepcopy(LAMP)
        spec["lights"][0]["intensity"] = [8, 4, 0]
        out = scan.solve_problem(spec)
        self.assertEqual(out["kinds"]["gouraud.I[8,9]"], "colour")
        self.assertEqual(len(out["steps"]["phong.I[8,9]"]), 3)
        self.assertEqual(out["kinds"]["phong.N[8,9]"], "vector")


def out_sub(spec, out):
    s = copy.deepcopy(spec)
    s["point"] = out["located"][spec["point"]["name"]]
    return s


def barycentric(coords, x, y):
    (xa, ya), (xb, yb), (xc, yc) = (coords[v] for v in coords)
    det = (xb - xa) * (yc - ya) - (xc - xa) * (yb - ya)
    b = ((x - xa) * (yc - ya) - (xc - xa) * (y - ya)) / det
    c = ((xb - xa) * (y - ya) - (x - xa) * (yb - ya)) / det
    names = list(coords)
    return {names[0]: 1 - b - c, names[1]: b, names[2]: c}


class SeveralPointsTest(unittest.TestCase):
    def test_shared_steps_once(self):
        spec = load(os.path.join(EXAMPLES, "rogers-barycentric.json"))
        out = scan.solve_problem(spec)
        self.assertEqual(set(out["results"]["gouraud"]), {"G", "P"})
        for p in spec["points"]:
            alone = copy.deepcopy(spec)
            del alone["points"]
            alone["point"] = p
            one = scan.solve_problem(alone)
            for sid, value in one["steps"].items():
                if sid.startswith("barycentric.") or sid in ("gouraud.I_Q", "gouraud.I_R", "phong.N_Q", "phong.N_R"):
                    continue          # alone, its edge points are Q and R, not Q1/R1, Q2/R2
                self.assertTrue(close(out["steps"][sid], value, 1e-12), sid)
            for tech, value in one["results"].items():
                self.assertTrue(close(out["results"][tech][p["name"]], value, 1e-12))
        self.assertIn("gouraud.I_G", out["steps"])   # in one step: no Q1 or barycentric.* (issue 22)
        self.assertFalse([k for k in out["steps"] if k.startswith("barycentric.") or k == "gouraud.I_Q1"])
        # A ratio-form point and a screen point side by side.
        mixed = copy.deepcopy(EASY)
        del mixed["point"]
        mixed["points"] = [{"name": "P", "face": "T", "edges": [{"name": "Q", "from": "A", "to": "B", "ratio": 0.5},
                                                              {"name": "R", "from": "A", "to": "C", "ratio": 0.5}],
                            "span_ratio": 0.5},
                           {"name": "S", "face": "T", "screen": {"A": [0, 8], "B": [0, 0], "C": [8, 0], "S": [2, 4]},
                            "edge_names": ["U", "W"]}]
        out = scan.solve_problem(mixed)
        self.assertTrue(close(out["results"]["gouraud"], {"P": 0.85, "S": 0.85}))
        self.assertTrue(close(out["steps"]["screen.x_W"], 4))


class BadInputTest(unittest.TestCase):
    def bad(self, spec, pointer, words):
        with self.assertRaises(ref.BadInput) as cm:
            scan.solve_problem(spec)
        self.assertEqual(cm.exception.pointer, pointer, cm.exception.message)
        self.assertIn(words, cm.exception.message)

    def test_degenerate_cases(self):
        tri = {"A": [0, 8], "B": [0, 0], "C": [8, 0]}
        self.bad(with_point(EASY, screen=dict(tri, C=[0, 3], P=[0, 4])), "/point/screen", "no area")
        self.bad(with_point(EASY, screen=dict(tri, C=[0, 8], P=[0, 4])), "/point/screen", "no area")
        self.bad(with_point(EASY, screen=dict(tri, B=[4, 4], C=[8, 0], P=[4, 4])), "/point/screen", "no area")
        self.bad(with_point(EASY, screen=dict(tri, P=[5, 4])), "/point/screen/P", "from x = 0 to 4")
        self.bad(with_point(EASY, screen=dict(tri, P=[-0.5, 4])), "/point/screen/P", "outside")
        self.bad(with_point(EASY, screen=dict(tri, P=[0, 9])), "/point/screen/P", "from y = 0 to 8")
        self.bad(with_point(EASY, screen=dict(tri, P=[1, -1e-6])), "/point/screen/P", "outside")
        # On the edge (within 1e-9) is inside.
        scan.solve_problem(with_point(EASY, screen=dict(tri, P=[4 + 1e-10, 4])))
        self.bad(with_point(EASY, barycentric={"A": 0.5, "B": 0.6, "C": -0.1}), "/point/barycentric/C", "negative")
        self.bad(with_point(EASY, barycentric={"A": 0.5, "B": 0.4, "C": 0.2}), "/point/barycentric", "sum to 1.1")
        self.bad(with_point(EASY, barycentric={"A": 0.5, "B": 0.5}), "/point/barycentric", "three vertices")
        self.bad(with_point(EASY, barycentric={"A": 0.5, "B": 0.5, "D": 0}), "/point/barycentric/D", "not a vertex")
        self.bad(with_point(EASY, barycentric={"A": "1/0", "B": 0.5, "C": 0.5}), "/point/barycentric/A",
                 "division by zero")
        self.bad(with_point(EASY, centroid=False), "/point/centroid", "expected true")
        square = copy.deepcopy(EASY)
        square["vertices"].append({"name": "D", "normal": [0, 0, 1]})
        self.bad(with_point(square, centroid=True), "/point/centroid", "4 vertices")

    def test_malformed(self):
        tri = {"A": [0, 8], "B": [0, 0], "C": [8, 0], "P": [2, 4]}
        self.bad(with_point(EASY, screen=dict(tri, D=[1, 1])), "/point/screen/D", "neither a vertex")
        self.bad(with_point(EASY, screen={"A": [0, 8], "B": [0, 0], "P": [0, 4]}), "/point/screen", "2 vertices")
        self.bad(with_point(EASY, screen={"A": [0, 8], "B": [0, 0], "C": [8, 0]}), "/point/screen", '"P"')
        self.bad(with_point(EASY, screen=dict(tri, B=[0, 0, 0])), "/point/screen/B", "2 numbers")
        self.bad(with_point(EASY, screen=dict(tri, B=[0, "x"])), "/point/screen/B/1", "bad expression")
        self.bad(with_point(EASY, screen=tri, centroid=True), "/point/centroid", "exactly one of")
        self.bad(with_point(EASY, screen=tri, span_ratio=0.5), "/point/screen", "exactly one of")
        self.bad(with_point(EASY, screen=tri, scanlines={"from": 0.5, "to": 4}), "/point/scanlines/from", "integer")
        self.bad(with_point(EASY, screen=tri, scanlines={"from": 0, "to": 9}), "/point/scanlines/to", "does not meet")
        self.bad(with_point(EASY, screen=tri, scanlines={"from": 0}), "/point/scanlines", "expected")
        self.bad(with_point(EASY, centroid=True, scanlines={"from": 0, "to": 1}), "/point/scanlines", "screen")
        self.bad(with_point(EASY, screen=tri, colour=1), "/point/colour", "unknown key")
        self.bad(with_point(EASY, screen=tri, edge_names=["Q", "Q"]), "/point/edge_names", "two different")
        self.bad(with_point(EASY, screen=tri, edge_names=["A", "R"]), "/point/edge_names/0", "name of a vertex")
        s = with_point(EASY, screen=tri)
        del s["point"]["face"]
        self.bad(s, "/point", 'no "face"')
        s["techniques"] = ["gouraud"]
        scan.solve_problem(s)                       # no flat: no face needed

    def test_several_points(self):
        tri = {"A": [0, 8], "B": [0, 0], "C": [8, 0]}
        spec = copy.deepcopy(EASY)
        del spec["point"]
        spec["points"] = [{"name": "P", "face": "T", "screen": dict(tri, P=[2, 4])},
                          {"name": "P", "face": "T", "centroid": True}]
        self.bad(spec, "/points/1/name", "used twice")
        spec["points"][1] = {"name": "S", "face": "T", "centroid": True, "edge_names": ["Q1", "R"]}
        self.bad(spec, "/points/1/edge_names/0", "used twice")
        spec["points"][1] = {"name": "S", "face": "T", "screen": dict(tri, B=[0, 1], S=[1, 4])}
        self.bad(spec, "/points/1/screen/B", "vertex B is at (0, 1) here but at (0, 0) in /points/0")
        spec["points"][1] = {"name": "S", "face": "T", "barycentric": {"A": 1, "B": 1, "C": 1}}
        self.bad(spec, "/points/1/barycentric", "sum to 3")
        spec["points"][0]["scanlines"] = {"from": 0, "to": 1}
        spec["points"][1] = {"name": "S", "face": "T", "screen": dict(tri, S=[1, 1]), "scanlines": {"from": 2, "to": 3}}
        self.bad(spec, "/points/1/scanlines", "only one point")
        spec["points"][1] = {"name": "S", "face": "T", "span_ratio": 0.5,
                             "edges": [{"name": "Q1", "from": "A", "to": "B", "ratio": 0.5},
                                       {"name": "R", "from": "A", "to": "C", "ratio": 0.5}]}
        self.bad(spec, "/points/1/edges/0/name", "used twice")
        spec["points"] = []
        self.bad(spec, "/points", "one or more")
        spec["point"] = EASY["point"]
        self.bad(spec, "/points", "not both")

    def test_cli(self):
        spec = with_point(EASY, screen={"A": [0, 8], "B": [0, 0], "C": [8, 0], "P": [9, 4]})
        with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as fh:
            json.dump(spec, fh)
        try:
            proc = subprocess.run([sys.executable, os.path.join(HERE, "scanline_reference.py"), fh.name],
                                  capture_output=True, text=True)
        finally:
            os.unlink(fh.name)
        self.assertEqual(proc.returncode, 2)
        self.assertEqual(proc.stderr.count("\n"), 1)
        self.assertTrue(proc.stderr.startswith(f"{fh.name}: /point/screen/P: P = (9, 4) is outside"), proc.stderr)


class CliAndCompareTest(unittest.TestCase):
    def run_ref(self, *args):
        proc = subprocess.run([sys.executable, os.path.join(HERE, "scanline_reference.py")] + list(args),
                              capture_output=True, text=True, check=True)
        return json.loads(proc.stdout)

    def test_examples_and_format_one(self):
        for path in sorted(glob.glob(os.path.join(EXAMPLES, "*.json"))):
            out = self.run_ref(path, "--carry", "displayed")
            self.assertEqual(set(out) - {"located"}, {"steps", "results", "kinds"})
            self.assertEqual(set(out["steps"]), set(out["kinds"]))
        # A problem that uses nothing of issue 9 prints exactly what shading_reference prints.
        format_one = [p for p in sorted(glob.glob(os.path.join(ROOT, "problems", "*.json")))
                      if not scan.uses_issue9(json.load(open(p)))]
        for path in format_one[:4]:
            proc = subprocess.run([sys.executable, os.path.join(HERE, "shading_reference.py"), path],
                                  capture_output=True, text=True, check=True)
            self.assertEqual(self.run_ref(path), json.loads(proc.stdout))

    def test_compare_dispatches(self):
        # A stand-in binary that answers with the reference's own values passes compare.py.
        import compare
        self.assertEqual(compare.reference_for(os.path.join(EXAMPLES, "rogers-barycentric.json")),
                         compare.SCANLINE_REFERENCE)
        self.assertEqual(compare.reference_for(os.path.join(ROOT, "problems", "rogers-surface.json")),
                         compare.REFERENCE)
        with tempfile.TemporaryDirectory() as tmp:
            fake = os.path.join(tmp, "fake")
            with open(fake, "w") as fh:
                fh.write(f"#!{sys.executable}\nimport json, subprocess, sys\n"
                         f"out = json.loads(subprocess.run([{sys.executable!r}, {os.path.join(HERE, 'scanline_reference.py')!r},"
                         " sys.argv[2]] + sys.argv[5:], capture_output=True, text=True).stdout)\n"
                         "print(json.dumps({'steps': [{'id': k, 'value': v, 'kind': out['kinds'][k]}"
                         " for k, v in out['steps'].items()], 'results': out['results']}))\n")
            os.chmod(fake, 0o755)
            for name in ("rogers-barycentric.json", "rogers-scanlines.json"):
                proc = subprocess.run([sys.executable, os.path.join(HERE, "compare.py"), fake,
                                       os.path.join(EXAMPLES, name)], capture_output=True, text=True)
                self.assertEqual(proc.returncode, 0, proc.stdout + proc.stderr)
                self.assertIn(" 0 failed", proc.stdout)


if __name__ == "__main__":
    unittest.main()
