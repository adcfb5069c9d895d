#!/usr/bin/env python3
"""Independent reference for shadestep problems (format 1): flat, Gouraud, Phong.

Written from the problem specification only.  Usage:
    python3 shading_reference.py PROBLEM.json [--weights linear|notes]
                                 [--carry exact|displayed] [--decimals N]
                                 [--mistake CODE]
--mistake makes one of the students' mistakes everywhere it applies (see MISTAKES).
Prints {"steps": {id: value}, "results": {technique: I}} as JSON.

No step is derived only to be thrown away: when k_s = 0 there is no specular term, so
no V-hat and no R or R.V step anywhere; where a light is behind the surface at a point (N.L <= 0) it
contributes nothing there, so that light has no R or R.V step at that point.  A student
who makes the mistake specular-behind adds the specular term anyway; its R and R.V are
then worked inside that term, at full precision, not written down as steps.

Issue 8 (exact-number expressions, colour, point lights, eye positions, a0/a1/a2
attenuation, Blinn and no specular, components, lighting at a single point, and the
mistake unnormalized-light) is solved by ExtendedSolver below; a problem that uses
none of it goes through Solver as before.  The output then also has "kinds":
{id: "number" | "vector" | "colour"}, and a colour value is [r, g, b].  A bad problem
exits 2 with one line, FILE: POINTER: MESSAGE.  See README.md for the choices made.
"""
import argparse
import json
import math
import re
import sys
from decimal import Decimal, ROUND_HALF_UP

MISTAKES = [
    "unnormalized-normal",     # a face or vertex normal not divided by its length
    "unnormalized-view",       # V not divided by its length
    "swapped-weights",         # u and 1-u interchanged in every interpolation
    "missing-ambient",         # I_a k_a left out
    "reflection-sign",         # R = L - 2(N.L)N
    "missing-exponent",        # R.V instead of (R.V)^n
    "unclamped-specular",      # a negative R.V raised to the power n, not dropped
    "halfway-vector",          # Blinn's N.H, H = (L+V)/|L+V|, in place of R.V
    "interpolated-intensity",  # Phong answered with the Gouraud value
    "no-renormalize",          # the interpolated Phong normal not renormalised
    "specular-behind",         # a light behind the surface (N.L <= 0) still adds k_s (R.V)^n
    "unnormalized-light",      # L not divided by its length (ExtendedSolver)
    "phong-for-blinn",         # Phong's R.V, R = 2(N.L)N - L, where Blinn's N.H is asked (ExtendedSolver)
    "wrong-length",            # V divided by |L|; a point light's L at a later vertex by the first vertex's d
    "face-normal-at-vertices",  # the point's own face normal taken at every vertex of Gouraud and Phong
]


def add(a, b): return [x + y for x, y in zip(a, b)]
def scale(s, a): return [s * x for x in a]
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def norm(a): return math.sqrt(dot(a, a))
def unit(a): return scale(1.0 / norm(a), a)


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


class Solver:
    def __init__(self, spec, weights, carry, decimals, mistake=None):
        self.spec, self.weights, self.decimals = spec, weights, decimals
        self.mistake = mistake
        if mistake == "swapped-weights":  # u and 1-u interchanged: the other convention
            self.weights = "notes" if weights == "linear" else "linear"
        self.displayed = carry == "displayed"
        self.steps = {}
        self.multi = len(spec.get("lights", [])) > 1

    # --- rounding and bookkeeping -------------------------------------------
    def rnd(self, v):
        """Carry a computed value: rounded to `decimals` under carry displayed."""
        if isinstance(v, list):
            return [self.rnd(x) for x in v]
        v = float(v)
        if not self.displayed:
            return v
        q = Decimal(1).scaleb(-self.decimals)
        # The decimal value to 15 significant figures, as a person working in decimals has it:
        # 3.095 is a tie that rounds up, although the nearest double is 3.09499999...
        return float(Decimal(format(v, '.15g')).quantize(q, rounding=ROUND_HALF_UP)) + 0.0

    def step(self, sid, value, computed=True):
        value = self.rnd(value) if computed else [float(x) for x in value]
        self.steps[sid] = value
        return value

    def lid(self, sid, k):
        return f"{sid}@{k + 1}" if self.multi else sid

    def interp(self, a, b, w):
        """Linear: (1-w) a + w b.  Notes: w a + (1-w) b.  Works on numbers and vectors."""
        wa, wb = (1 - w, w) if self.weights == "linear" else (w, 1 - w)
        if isinstance(a, list):
            return add(scale(wa, a), scale(wb, b))
        return wa * a + wb * b

    def to_point(self, tech, sym, values, pt, **kind):
        """The value at P from the values at the vertices.  With barycentric weights (issue 22:
        scanline_reference passes them as pt["weights"]) one step, X_P = αX_A + βX_B + γX_C,
        never swapped; else along both edges to Q and R, then along the scan line to P."""
        e1, e2 = pt["edges"]
        P, Q, R = pt["name"], e1["name"], e2["name"]
        if "weights" in pt:
            total = None
            for v, w in pt["weights"].items():
                term = scale(w, values[v]) if isinstance(values[v], list) else w * values[v]
                total = term if total is None else (add(total, term) if isinstance(term, list) else total + term)
            return self.step(f"{tech}.{sym}_{P}", total, **kind)
        q = self.step(f"{tech}.{sym}_{Q}", self.interp(values[e1["from"]], values[e1["to"]], e1["ratio"]), **kind)
        r = self.step(f"{tech}.{sym}_{R}", self.interp(values[e2["from"]], values[e2["to"]], e2["ratio"]), **kind)
        return self.step(f"{tech}.{sym}_{P}", self.interp(q, r, pt["span_ratio"]), **kind)

    # --- geometry -------------------------------------------------------------
    def face_normal(self, name):
        face = next(f for f in self.spec["faces"] if f["name"] == name)
        if "normal" in face:
            return [float(x) for x in face["normal"]]
        if "plane" in face:
            return [float(x) for x in face["plane"][:3]]
        pts = face["vertices"]            # Newell: sum of P_i x P_{i+1}, cyclic
        n = [0.0, 0.0, 0.0]
        for i in range(len(pts)):
            n = add(n, cross(pts[i], pts[(i + 1) % len(pts)]))
        return self.rnd(n)                # a computed step: carried

    def vertex_normal_sum(self, name):
        vert = next(v for v in self.spec["vertices"] if v["name"] == name)
        if "normal" in vert:
            return [float(x) for x in vert["normal"]], False
        unit_sum = self.spec.get("conventions", {}).get("vertex_normals", "sum") == "unit-sum"
        # face-normal-at-vertices: the student takes the normal of P's own polygon, alone, at
        # each vertex where several polygons meet (and that polygon is one of them).
        own = self.spec.get("point", {}).get("face")
        if self.mistake == "face-normal-at-vertices" and len(vert["faces"]) > 1 and own in vert["faces"]:
            n = self.face_normal(own)
            return (self.rnd(unit(n)) if unit_sum else n), True
        total = [0.0, 0.0, 0.0]
        for f in vert["faces"]:
            n = self.face_normal(f)
            total = add(total, self.rnd(unit(n)) if unit_sum else n)
        return total, True

    # --- illumination model -------------------------------------------------
    def illuminate(self, tech, x, nhat):
        s, m = self.spec, self.spec["material"]
        att = s.get("attenuation", {})
        divisor = float(att.get("d", 0)) + float(att.get("K", 1))
        total = float(s["ambient"]) * m["ka"]
        for k, light in enumerate(s["lights"]):
            L = self.Lhat[k]
            ndl = self.step(self.lid(f"{tech}.NdotL_{x}", k), dot(nhat, L))
            behind = ndl <= 0             # the light is behind the surface here
            diffuse = 0.0 if behind else m["kd"] * ndl
            # No specular term: none at all when k_s = 0, none from a light behind the
            # surface (unless the student keeps it).  Then R and R.V are not derived.
            if m["ks"] == 0 or (behind and self.mistake != "specular-behind"):
                total += light["intensity"] / divisor * diffuse
                continue
            r = add(scale(2 * ndl, nhat), scale(-1, L))
            if self.mistake == "reflection-sign":      # R = L - 2(N.L)N
                r = scale(-1, r)
            if behind:                                 # specular-behind: kept, R and R.V inside it
                rdv = dot(r, self.Vhat)
            else:
                r = self.step(self.lid(f"{tech}.R_{x}", k), r)
                if self.mistake == "halfway-vector":   # Blinn: N.H, H = (L+V)/|L+V|
                    h = self.rnd(unit(add(L, self.Vhat)))  # H is written down, so carried like a step
                    rdv = self.step(self.lid(f"{tech}.RdotV_{x}", k), dot(nhat, h))
                else:
                    rdv = self.step(self.lid(f"{tech}.RdotV_{x}", k), dot(r, self.Vhat))
            power = rdv if self.mistake == "missing-exponent" else rdv ** m["n"]
            keep = rdv >= 0 or self.mistake == "unclamped-specular"
            spec_term = m["ks"] * power if keep else 0.0
            total += light["intensity"] / divisor * (diffuse + spec_term)
        if self.mistake == "missing-ambient":
            total -= float(s["ambient"]) * m["ka"]
        return self.step(f"{tech}.I_{x}", total)

    def unit_view(self, v):
        """V-hat as the student works it: V/|V|, V itself (unnormalized-view), or V divided by the
        length of the first light's direction at infinity (wrong-length: |L| reused for V)."""
        if self.mistake == "unnormalized-view":
            return v
        if self.mistake == "wrong-length":
            directions = [l["direction"] for l in self.spec.get("lights", []) if "direction" in l]
            if directions:
                return scale(1.0 / norm(directions[0]), v)
        return unit(v)

    # --- techniques ---------------------------------------------------------
    def solve(self):
        s, pt = self.spec, self.spec["point"]
        e1, e2 = pt["edges"]
        P, Q, R = pt["name"], e1["name"], e2["name"]
        u1, u2, t = e1["ratio"], e2["ratio"], pt["span_ratio"]
        self.Lhat = [self.step(self.lid("given.Lhat", k), unit(l["direction"]))
                     for k, l in enumerate(s["lights"])]
        viewer = [float(x) for x in s["viewer"]]
        self.Vhat = None  # with k_s = 0 nothing reads the eye, so V-hat is not derived either
        if s["material"]["ks"] != 0:
            self.Vhat = self.step("given.Vhat", self.unit_view(viewer))
        techniques = s.get("techniques", ["flat", "gouraud", "phong"])
        names = []
        for v in (e1["from"], e1["to"], e2["from"], e2["to"]):
            if v not in names:
                names.append(v)
        results = {}

        if "flat" in techniques:
            n = self.face_normal(pt["face"])
            n = self.step(f"flat.N_{P}", n if self.mistake == "unnormalized-normal" else unit(n))
            results["flat"] = self.illuminate("flat", P, n)

        if "gouraud" in techniques or "phong" in techniques:
            nhat = {}
            for x in names:
                nx, computed = self.vertex_normal_sum(x)
                nx = self.step(f"gouraud.N_{x}", nx, computed)
                nhat[x] = self.rnd(nx if self.mistake == "unnormalized-normal" else unit(nx))
                if "gouraud" in techniques:
                    self.step(f"gouraud.Nhat_{x}", nhat[x])

        if "gouraud" in techniques:
            i = {x: self.illuminate("gouraud", x, nhat[x]) for x in names}
            results["gouraud"] = self.to_point("gouraud", "I", i, pt)

        if "phong" in techniques:
            for x in names:
                self.step(f"phong.Nhat_{x}", nhat[x])
            np_ = self.to_point("phong", "N", nhat, pt)
            n = self.step(f"phong.Nhat_{P}", np_ if self.mistake == "no-renormalize" else unit(np_))
            if self.mistake == "interpolated-intensity" and "gouraud" in techniques:
                results["phong"] = self.step(f"phong.I_{P}", results["gouraud"])  # the Gouraud value
            else:
                results["phong"] = self.illuminate("phong", P, n)

        if "gouraud" not in techniques:   # N_X was only a helper for Phong
            for x in names:
                self.steps.pop(f"gouraud.N_{x}", None)
        return {"steps": self.steps, "results": results}


# =============================================================================
# Issue 8: exact numbers, colour, point lights and eye positions, a0/a1/a2
# attenuation, Blinn-Phong and no specular, components, lighting at one point,
# and the mistake unnormalized-light.  Written from the issue's text alone; the
# choices it leaves open are listed in README.md.  Format-1 problems that use
# none of this still go through Solver above, unchanged.
# =============================================================================

class BadInput(Exception):
    """A bad problem file: exit 2 with one line, FILE: POINTER: MESSAGE."""

    def __init__(self, pointer, message):
        super().__init__(f"{pointer}: {message}")
        self.pointer, self.message = pointer, message


# --- exact numbers: a small expression grammar, parsed here, never eval'd ----
#   sum   := term (('+' | '-') term)*
#   term  := unary (('*' | '/') unary)*
#   unary := ('+' | '-') unary | power
#   power := atom ('^' unary)?              right-associative: 2^3^2 = 2^9
#   atom  := NUMBER | 'pi' | '(' sum ')' | 'sqrt' '(' sum ')'
#          | ('sin' | 'cos' | 'tan') '(' sum ('deg' | '°')? ')'   (degrees)
# So -2^2 = -4 and 2^-1 = 0.5, as a lecturer reads them.
_TOKEN = re.compile(r"\s*(?:(?P<num>\d+(?:\.\d*)?|\.\d+)|(?P<name>[A-Za-z_][A-Za-z_0-9]*)"
                    r"|(?P<op>[-+*/^()°]))")
_FUNCTIONS = ("sqrt", "sin", "cos", "tan")


def _tokens(text):
    pos, out = 0, []
    while True:
        while pos < len(text) and text[pos].isspace():
            pos += 1
        if pos == len(text):
            return out
        m = _TOKEN.match(text, pos)
        if not m:
            raise ValueError(f"unexpected character {text[pos]!r}")
        kind = m.lastgroup
        out.append((kind, m.group(kind)))
        pos = m.end()


def _sin_deg(deg):
    """sin of an angle in degrees, exact where a lecturer's table is (0, ±1/2, ±1)."""
    if float(deg).is_integer() and int(deg) % 30 == 0:
        exact = {0: 0.0, 30: 0.5, 90: 1.0, 150: 0.5, 180: 0.0, 210: -0.5, 270: -1.0, 330: -0.5}
        r = int(deg) % 360
        if r in exact:
            return exact[r]
    return math.sin(math.radians(deg))


def _trig(name, deg):
    if name == "sin":
        return _sin_deg(deg)
    if name == "cos":
        return _sin_deg(deg + 90)
    c = _sin_deg(deg + 90)
    if c == 0.0:
        raise ValueError(f"tan({_fmt(deg)}°) is undefined")
    if float(deg).is_integer() and int(deg) % 45 == 0 and int(deg) % 90 != 0:
        return 1.0 if int(deg) % 180 == 45 else -1.0
    return _sin_deg(deg) / c


def _fmt(x):
    return format(x, "g")


class _Parser:
    def __init__(self, text):
        self.toks, self.i = _tokens(text), 0

    def peek(self):
        return self.toks[self.i] if self.i < len(self.toks) else (None, None)

    def take(self, value=None):
        tok = self.peek()
        if tok[0] is None:
            raise ValueError("unexpected end of expression" if value is None
                             else f"expected {value!r} at the end")
        if value is not None and tok[1] != value:
            raise ValueError(f"expected {value!r}, got {tok[1]!r}")
        self.i += 1
        return tok

    def parse(self):
        if not self.toks:
            raise ValueError("empty expression")
        v = self.sum()
        kind, text = self.peek()
        if text in ("deg", "°"):
            raise ValueError(f"unexpected {text!r}: a trailing deg or ° is allowed only inside sin, cos or tan")
        if kind is not None:
            raise ValueError(f"unexpected {text!r} after a complete expression (a product needs *)")
        return v

    def sum(self):
        v = self.term()
        while self.peek()[1] in ("+", "-"):
            op = self.take()[1]
            w = self.term()
            v = v + w if op == "+" else v - w
        return v

    def term(self):
        v = self.unary()
        while self.peek()[1] in ("*", "/"):
            op = self.take()[1]
            w = self.unary()
            if op == "*":
                v = v * w
            elif w == 0:
                raise ValueError("division by zero")
            else:
                v = v / w
        return v

    def unary(self):
        if self.peek()[1] in ("+", "-"):
            return -self.unary() if self.take()[1] == "-" else self.unary()
        return self.power()

    def power(self):
        base = self.atom()
        if self.peek()[1] != "^":
            return base
        self.take()
        exp = self.unary()
        if base == 0 and exp < 0:
            raise ValueError("division by zero")
        if base < 0 and not float(exp).is_integer():
            raise ValueError(f"({_fmt(base)})^{_fmt(exp)} is not a real number")
        try:
            return float(base) ** exp
        except OverflowError:
            raise ValueError("number too large") from None

    def atom(self):
        kind, text = self.take()
        if kind == "num":
            return float(text)
        if text == "(":
            v = self.sum()
            self.take(")")
            return v
        if kind == "name":
            if text == "pi":
                return math.pi
            if text in _FUNCTIONS:
                self.take("(")
                arg = self.sum()
                if self.peek()[1] in ("deg", "°"):
                    if text == "sqrt":
                        raise ValueError("sqrt takes a number, not an angle")
                    self.take()
                self.take(")")
                if text == "sqrt":
                    if arg < 0:
                        raise ValueError(f"sqrt({_fmt(arg)}) of a negative number")
                    return math.sqrt(arg)
                return _trig(text, arg)
            raise ValueError(f"unknown name {text!r}")
        raise ValueError(f"unexpected {text!r}")


def evaluate(text):
    """The value of an exact-number expression such as '1/sqrt(3)' or 'cos(60)'.
    Raises ValueError with a one-line reason for a malformed expression, an unknown
    name or a division by zero."""
    v = _Parser(text).parse()
    if not math.isfinite(v):
        raise ValueError("number too large")
    return float(v)


# --- reading the numbers of a problem ---------------------------------------
def _number(value, ptr, minimum=None):
    if isinstance(value, bool) or not isinstance(value, (int, float, str)):
        raise BadInput(ptr, f"expected a number or an expression, got {json.dumps(value)}")
    if isinstance(value, str):
        try:
            value = evaluate(value)
        except ValueError as err:
            raise BadInput(ptr, f"bad expression {json.dumps(value)}: {err}") from None
    value = float(value)
    if minimum is not None and value < minimum:
        raise BadInput(ptr, f"expected a number ≥ {minimum}, got {_fmt(value)}")
    return value


def _vector(value, ptr, size=3):
    if not isinstance(value, list) or len(value) != size:
        raise BadInput(ptr, f"expected {size} numbers, got {json.dumps(value)}")
    return [_number(x, f"{ptr}/{i}") for i, x in enumerate(value)]


def _colour_or_number(value, ptr):
    """A number, or [r, g, b], each ≥ 0."""
    if isinstance(value, list):
        if len(value) != 3:
            raise BadInput(ptr, f"expected a number or [r, g, b], got {json.dumps(value)}")
        return [_number(x, f"{ptr}/{i}", 0) for i, x in enumerate(value)]
    return _number(value, ptr, 0)


def resolve(spec):
    """A copy of the problem with every number (or expression) read into a float;
    colour triples stay lists.  Checks the additions of issue 8."""
    s = json.loads(json.dumps(spec))
    for i, f in enumerate(s.get("faces", [])):
        if "normal" in f:
            f["normal"] = _vector(f["normal"], f"/faces/{i}/normal")
        if "plane" in f:
            f["plane"] = _vector(f["plane"], f"/faces/{i}/plane", 4)
        if "vertices" in f:
            f["vertices"] = [_corner(s, p, f"/faces/{i}/vertices/{j}") for j, p in enumerate(f["vertices"])]
    for i, v in enumerate(s.get("vertices", [])):
        for key in ("normal", "position"):
            if key in v:
                v[key] = _vector(v[key], f"/vertices/{i}/{key}")
        if "intensity" in v:
            v["intensity"] = _colour_or_number(v["intensity"], f"/vertices/{i}/intensity")
    for i, light in enumerate(s.get("lights", [])):
        kinds = [k for k in ("direction", "position") if k in light]
        if len(kinds) != 1:
            raise BadInput(f"/lights/{i}", 'a light has exactly one of "direction" (at infinity) '
                           'and "position" (a point light)')
        light[kinds[0]] = _vector(light[kinds[0]], f"/lights/{i}/{kinds[0]}")
        light["intensity"] = _colour_or_number(light["intensity"], f"/lights/{i}/intensity")
    if "ambient" in s:
        s["ambient"] = _colour_or_number(s["ambient"], "/ambient")
    for key in ("viewer", "eye"):
        if key in s:
            s[key] = _vector(s[key], f"/{key}")
    m = s.get("material", {})
    for key in ("ka", "kd", "ks"):
        if key in m:
            m[key] = _colour_or_number(m[key], f"/material/{key}")
    if "n" in m:
        m["n"] = _number(m["n"], "/material/n", 0)
    att = s.get("attenuation")
    if att is not None:
        for key in ("d", "K", "a0", "a1", "a2"):
            if key in att:
                att[key] = _number(att[key], f"/attenuation/{key}", 0)
    pt = s["point"]
    for i, e in enumerate(pt.get("edges", [])):
        e["ratio"] = _number(e["ratio"], f"/point/edges/{i}/ratio")
    if "span_ratio" in pt:
        pt["span_ratio"] = _number(pt["span_ratio"], "/point/span_ratio")
    for key in ("normal", "position"):
        if key in pt:
            pt[key] = _vector(pt[key], f"/point/{key}")
    _check_issue8(s)
    return s


def _given_intensities(s):
    """Whether the vertices carry their intensities ("intensity"), given in place of being lit."""
    return any("intensity" in v for v in s.get("vertices", []))


def _lit(s):
    """Whether anything is lit: not when the vertices' intensities are given and Gouraud alone is asked."""
    return not _given_intensities(s) or "flat" in s.get("techniques", ["gouraud"])


def _check_given_intensities(s):
    """Given intensities: every vertex has one and nothing else of faces/normal; Phong has no
    normals to interpolate; flat needs what it always needs; unlit, the illumination keys are absent."""
    for i, v in enumerate(s["vertices"]):
        if "intensity" not in v:
            raise BadInput(f"/vertices/{i}", 'every vertex has its "intensity" given, or none does')
        if "faces" in v or "normal" in v:
            raise BadInput(f"/vertices/{i}", 'a vertex has one of "faces", "normal" and "intensity"')
    techniques = s.get("techniques", ["gouraud"])
    if "phong" in techniques:
        raise BadInput(f"/techniques/{techniques.index('phong')}", "Phong shading needs normals at the vertices")
    if "flat" in techniques:
        for key in ("faces", "lights", "ambient", "material"):
            if key not in s:
                raise BadInput(f"/techniques/{techniques.index('flat')}", f'flat shading needs "{key}"')
        return False
    for key in ("lights", "ambient", "material", "viewer", "eye", "attenuation", "components"):
        if key in s:
            raise BadInput(f"/{key}", f'nothing is lit, so "{key}" is not read')
    return True


def _corner(s, corner, ptr):
    """A face's corner: a point [x, y, z], or (issue 22) a vertex's name, which stands for its position."""
    if not isinstance(corner, str):
        return _vector(corner, ptr)
    for i, v in enumerate(s.get("vertices", [])):
        if v.get("name") == corner:
            if "position" not in v:
                raise BadInput(ptr, f'vertex "{corner}" has no "position" for the corner')
            return _vector(v["position"], f"/vertices/{i}/position")
    raise BadInput(ptr, f'no vertex is named "{corner}"')


def _check_issue8(s):
    if _given_intensities(s) and _check_given_intensities(s):
        return                                   # nothing is lit: no light, eye or material to check
    conv, m = s.get("conventions", {}), s["material"]
    specular = conv.get("specular", "phong")
    if specular not in ("phong", "blinn", "none"):
        raise BadInput("/conventions/specular",
                       f'expected "phong", "blinn" or "none", got {json.dumps(specular)}')
    views = [k for k in ("viewer", "eye") if k in s]
    if len(views) > 1:
        raise BadInput("/eye", 'give exactly one of "viewer" (a direction) and "eye" (a position)')
    if specular == "none":
        for key in ("ks", "n"):
            if key in m:
                raise BadInput(f"/material/{key}", f'"{key}" must be absent when conventions.specular is "none"')
    else:
        if not views:
            raise BadInput("", 'missing "viewer" (a direction) or "eye" (a position)')
        for key in ("ks", "n"):
            if key not in m:
                raise BadInput("/material", f'missing "{key}"')
    att = s.get("attenuation")
    if att is not None:
        poly = [k for k in ("a0", "a1", "a2") if k in att]
        if poly:
            for key in ("d", "K"):
                if key in att:
                    raise BadInput(f"/attenuation/{key}", 'use either {"d", "K"} or {"a0", "a1", "a2"}, not both')
            for key in ("a0", "a1", "a2"):
                if key not in att:
                    raise BadInput("/attenuation", f'missing "{key}"')
            for i, light in enumerate(s["lights"]):
                if "position" not in light:
                    raise BadInput(f"/lights/{i}", "attenuation a0, a1, a2 needs the distance to the light, "
                                   "but this light is at infinity; give it a \"position\"")
        elif "clamp" in att:
            raise BadInput("/attenuation/clamp", '"clamp" goes with a0, a1, a2')
        elif float(att.get("d", 0)) + float(att.get("K", 1)) <= 0:
            raise BadInput("/attenuation", "d + K must be > 0")
        if "clamp" in att and not isinstance(att["clamp"], bool):
            raise BadInput("/attenuation/clamp", f"expected true or false, got {json.dumps(att['clamp'])}")
    pt = s["point"]
    needs = _needs_positions(s)
    if "normal" in pt:                           # lighting at a single point
        for key in ("faces", "vertices", "techniques"):
            if key in s:
                raise BadInput(f"/{key}", f'a problem about a single point has no "{key}"')
        for key in ("face", "edges", "span_ratio"):
            if key in pt:
                raise BadInput(f"/point/{key}", f'a single point with a "normal" has no "{key}"')
        if needs and "position" not in pt:
            raise BadInput("/point", f'point "{pt["name"]}" has no "position"; it is needed because {needs}')
    elif needs:
        index = {v["name"]: i for i, v in enumerate(s["vertices"])}
        for e in pt["edges"]:
            for x in (e["from"], e["to"]):
                if x in index and "position" not in s["vertices"][index[x]]:
                    raise BadInput(f"/vertices/{index[x]}",
                                   f'vertex "{x}" has no "position"; it is needed because {needs}')


def _needs_positions(s):
    """Why the points need positions (a reason in words), or '' when they do not."""
    if any("position" in light for light in s.get("lights", [])):
        return "the problem has a point light"
    if "eye" in s and s.get("conventions", {}).get("specular", "phong") != "none":
        return "the problem has an eye position"
    return ""


def uses_issue8(spec):
    """Whether the problem uses anything issue 8 added (else it is plain format 1)."""
    def has_string(x):
        if isinstance(x, str):
            return True
        if isinstance(x, list):
            return any(has_string(y) for y in x)
        return False
    m, pt = spec.get("material", {}), spec.get("point", {})
    numeric = [spec.get("ambient"), spec.get("viewer"), list(m.values()), pt.get("span_ratio"),
               [e.get("ratio") for e in pt.get("edges", [])],
               [l.get("intensity") for l in spec.get("lights", [])],
               [l.get("direction") for l in spec.get("lights", [])],
               [f.get(k) for f in spec.get("faces", []) for k in ("normal", "plane", "vertices")],
               [v.get("normal") for v in spec.get("vertices", [])],
               list(spec.get("attenuation", {}).values())]
    colour = [spec.get("ambient"), m.get("ka"), m.get("kd"), m.get("ks")] + \
             [l.get("intensity") for l in spec.get("lights", [])]
    return (has_string(numeric) or any(isinstance(c, list) for c in colour)
            or any("position" in l for l in spec.get("lights", [])) or "eye" in spec
            or any("position" in v for v in spec.get("vertices", []))
            or any(k in spec.get("attenuation", {}) for k in ("a0", "a1", "a2", "clamp"))
            or "specular" in spec.get("conventions", {}) or "components" in spec
            or "normal" in pt or "position" in pt
            or any("intensity" in v for v in spec.get("vertices", [])))


def is_colour(spec):
    m = spec.get("material", {})
    return any(isinstance(x, list) for x in
               [spec.get("ambient"), m.get("ka"), m.get("kd"), m.get("ks")] +
               [l["intensity"] for l in spec.get("lights", [])] +
               [v.get("intensity") for v in spec.get("vertices", [])])


def sub(a, b): return [x - y for x, y in zip(a, b)]


def cmul(*xs):
    """Product of numbers and [r, g, b] triples; a number applies to every channel."""
    if not any(isinstance(x, list) for x in xs):
        out = 1.0
        for x in xs:
            out *= x
        return out
    out = [1.0, 1.0, 1.0]
    for x in xs:
        out = [o * (x[c] if isinstance(x, list) else x) for c, o in enumerate(out)]
    return out


def cadd(a, b):
    if isinstance(a, list) or isinstance(b, list):
        a = a if isinstance(a, list) else [a] * 3
        b = b if isinstance(b, list) else [b] * 3
        return [x + y for x, y in zip(a, b)]
    return a + b


def all_zero(x):
    return all(c == 0 for c in x) if isinstance(x, list) else x == 0


class ExtendedSolver(Solver):
    """Format 1 and issue 8.  `legacy` keeps format 1's step set exactly (R and R·V
    are written even where the light is behind or k_s = 0); it exists to test this
    solver against Solver on the format-1 problems."""

    def __init__(self, spec, weights, carry, decimals, mistake=None, legacy=False):
        super().__init__(spec, weights, carry, decimals, mistake)
        self.kinds = {}
        self.legacy = legacy
        self.colour = is_colour(spec)
        self.ikind = "colour" if self.colour else "number"
        self.specular = spec.get("conventions", {}).get("specular", "phong")
        self.components = spec.get("components", False) is True
        self.positions = bool(_needs_positions(spec)) if "lights" in spec else False
        att = spec.get("attenuation", {})
        self.poly = "a0" in att
        self.divisor = None if self.poly else float(att.get("d", 0)) + float(att.get("K", 1))
        self.vertex = {v["name"]: v for v in spec.get("vertices", [])}
        self.first_distance = {}  # wrong-length: per light, the distance at the first vertex lit

    def step(self, sid, value, computed=True, kind=None):
        if kind == "colour" and not isinstance(value, list):
            value = [value] * 3                   # a colour problem: every intensity is [r, g, b]
        value = super().step(sid, value, computed)
        self.kinds[sid] = kind or ("vector" if isinstance(value, list) else "number")
        return value

    # --- the illumination model at one point --------------------------------
    def view_at(self, tech, x, pos):
        if "eye" not in self.spec:
            return self.Vhat
        v = self.step(f"{tech}.V_{x}", sub(self.spec["eye"], pos))
        return self.step(f"{tech}.Vhat_{x}", self.unit_view(v))

    def light_vector_at(self, tech, x, k, pos):
        """L̂ at x for light k, and the distance d (None for a light at infinity)."""
        light = self.spec["lights"][k]
        if "position" not in light:
            return self.Lhat[k], None
        L = self.step(self.lid(f"{tech}.L_{x}", k), sub(light["position"], pos))
        d = self.step(self.lid(f"{tech}.d_{x}", k), norm(L))
        if self.mistake == "unnormalized-light":
            return self.step(self.lid(f"{tech}.Lhat_{x}", k), L), d
        if self.mistake == "wrong-length" and tech == "gouraud":
            # The distance worked out at the first vertex lit, used again at each later one.
            first = self.first_distance.setdefault(k, d)
            return self.step(self.lid(f"{tech}.Lhat_{x}", k), scale(1.0 / first, L)), d
        return self.step(self.lid(f"{tech}.Lhat_{x}", k), scale(1.0 / d, L)), d

    def light_scale(self, tech, x, k, d):
        """I_l f: the light's intensity times its attenuation factor, as (I_l, f or 1/(d+K))."""
        intensity = self.spec["lights"][k]["intensity"]
        if not self.poly:
            return intensity, None
        att = self.spec["attenuation"]
        denom = att["a0"] + att["a1"] * d + att["a2"] * d * d
        if denom <= 0:
            raise BadInput("/attenuation", f"a0 + a1 d + a2 d² = {_fmt(denom)} at {x}: the factor is undefined")
        f = 1.0 / denom
        if att.get("clamp", False):
            f = min(1.0, f)
        return intensity, self.step(self.lid(f"{tech}.f_{x}", k), f)

    def scaled(self, intensity, f, term):
        """I_l/(d+K) · term (format 1's grouping) or I_l f · term."""
        if f is None:
            return cmul([i / self.divisor for i in intensity] if isinstance(intensity, list)
                        else intensity / self.divisor, term)
        return cmul(intensity, f, term)

    def specular_power(self, rdv):
        """(R̂·V̂)^n or (N̂·Ĥ)^n, with the clamping and its mistakes; None means 0."""
        n = self.spec["material"]["n"]
        if rdv < 0 and self.mistake != "unclamped-specular":
            return None
        if self.mistake == "missing-exponent":
            return rdv
        if rdv < 0 and not float(n).is_integer():
            return None                           # not a real number: no such hand calculation
        return rdv ** n

    def model_at(self, tech, x, nhat, pos=None):
        s, m = self.spec, self.spec["material"]
        ks = m.get("ks", 0)
        specular_on = self.specular != "none" and not all_zero(ks)
        vhat = self.view_at(tech, x, pos) if specular_on or self.legacy else None  # nothing reads V otherwise
        ambient = cmul(s["ambient"], m["ka"])
        if self.components:
            ambient = self.step(f"{tech}.ambient_{x}", ambient, kind=self.ikind)
        total = ambient
        for k in range(len(s["lights"])):
            lhat, d = self.light_vector_at(tech, x, k, pos)
            intensity, f = self.light_scale(tech, x, k, d)
            ndl = self.step(self.lid(f"{tech}.NdotL_{x}", k), dot(nhat, lhat))
            behind = ndl <= 0
            power = None
            if (specular_on and not behind) or self.legacy:
                power = self.specular_power(self.specular_dot(tech, x, k, nhat, lhat, ndl, vhat))
            if behind:                            # no diffuse, no specular
                diffuse = specular = cmul(0.0, intensity)
            else:
                kd_term, ks_term = cmul(m["kd"], ndl), cmul(ks, power if power is not None else 0.0)
                diffuse = self.scaled(intensity, f, kd_term)
                specular = self.scaled(intensity, f, ks_term)
                both = self.scaled(intensity, f, cadd(kd_term, ks_term))
            if self.components:
                diffuse = self.step(self.lid(f"{tech}.diffuse_{x}", k), diffuse, kind=self.ikind)
                if specular_on:                   # no specular term at all: no step for it
                    specular = self.step(self.lid(f"{tech}.specular_{x}", k), specular, kind=self.ikind)
                total = cadd(total, cadd(diffuse, specular))
            elif not behind:
                total = cadd(total, both)
        if self.mistake == "missing-ambient":
            total = cadd(total, cmul(-1.0, ambient))
        return self.step(f"{tech}.I_{x}", total, kind=self.ikind)

    def specular_dot(self, tech, x, k, nhat, lhat, ndl, vhat):
        """R̂ and R̂·V̂ (Phong) or Ĥ and N̂·Ĥ (Blinn) as steps; returns the dot product."""
        if self.specular == "blinn":
            h = self.step(self.lid(f"{tech}.H_{x}", k), unit(add(lhat, vhat)))
            if self.mistake == "phong-for-blinn":  # H written down, then Phong's R and R.V used instead
                r = self.step(self.lid(f"{tech}.R_{x}", k), add(scale(2 * ndl, nhat), scale(-1, lhat)))
                return self.step(self.lid(f"{tech}.NdotH_{x}", k), dot(r, vhat))
            return self.step(self.lid(f"{tech}.NdotH_{x}", k), dot(nhat, h))
        r = add(scale(2 * ndl, nhat), scale(-1, lhat))
        if self.mistake == "reflection-sign":     # R = L - 2(N.L)N
            r = scale(-1, r)
        r = self.step(self.lid(f"{tech}.R_{x}", k), r)
        if self.mistake == "halfway-vector":      # Blinn's N.H in place of R.V
            h = self.rnd(unit(add(lhat, vhat)))
            return self.step(self.lid(f"{tech}.RdotV_{x}", k), dot(nhat, h))
        return self.step(self.lid(f"{tech}.RdotV_{x}", k), dot(r, vhat))

    # --- the derivation -----------------------------------------------------
    def given(self):
        s = self.spec
        self.Lhat = {}
        for k, light in enumerate(s.get("lights", [])):
            if "direction" in light:
                d = light["direction"]
                self.Lhat[k] = self.step(self.lid("given.Lhat", k),
                                         d if self.mistake == "unnormalized-light" else unit(d))
        self.Vhat = None
        ks = s.get("material", {}).get("ks", 0)
        no_specular = all(c == 0 for c in ks) if isinstance(ks, list) else ks == 0
        if self.specular != "none" and "viewer" in s and not no_specular:  # nothing reads V-hat otherwise
            viewer = s["viewer"]
            self.Vhat = self.step("given.Vhat", self.unit_view(viewer))

    def position(self, x):
        return self.vertex[x]["position"] if self.positions else None

    def solve(self):
        self.given()
        pt = self.spec["point"]
        if "normal" in pt:
            return self.solve_point(pt)
        return self.solve_polygon(pt)

    def solve_point(self, pt):
        P, n = pt["name"], pt["normal"]
        nhat = self.step(f"lighting.Nhat_{P}", n if self.mistake == "unnormalized-normal" else unit(n))
        result = self.model_at("lighting", P, nhat, pt.get("position"))
        return {"steps": self.steps, "results": {"lighting": result}}

    def solve_polygon(self, pt):
        s = self.spec
        e1, e2 = pt["edges"]
        P, Q, R = pt["name"], e1["name"], e2["name"]
        u1, u2, t = e1["ratio"], e2["ratio"], pt["span_ratio"]
        techniques = s.get("techniques", ["gouraud"] if _given_intensities(s) else ["flat", "gouraud", "phong"])
        names = []
        for v in (e1["from"], e1["to"], e2["from"], e2["to"]):
            if v not in names:
                names.append(v)
        results = {}

        if "flat" in techniques:
            n = self.face_normal(pt["face"])
            n = self.step(f"flat.N_{P}", n if self.mistake == "unnormalized-normal" else unit(n))
            centroid = None
            if self.positions:                    # the model once, at the centroid of the edges' vertices
                total = [0.0, 0.0, 0.0]
                for x in names:
                    total = add(total, self.position(x))
                centroid = self.step(f"flat.pos_{P}", scale(1.0 / len(names), total))
            results["flat"] = self.model_at("flat", P, n, centroid)

        given = {x: self.vertex[x]["intensity"] for x in names if "intensity" in self.vertex[x]}
        if given:                                 # intensities given in place of being lit: data, no step
            given = {x: [v] * 3 if self.colour and not isinstance(v, list) else v for x, v in given.items()}
        elif "gouraud" in techniques or "phong" in techniques:
            nhat = {}
            for x in names:
                nx, computed = self.vertex_normal_sum(x)
                nx = self.step(f"gouraud.N_{x}", nx, computed)
                nhat[x] = self.rnd(nx if self.mistake == "unnormalized-normal" else unit(nx))
                if "gouraud" in techniques:
                    self.step(f"gouraud.Nhat_{x}", nhat[x])

        if "gouraud" in techniques:
            i = given or {x: self.model_at("gouraud", x, nhat[x], self.position(x)) for x in names}
            results["gouraud"] = self.to_point("gouraud", "I", i, pt, kind=self.ikind)

        if "phong" in techniques:
            for x in names:
                self.step(f"phong.Nhat_{x}", nhat[x])
            np_ = self.to_point("phong", "N", nhat, pt)
            n = self.step(f"phong.Nhat_{P}", np_ if self.mistake == "no-renormalize" else unit(np_))
            pos = None
            if self.positions and "weights" in pt:  # p_P = αp_A + βp_B + γp_C, one step too
                pos = self.step(f"phong.pos_{P}", [sum(w * self.position(v)[c] for v, w in pt["weights"].items())
                                                   for c in range(3)])
            elif self.positions:                  # Q = A + u(B - A) and P = Q + t(R - Q), whatever the weights
                def along(a, b, w):
                    return add(a, scale(w, sub(b, a)))
                pq = self.step(f"phong.pos_{Q}", along(self.position(e1["from"]), self.position(e1["to"]), u1))
                pr = self.step(f"phong.pos_{R}", along(self.position(e2["from"]), self.position(e2["to"]), u2))
                pos = self.step(f"phong.pos_{P}", along(pq, pr, t))
            if self.mistake == "interpolated-intensity" and "gouraud" in techniques:
                results["phong"] = self.step(f"phong.I_{P}", results["gouraud"], kind=self.ikind)
            else:
                results["phong"] = self.model_at("phong", P, n, pos)

        if "gouraud" not in techniques:   # N_X was only a helper for Phong
            for x in names:
                self.steps.pop(f"gouraud.N_{x}", None)
                self.kinds.pop(f"gouraud.N_{x}", None)
        return {"steps": self.steps, "results": results}


def kinds_of(result):
    """What kind each step's value is, for a format-1 derivation: vector or number."""
    return {k: "vector" if isinstance(v, list) else "number" for k, v in result["steps"].items()}


def solve_problem(spec, weights=None, carry=None, decimals=None, mistake=None, extended=None):
    """Solve a problem (format 1 or issue 8).  Returns {"steps", "results", "kinds"};
    raises BadInput for a bad problem.  `extended` forces the issue-8 solver (True) or
    leaves the choice to what the problem uses (None)."""
    conv, prec = spec.get("conventions", {}), spec.get("precision", {})
    args = (weights or conv.get("weights", "linear"), carry or prec.get("carry", "exact"),
            decimals if decimals is not None else prec.get("decimals", 2), mistake)
    if extended is None:
        extended = uses_issue8(spec) or mistake == "unnormalized-light"
    if not extended:
        out = Solver(spec, *args).solve()
        out["kinds"] = kinds_of(out)
        return out
    solver = ExtendedSolver(resolve(spec), *args)
    try:
        out = solver.solve()
    except ZeroDivisionError:
        raise BadInput("", "a zero vector cannot be normalised (a light or the eye at the lit point, "
                       "a zero normal, or L̂ + V̂ = 0)") from None
    out["kinds"] = dict(solver.kinds)
    return out


def solve_file(path, weights=None, carry=None, decimals=None, mistake=None):
    """The problem file solved; the arguments given override its conventions and precision."""
    with open(path) as fh:
        spec = json.load(fh)
    return solve_problem(spec, weights, carry, decimals, mistake)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("problem")
    ap.add_argument("--weights", choices=["linear", "notes"])
    ap.add_argument("--carry", choices=["exact", "displayed"])
    ap.add_argument("--decimals", type=int)
    ap.add_argument("--mistake", choices=MISTAKES)
    a = ap.parse_args(argv)
    with open(a.problem) as fh:
        spec = json.load(fh)
    try:
        out = solve_problem(spec, a.weights, a.carry, a.decimals, a.mistake)
    except BadInput as err:
        print(f"{a.problem}: {err.pointer or '/'}: {err.message}", file=sys.stderr)
        sys.exit(2)
    json.dump(out, sys.stdout, indent=2)
    print()


if __name__ == "__main__":
    main()
