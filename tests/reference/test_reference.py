#!/usr/bin/env python3
"""Tests of the independent reference (shading_reference.py) for issue 8.

Run with `python3 tests/reference/test_reference.py` (or python3 -m unittest from
tests/reference).  The hand-worked values are worked in the comments beside them.
"""
import copy
import glob
import json
import math
import os
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)

import shading_reference as ref  # noqa: E402
import scanline_reference  # noqa: E402

MISTAKES = ["unnormalized-normal", "unnormalized-view", "unnormalized-light", "swapped-weights",
            "missing-ambient", "reflection-sign", "missing-exponent", "unclamped-specular",
            "halfway-vector", "interpolated-intensity", "no-renormalize", "phong-for-blinn", "wrong-length",
            "face-normal-at-vertices"]
VARIANTS = [{}, {"carry": "displayed"}, {"weights": "linear"}, {"weights": "notes", "decimals": 3}]


def problem_files(folder):
    """The problems of folder that this reference solves: those placing P by screen
    coordinates or weights are scanline_reference.py's (test_scanline_reference.py)."""
    paths = sorted(glob.glob(os.path.join(ROOT, folder, "*.json")))
    return [p for p in paths if p.endswith("published.json") or not scanline_reference.uses_issue9(load(p))]


def load(path):
    with open(path) as fh:
        return json.load(fh)


def close(a, b, tol=1e-9):
    if isinstance(a, list) or isinstance(b, list):
        return (isinstance(a, list) and isinstance(b, list) and len(a) == len(b)
                and all(close(x, y, tol) for x, y in zip(a, b)))
    return math.isclose(a, b, rel_tol=tol, abs_tol=tol)


def channel(spec, c):
    """The problem of one colour channel: every [r, g, b] replaced by its c-th number."""
    s = copy.deepcopy(spec)

    def pick(x):
        return x[c] if isinstance(x, list) else x
    s["ambient"] = pick(s["ambient"])
    for light in s["lights"]:
        light["intensity"] = pick(light["intensity"])
    for key in ("ka", "kd", "ks"):
        if key in s["material"]:
            s["material"][key] = pick(s["material"][key])
    return s


# A triangle with point light and eye both at (0, 0, 4), worked by hand below.
TRIANGLE = {
    "title": "Triangle under a lamp",
    "faces": [{"name": "T", "normal": [0, 0, 1]}],
    "vertices": [{"name": "A", "normal": [0, 0, 1], "position": [0, 0, 0]},
                 {"name": "B", "normal": [0, 0, 1], "position": [3, 0, 0]},
                 {"name": "C", "normal": [0, 0, 1], "position": [0, 3, 0]}],
    "lights": [{"position": [0, 0, 4], "intensity": 10}],
    "ambient": 1,
    "eye": [0, 0, 4],
    "material": {"ka": 0.1, "kd": 0.5, "ks": 0.5, "n": 1},
    "point": {"name": "P", "face": "T",
              "edges": [{"name": "Q", "from": "A", "to": "B", "ratio": 0.5},
                        {"name": "R", "from": "A", "to": "C", "ratio": 0.5}],
              "span_ratio": 0.5},
}

# One point: N = (0, 0, 1), L = (3, 0, 4) at infinity, V = (0, 0, 1).
POINT = {
    "title": "One point",
    "point": {"name": "P", "normal": [0, 0, 1]},
    "lights": [{"direction": [3, 0, 4], "intensity": 1}],
    "ambient": 1,
    "viewer": [0, 0, 1],
    "material": {"ka": 0.2, "kd": 0.5, "ks": 0.5, "n": 2},
}


class ExpressionTest(unittest.TestCase):
    def test_known_values(self):
        cases = {
            "1/sqrt(3)": 1 / math.sqrt(3),
            "cos(60)": 0.5,
            "cos(60deg)": 0.5,
            "cos(60 °)": 0.5,
            "sin(30deg)": 0.5,
            "sin(30°)": 0.5,
            "2^3": 8.0,
            "2^3^2": 512.0,             # right-associative: 2^(3^2)
            "-2^2": -4.0,               # the power binds tighter than the sign
            "2^-1": 0.5,
            "2/3": 2 / 3,
            "(1 + 2) * 3 - 4 / 2": 7.0,
            "pi": math.pi,
            "tan(45)": 1.0,
            "tan(135)": -1.0,
            "sqrt(2)/2": math.sqrt(2) / 2,
            "sin(45)": math.sqrt(2) / 2,
            "cos(180)": -1.0,
            ".5": 0.5,
            "3.": 3.0,
            "  7  ": 7.0,
            "sin(pi)": math.sin(math.radians(math.pi)),   # degrees, always
        }
        for text, want in cases.items():
            with self.subTest(text=text):
                self.assertTrue(close(ref.evaluate(text), want, 1e-15), ref.evaluate(text))
        self.assertEqual(ref.evaluate("cos(60)"), 0.5)      # exactly, not 0.5000000000000001
        self.assertEqual(ref.evaluate("sin(-30)"), -0.5)

    def test_errors(self):
        for text, reason in [("1/0", "division by zero"), ("foo", "unknown name 'foo'"),
                             ("2+", "unexpected end"), ("", "empty"), ("(1", "expected ')'"),
                             ("1)", "unexpected ')'"), ("2 pi", "unexpected 'pi'"),
                             ("sqrt(-1)", "negative"), ("tan(90)", "undefined"),
                             ("0^-1", "division by zero"), ("(-8)^(1/3)", "not a real number"),
                             ("2 deg", "only inside sin, cos or tan"), ("deg", "unknown name 'deg'"), ("sqrt(4 deg)", "not an angle"),
                             ("1e3", "unexpected 'e3'"), ("3 % 2", "unexpected character"),
                             ("1/(2-2)", "division by zero"), ("10^400", "too large")]:
            with self.subTest(text=text):
                with self.assertRaises(ValueError) as cm:
                    ref.evaluate(text)
                self.assertIn(reason, str(cm.exception))

    def test_expressions_in_a_problem(self):
        # The same problem written with numbers and with expressions gives the same steps.
        exact = copy.deepcopy(POINT)
        exact["point"]["normal"] = ["1/sqrt(3)", "1/sqrt(3)", "1/sqrt(3)"]
        exact["lights"][0]["direction"] = ["sin(30)", 0, "cos(30deg)"]
        exact["material"]["kd"] = "1/2"
        plain = copy.deepcopy(POINT)
        plain["point"]["normal"] = [1, 1, 1]
        plain["lights"][0]["direction"] = [0.5, 0, math.sqrt(3) / 2]
        a, b = ref.solve_problem(exact), ref.solve_problem(plain)
        self.assertEqual(set(a["steps"]), set(b["steps"]))
        for sid in a["steps"]:
            self.assertTrue(close(a["steps"][sid], b["steps"][sid], 1e-12), sid)

    def test_bad_expression_is_bad_input_with_pointer(self):
        spec = copy.deepcopy(POINT)
        spec["material"]["kd"] = "1/(1-1)"
        with self.assertRaises(ref.BadInput) as cm:
            ref.solve_problem(spec)
        self.assertEqual(cm.exception.pointer, "/material/kd")
        self.assertIn("division by zero", cm.exception.message)
        spec = copy.deepcopy(POINT)
        spec["lights"][0]["direction"][1] = "cosine(3)"
        with self.assertRaises(ref.BadInput) as cm:
            ref.solve_problem(spec)
        self.assertEqual(cm.exception.pointer, "/lights/0/direction/1")


class HandWorkedTest(unittest.TestCase):
    def test_point_blinn(self):
        # L^ = (3,0,4)/5 = (0.6, 0, 0.8), V^ = (0,0,1), N^ = (0,0,1).
        # N.L = 0.8.  L^ + V^ = (0.6, 0, 1.8), |.| = sqrt(3.6), H = (0.6, 0, 1.8)/sqrt(3.6),
        # N.H = 1.8/sqrt(3.6) = 3/sqrt(10) = 0.948683; (N.H)^2 = 0.9.
        # I = 1*0.2 + 1*(0.5*0.8 + 0.5*0.9) = 0.2 + 0.4 + 0.45 = 1.05.
        spec = copy.deepcopy(POINT)
        spec["conventions"] = {"specular": "blinn"}
        out = ref.solve_problem(spec)
        s = out["steps"]
        self.assertTrue(close(s["lighting.NdotL_P"], 0.8))
        self.assertTrue(close(s["lighting.H_P"], [0.6 / math.sqrt(3.6), 0, 1.8 / math.sqrt(3.6)]))
        self.assertTrue(close(s["lighting.NdotH_P"], 3 / math.sqrt(10)))
        self.assertTrue(close(out["results"]["lighting"], 1.05))
        self.assertNotIn("lighting.R_P", s)
        self.assertNotIn("lighting.RdotV_P", s)
        # Phong instead: R = 2(0.8)(0,0,1) - (0.6,0,0.8) = (-0.6, 0, 0.8), R.V = 0.8,
        # I = 0.2 + 0.4 + 0.5*0.64 = 0.92.
        out = ref.solve_problem(POINT)
        self.assertTrue(close(out["steps"]["lighting.R_P"], [-0.6, 0, 0.8]))
        self.assertTrue(close(out["results"]["lighting"], 0.92))
        self.assertEqual(out["kinds"]["lighting.I_P"], "number")

    def test_point_components_colour_attenuation(self):
        # Point light at (3,0,4), P at the origin, eye at (0,0,5).  L = (3,0,4), d = 5,
        # L^ = (0.6,0,0.8), N.L = 0.8; f = 1/(1 + 0*5 + 25/25) = 0.5 (clamp leaves it).
        # V = (0,0,5), V^ = (0,0,1); R = (-0.6,0,0.8), R.V = 0.8, (R.V)^2 = 0.64.
        # ambient = 0.2*0.5 = 0.1 in each channel;
        # diffuse = 0.5*(1, 0.5, 0.5)*0.6*0.8 = (0.24, 0.12, 0.12);
        # specular = 0.5*(1, 0.5, 0.5)*0.4*0.64 = (0.128, 0.064, 0.064);
        # I = (0.468, 0.284, 0.284).
        spec = {"title": "t", "point": {"name": "P", "normal": [0, 0, 1], "position": [0, 0, 0]},
                "lights": [{"position": [3, 0, 4], "intensity": [1, 0.5, "1/2"]}], "ambient": 0.2,
                "eye": [0, 0, 5], "material": {"ka": 0.5, "kd": 0.6, "ks": 0.4, "n": 2},
                "components": True, "attenuation": {"a0": 1, "a1": 0, "a2": "1/25", "clamp": True}}
        out = ref.solve_problem(spec)
        s, k = out["steps"], out["kinds"]
        want = {"lighting.L_P": [3, 0, 4], "lighting.d_P": 5, "lighting.Lhat_P": [0.6, 0, 0.8],
                "lighting.f_P": 0.5, "lighting.V_P": [0, 0, 5], "lighting.Vhat_P": [0, 0, 1],
                "lighting.NdotL_P": 0.8, "lighting.R_P": [-0.6, 0, 0.8], "lighting.RdotV_P": 0.8,
                "lighting.ambient_P": [0.1, 0.1, 0.1], "lighting.diffuse_P": [0.24, 0.12, 0.12],
                "lighting.specular_P": [0.128, 0.064, 0.064], "lighting.I_P": [0.468, 0.284, 0.284]}
        for sid, value in want.items():
            self.assertTrue(close(s[sid], value), (sid, s[sid]))
        self.assertEqual(k["lighting.I_P"], "colour")
        self.assertEqual(k["lighting.diffuse_P"], "colour")
        self.assertEqual(k["lighting.Lhat_P"], "vector")
        self.assertEqual(k["lighting.d_P"], "number")
        self.assertTrue(close(out["results"]["lighting"], [0.468, 0.284, 0.284]))
        # Clamped: the lamp 1 unit above P: f = 1/(1 + 1/25) < 1 stays; with a0 = 0.5 the
        # unclamped factor 1/(0.5 + 0.04) = 1.85 is clamped to 1.
        spec["attenuation"] = {"a0": 0.5, "a1": 0, "a2": 0.04, "clamp": True}
        spec["lights"][0]["position"] = [0, 0, 1]
        self.assertEqual(ref.solve_problem(spec)["steps"]["lighting.f_P"], 1.0)
        spec["attenuation"]["clamp"] = False
        self.assertTrue(close(ref.solve_problem(spec)["steps"]["lighting.f_P"], 1 / 0.54))

    def test_triangle_point_light_and_eye(self):
        # Light and eye both at (0,0,4); all normals (0,0,1); ka 0.1, kd = ks = 0.5, n = 1,
        # I_a = 1, I_l = 10, no attenuation.
        # A = (0,0,0): L = (0,0,4), d = 4, L^ = (0,0,1), N.L = 1, R = (0,0,1), V^ = (0,0,1),
        #   R.V = 1, I_A = 0.1 + 10(0.5 + 0.5) = 10.1.
        # B = (3,0,0): L = (-3,0,4), d = 5, L^ = (-0.6,0,0.8), N.L = 0.8, R = (0.6,0,0.8),
        #   V^ = (-0.6,0,0.8), R.V = -0.36 + 0.64 = 0.28, I_B = 0.1 + 10(0.4 + 0.14) = 5.5;
        #   C likewise, I_C = 5.5.
        # Gouraud (linear): I_Q = I_R = (10.1 + 5.5)/2 = 7.8, I_P = 7.8.
        # Phong: Q = (1.5,0,0), R = (0,1.5,0), P = (0.75,0.75,0).  L = V = (-0.75,-0.75,4),
        #   d^2 = 17.125, N.L = 4/sqrt(17.125) = 0.966583, R = (0.75,0.75,4)/d,
        #   R.V = (16 - 1.125)/17.125 = 0.868613, I_P = 0.1 + 5(0.966583 + 0.868613) = 9.275980.
        # Flat: at the centroid (1,1,0): L = V = (-1,-1,4), d = sqrt(18), N.L = 4/sqrt(18)
        #   = 0.942809, R.V = 14/18 = 0.777778, I = 0.1 + 5(0.942809 + 0.777778) = 8.702936.
        out = ref.solve_problem(TRIANGLE)
        s, r = out["steps"], out["results"]
        self.assertTrue(close(s["gouraud.I_A"], 10.1))
        self.assertTrue(close(s["gouraud.d_B"], 5))
        self.assertTrue(close(s["gouraud.Lhat_B"], [-0.6, 0, 0.8]))
        self.assertTrue(close(s["gouraud.RdotV_B"], 0.28))
        self.assertTrue(close(s["gouraud.I_B"], 5.5))
        self.assertTrue(close(s["gouraud.I_C"], 5.5))
        self.assertTrue(close(r["gouraud"], 7.8))
        self.assertTrue(close(s["phong.pos_Q"], [1.5, 0, 0]))
        self.assertTrue(close(s["phong.pos_R"], [0, 1.5, 0]))
        self.assertTrue(close(s["phong.pos_P"], [0.75, 0.75, 0]))
        self.assertTrue(close(s["phong.V_P"], [-0.75, -0.75, 4]))
        self.assertTrue(close(s["phong.d_P"], math.sqrt(17.125)))
        self.assertTrue(close(s["phong.NdotL_P"], 4 / math.sqrt(17.125)))
        self.assertTrue(close(s["phong.RdotV_P"], 14.875 / 17.125))
        self.assertTrue(close(r["phong"], 0.1 + 5 * (4 / math.sqrt(17.125) + 14.875 / 17.125)))
        self.assertTrue(close(s["flat.pos_P"], [1, 1, 0]))
        self.assertTrue(close(r["flat"], 0.1 + 5 * (4 / math.sqrt(18) + 14 / 18)))
        self.assertNotIn("given.Lhat", s)
        self.assertNotIn("given.Vhat", s)
        # Under the notes' weights the intensities swap ends, but positions do not:
        # Q is still A + u(B - A).
        out = ref.solve_problem(TRIANGLE, weights="notes")
        self.assertTrue(close(out["steps"]["phong.pos_Q"], [1.5, 0, 0]))
        spec = copy.deepcopy(TRIANGLE)
        spec["point"]["edges"][0]["ratio"] = 0.25
        lin = ref.solve_problem(spec)["steps"]
        notes = ref.solve_problem(spec, weights="notes")["steps"]
        self.assertTrue(close(lin["phong.pos_Q"], notes["phong.pos_Q"]))
        self.assertTrue(close(lin["gouraud.I_Q"], 0.75 * 10.1 + 0.25 * 5.5))
        self.assertTrue(close(notes["gouraud.I_Q"], 0.25 * 10.1 + 0.75 * 5.5))

    def test_specular_none_and_light_behind(self):
        # Diffuse only: no R, no V steps; I = 0.2 + 0.5*0.8 = 0.6.
        spec = copy.deepcopy(POINT)
        spec["conventions"] = {"specular": "none"}
        del spec["material"]["ks"], spec["material"]["n"], spec["viewer"]
        out = ref.solve_problem(spec)
        self.assertEqual(set(out["steps"]), {"given.Lhat", "lighting.Nhat_P", "lighting.NdotL_P",
                                             "lighting.I_P"})
        self.assertTrue(close(out["results"]["lighting"], 0.6))
        # A second light from below: N.L2 = -1, no R/RdotV for it, and it adds nothing;
        # with components its diffuse and specular parts are 0.
        spec = copy.deepcopy(POINT)
        spec["lights"].append({"direction": [0, 0, -1], "intensity": 5})
        spec["components"] = True
        s = ref.solve_problem(spec)["steps"]
        self.assertIn("lighting.R_P@1", s)
        self.assertNotIn("lighting.R_P@2", s)
        self.assertNotIn("lighting.RdotV_P@2", s)
        self.assertEqual(s["lighting.NdotL_P@2"], -1.0)
        self.assertEqual(s["lighting.diffuse_P@2"], 0.0)
        self.assertEqual(s["lighting.specular_P@2"], 0.0)
        self.assertTrue(close(s["lighting.ambient_P"], 0.2))
        self.assertTrue(close(s["lighting.diffuse_P@1"], 0.4))
        self.assertTrue(close(s["lighting.specular_P@1"], 0.32))
        self.assertTrue(close(s["lighting.I_P"], 0.92))
        # k_s = 0: no R steps at all.
        spec = copy.deepcopy(POINT)
        spec["material"]["ks"] = 0
        self.assertNotIn("lighting.R_P", ref.solve_problem(spec)["steps"])

    def test_unnormalized_light(self):
        # Point light at (3,0,4) over P = origin, N = (0,0,1): L = (3,0,4), d = 5.
        # Right: L^ = (0.6,0,0.8), N.L = 0.8.  Mistaken: L^ = L, N.L = 4, R = 8N - L = (-3,0,4).
        spec = {"title": "t", "point": {"name": "P", "normal": [0, 0, 1], "position": [0, 0, 0]},
                "lights": [{"position": [3, 0, 4], "intensity": 1}], "ambient": 0, "eye": [0, 0, 1],
                "material": {"ka": 0, "kd": 1, "ks": 0.5, "n": 1}}
        right = ref.solve_problem(spec)["steps"]
        wrong = ref.solve_problem(spec, mistake="unnormalized-light")["steps"]
        self.assertTrue(close(right["lighting.NdotL_P"], 0.8))
        self.assertTrue(close(wrong["lighting.Lhat_P"], [3, 0, 4]))
        self.assertTrue(close(wrong["lighting.d_P"], 5))
        self.assertTrue(close(wrong["lighting.NdotL_P"], 4))
        self.assertTrue(close(wrong["lighting.R_P"], [-3, 0, 4]))
        # A light at infinity: given.Lhat is L itself.
        wrong = ref.solve_problem(POINT, mistake="unnormalized-light")["steps"]
        self.assertTrue(close(wrong["given.Lhat"], [3, 0, 4]))

    def test_displayed_carry_on_positions(self):
        # Carry displayed at 2 decimals: the centroid (1/3, 1/3, 0) is carried as 0.33.
        spec = copy.deepcopy(TRIANGLE)
        for v, p in zip(spec["vertices"], ([0, 0, 0], [1, 0, 0], [0, 1, 0])):
            v["position"] = p
        s = ref.solve_problem(spec, carry="displayed")["steps"]
        self.assertEqual(s["flat.pos_P"], [0.33, 0.33, 0.0])
        self.assertEqual(s["flat.L_P"], [-0.33, -0.33, 4.0])


class BadInputTest(unittest.TestCase):
    def bad(self, spec, pointer, words):
        with self.assertRaises(ref.BadInput) as cm:
            ref.solve_problem(spec)
        self.assertEqual(cm.exception.pointer, pointer, cm.exception.message)
        self.assertIn(words, cm.exception.message)

    def test_errors(self):
        spec = copy.deepcopy(TRIANGLE)
        del spec["vertices"][2]["position"]
        self.bad(spec, "/vertices/2", 'vertex "C" has no "position"')
        spec = copy.deepcopy(POINT)
        spec["attenuation"] = {"a0": 1, "a1": 0, "a2": 0.1}
        self.bad(spec, "/lights/0", "at infinity")
        spec = copy.deepcopy(TRIANGLE)
        spec["attenuation"] = {"a0": 1, "a1": 0}
        self.bad(spec, "/attenuation", 'missing "a2"')
        spec = copy.deepcopy(POINT)
        spec["conventions"] = {"specular": "none"}
        self.bad(spec, "/material/ks", "must be absent")
        spec = copy.deepcopy(POINT)
        spec["eye"] = [0, 0, 1]
        self.bad(spec, "/eye", "exactly one")
        spec = copy.deepcopy(POINT)
        spec["lights"][0]["position"] = [0, 0, 1]
        self.bad(spec, "/lights/0", "exactly one")
        del spec["lights"][0]["direction"]
        self.bad(spec, "/point", 'point "P" has no "position"')
        spec = copy.deepcopy(POINT)
        spec["lights"][0]["position"] = [0, 0, 1]
        del spec["lights"][0]["direction"]
        spec["point"]["position"] = [0, 0, 0]
        spec["faces"] = []
        self.bad(spec, "/faces", "single point")
        spec = copy.deepcopy(POINT)
        spec["material"]["kd"] = [0.1, 0.2]
        self.bad(spec, "/material/kd", "[r, g, b]")
        spec = copy.deepcopy(POINT)
        spec["attenuation"] = {"d": "-1", "K": 1}
        self.bad(spec, "/attenuation/d", "≥ 0")
        spec["attenuation"] = {"d": 0, "K": 0}
        self.bad(spec, "/attenuation", "d + K must be > 0")
        spec = copy.deepcopy(POINT)
        spec["conventions"] = {"specular": "Blinn"}
        self.bad(spec, "/conventions/specular", "expected")


class ColourTest(unittest.TestCase):
    """A colour problem equals solving each channel as its own problem."""

    def colour_problems(self):
        probs = []
        for path in problem_files("problems") + problem_files("problems/drafts"):
            if path.endswith("published.json"):
                continue
            spec = load(path)
            if ref.is_colour(spec):
                probs.append((os.path.basename(path), spec))
        # Every format-1 problem made colour: the lights and k_d in colour, k_a scalar.
        for path in problem_files("problems"):
            spec = load(path)
            if ref.uses_issue8(spec):
                continue
            for light in spec["lights"]:
                light["intensity"] = [light["intensity"], 0.5 * light["intensity"], 0]
            spec["material"]["kd"] = [spec["material"]["kd"], 0.3, 0.9]
            spec["ambient"] = [spec["ambient"], 2, 0.5]
            probs.append((os.path.basename(path) + " in colour", spec))
        spec = copy.deepcopy(TRIANGLE)
        spec["material"]["ks"] = [0.5, 0, 0.25]        # one channel with no highlight
        spec["components"] = True
        probs.append(("triangle in colour", spec))
        return probs

    def test_colour_is_per_channel(self):
        probs = self.colour_problems()
        self.assertGreaterEqual(len(probs), 7)
        for name, spec in probs:
            for variant in VARIANTS:
                for mistake in [None] + MISTAKES:
                    whole = ref.solve_problem(spec, mistake=mistake, **variant)
                    for c in range(3):
                        part = ref.solve_problem(channel(spec, c), mistake=mistake, extended=True,
                                                 **variant)
                        with self.subTest(problem=name, variant=variant, mistake=mistake, channel=c):
                            self.check_channel(whole, part, c)

    def check_channel(self, whole, part, c):
        for sid, value in part["steps"].items():
            self.assertIn(sid, whole["steps"])
            kind = whole["kinds"][sid]
            got = whole["steps"][sid]
            if kind == "colour":
                self.assertEqual(part["kinds"][sid], "number")
                self.assertTrue(close(got[c], value, 1e-12), (sid, got, value))
            else:
                self.assertEqual(kind, part["kinds"][sid])
                self.assertTrue(close(got, value, 1e-12), (sid, got, value))
        # The colour problem has the channel's steps, plus only the specular ones that a
        # channel with k_s = 0 drops (its specular parts, and with an eye position V and V-hat).
        for sid in set(whole["steps"]) - set(part["steps"]):
            self.assertRegex(sid, r"\.(R|RdotV|H|NdotH|V|Vhat|specular)_")
        for tech, value in part["results"].items():
            self.assertTrue(close(whole["results"][tech][c], value, 1e-12))


class FormatOneTest(unittest.TestCase):
    """On every format-1 problem, under every convention and mistake, the extended solver
    agrees with Solver: the same values on the steps both have, and the same results.
    Solver's step set lies between the extended solver's (issue 7: no R/RdotV where the
    light is behind or k_s = 0) and the same with legacy=True (format 1 before issue 7:
    always R/RdotV), so this holds before and after issue 7's change to Solver lands."""

    def test_extended_equals_solver(self):
        for path in problem_files("problems"):
            spec = load(path)
            if ref.uses_issue8(spec):  # colour, Blinn, components: only the extended solver reads them
                continue
            if spec["material"]["ks"] == 0:  # the legacy mode worked R and V-hat out even then
                continue
            conv, prec = spec.get("conventions", {}), spec.get("precision", {})
            for variant in VARIANTS:
                for mistake in [None] + [m for m in MISTAKES if m != "unnormalized-light"]:
                    args = (variant.get("weights") or conv.get("weights", "linear"),
                            variant.get("carry") or prec.get("carry", "exact"),
                            variant.get("decimals", prec.get("decimals", 2)), mistake)
                    old = ref.Solver(copy.deepcopy(spec), *args).solve()
                    legacy = ref.ExtendedSolver(ref.resolve(spec), *args, legacy=True).solve()
                    new = ref.ExtendedSolver(ref.resolve(spec), *args).solve()
                    with self.subTest(problem=os.path.basename(path), variant=variant, mistake=mistake):
                        self.assertTrue(set(new["steps"]) <= set(old["steps"]) <= set(legacy["steps"]))
                        for sid in set(legacy["steps"]) - set(new["steps"]):
                            self.assertRegex(sid, r"\.(R|RdotV)_")
                        for sid in old["steps"]:
                            self.assertTrue(close(old["steps"][sid], legacy["steps"][sid], 1e-12), sid)
                        for tech in old["results"]:
                            self.assertTrue(close(old["results"][tech], new["results"][tech], 1e-12))
                            self.assertTrue(close(old["results"][tech], legacy["results"][tech], 1e-12))


class MistakesTest(unittest.TestCase):
    """Each named mistake changes the answer on the new kinds of problem where it applies."""

    def test_mistakes_apply(self):
        point = copy.deepcopy(POINT)     # N and V not of unit length, so normalising matters
        point["point"]["normal"] = [0, 0, 2]
        point["viewer"] = [0, 1, 3]
        applies = {
            "point": (point, ["unnormalized-normal", "unnormalized-view", "unnormalized-light",
                              "missing-ambient", "reflection-sign", "missing-exponent",
                              "halfway-vector", "wrong-length"]),
        }
        blinn = copy.deepcopy(point)
        blinn["conventions"] = {"specular": "blinn"}
        applies["blinn point"] = (blinn, ["unnormalized-normal", "unnormalized-view",
                                          "unnormalized-light", "missing-ambient", "missing-exponent",
                                          "phong-for-blinn", "wrong-length"])
        tri = copy.deepcopy(TRIANGLE)      # make every mistake visible on the triangle
        tri["vertices"][1]["normal"] = [1, 0, 2]
        tri["vertices"][2]["normal"] = [0, 1, 3]
        tri["material"]["n"] = 3
        tri["lights"][0]["position"] = [2, 1, 3]
        tri["eye"] = [-1, 3, 5]
        tri["point"]["edges"][0]["ratio"] = 0.3
        # Its vertex normals are given, and its specular term is Phong's: no polygon's normal to
        # take at the vertices, and no N.H to answer with R.V.
        applies["triangle"] = (tri, [m for m in MISTAKES if m not in ("phong-for-blinn", "face-normal-at-vertices")])
        applies["rogers"] = (load(os.path.join(ROOT, "problems", "rogers-surface.json")), ["face-normal-at-vertices"])
        for name, (spec, mistakes) in applies.items():
            right = ref.solve_problem(spec)["results"]
            for mistake in mistakes:
                wrong = ref.solve_problem(spec, mistake=mistake)["results"]
                with self.subTest(problem=name, mistake=mistake):
                    self.assertTrue(any(not close(right[t], wrong[t], 1e-6) for t in right),
                                    (right, wrong))


class DraftsTest(unittest.TestCase):
    """Every draft exercise in problems/drafts/ solves under every convention and mistake, and
    gives the published values recorded in problems/drafts/published.json (only those it agrees
    with; problems/drafts/SOURCES.md has the rest and why).  A key is a step id or a technique.
    A draft that has joined problems/ keeps its published values there, under its new name."""

    def test_drafts(self):
        published = load(os.path.join(ROOT, "problems", "drafts", "published.json"))
        drafts = [p for p in problem_files("problems/drafts") if not p.endswith("published.json")]
        # A joined problem may place P on the screen: scanline_reference.py solves it.
        joined = [p for p in sorted(glob.glob(os.path.join(ROOT, "problems", "*.json")))
                  if os.path.basename(p) in published]
        self.assertGreaterEqual(len(drafts) + len(joined), 6)  # those of SOURCES.md with published values
        for path in drafts + joined:
            name = os.path.basename(path)
            spec = load(path)
            self.assertTrue(ref.uses_issue8(spec), name)
            out = scanline_reference.solve_problem(spec)
            for variant in VARIANTS:
                for mistake in MISTAKES:
                    scanline_reference.solve_problem(spec, mistake=mistake, **variant)
            for key, want in published.get(name, {}).items():
                got = out["results"][key] if key in out["results"] else out["steps"][key]
                with self.subTest(draft=name, key=key):
                    self.assertTrue(close(got, want, 5e-4), (got, want))
        self.assertTrue(set(published) <= {os.path.basename(p) for p in drafts + joined})


if __name__ == "__main__":
    unittest.main()
