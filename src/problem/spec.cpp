#include "problem/spec.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <unordered_set>

#include "problem/error.h"
#include "problem/json_reader.h"
#include "problem/limits.h"
#include "problem/suggest.h"
#include "problem/technique_info.h"
#include "text/quote.h"
#include "text/statement_math.h"
#include "text/utf8.h"

namespace shadestep {

namespace {

// The one of items named name: by the index when it knows it, else by search.
template <typename T>
const T& named(const std::vector<T>& items, const std::unordered_map<std::string, size_t>& at, const std::string& name,
               const char* what) {
  if (const auto it = at.find(name); it != at.end() && it->second < items.size() && items[it->second].name == name) {
    return items[it->second];
  }
  for (const auto& item : items) {
    if (item.name == name) return item;
  }
  throw std::logic_error(std::string("no ") + what + " " + name);
}

}  // namespace

const Face& Problem::face(const std::string& name) const { return named(faces, face_at, name, "face"); }

const Vertex& Problem::vertex(const std::string& name) const { return named(vertices, vertex_at, name, "vertex"); }

void Problem::index_names() {
  constexpr size_t kFew = 32;  // an exercise's faces and vertices are searched, a mesh's indexed
  face_at.clear();
  vertex_at.clear();
  if (faces.size() > kFew) {
    for (size_t i = 0; i < faces.size(); ++i) face_at.emplace(faces[i].name, i);
  }
  if (vertices.size() > kFew) {
    for (size_t i = 0; i < vertices.size(); ++i) vertex_at.emplace(vertices[i].name, i);
  }
}

std::vector<std::string> Problem::edge_vertices(const SamplePoint& s) const {
  std::vector<std::string> out;
  if (s.normal) return out;
  for (const auto& e : s.edges) {
    for (const auto& v : {e.from, e.to}) {
      if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
    }
  }
  return out;
}

std::vector<std::string> Problem::edge_vertices() const {
  if (points.size() < 2) return edge_vertices(point);
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const auto& s : points) {
    for (const auto& v : edge_vertices(s)) {
      if (seen.insert(v).second) out.push_back(v);
    }
  }
  return out;
}

bool Problem::colour() const {
  bool any = ambient.kind == ValueKind::Colour || material.ka.kind == ValueKind::Colour ||
             material.kd.kind == ValueKind::Colour || material.ks.kind == ValueKind::Colour;
  for (const auto& l : lights) any = any || l.intensity.kind == ValueKind::Colour;
  for (const auto& v : vertices) any = any || (v.intensity && v.intensity->kind == ValueKind::Colour);
  return any;
}

bool Problem::has_specular() const {
  if (specular == Specular::None) return false;
  for (int i = 0; i < material.ks.size(); ++i) {
    if (material.ks[i] > 0) return true;
  }
  return false;
}

std::string Problem::needs_positions() const {
  for (const auto& l : lights) {
    if (!l.at_infinity()) return "the problem has a point light";
  }
  if (eye && specular != Specular::None) return "the problem has an eye position";
  return "";
}

const WrittenNumber* Problem::written_at(const std::string& pointer) const {
  const auto it = written.find(pointer);
  return it == written.end() ? nullptr : &it->second;
}

bool Problem::has_expression(const std::string& pointer) const {
  const std::string inside = pointer + "/";
  for (const auto& [key, number] : written) {
    if (!number.plain && (key == pointer || key.compare(0, inside.size(), inside) == 0)) return true;
  }
  return false;
}

namespace {

constexpr size_t kMaxNameLength = 32;     // characters (code points), not bytes
constexpr size_t kMaxLights = 16;         // each light adds steps at every lit point
constexpr double kMinAttenuation = 1e-6;  // the least d + K
const std::vector<std::string> kPointKeys{"name",   "normal",      "position", "face",       "edges",    "span_ratio",
                                          "screen", "barycentric", "centroid", "edge_names", "scanlines"};

// A face, vertex or point name. It becomes part of step ids such as gouraud.NdotL_A@2,
// so it may not hold the "." and "@" that separate their parts.
std::string read_name(const JsonReader& r) {
  const std::string s = r.at("name").string();
  if (s.empty() || utf8_length(s) > kMaxNameLength) {
    r.at("name").expected(fmt::format("a name of 1 to {} characters", kMaxNameLength));
  }
  for (unsigned char c : s) {
    if (c < 0x20 || c == 0x7f) r.at("name").fail("a name may not contain control characters");
  }
  if (s.find_first_of("@.") != std::string::npos) {
    r.at("name").fail("a name may not contain \"@\" or \".\" (they separate the parts of a step id)");
  }
  return s;
}

// A name used as a reference: it must be one of `known`.
// The names a reference may name (the faces', or the vertices'): looked up by hash, as a mesh
// of thousands of faces names them again and again; kept in order, for "did you mean".
class KnownNames {
 public:
  void add(const std::string& name) {
    list_.push_back(name);
    if (!set_.empty()) {
      set_.insert(name);
    } else if (list_.size() > kFew) {  // a mesh: from here on, by hash
      set_.insert(list_.begin(), list_.end());
    }
  }
  bool has(const std::string& name) const {
    return set_.empty() ? std::find(list_.begin(), list_.end(), name) != list_.end() : set_.count(name) > 0;
  }
  const std::vector<std::string>& list() const { return list_; }

 private:
  static constexpr size_t kFew = 32;  // an exercise's faces: searched, nothing more made
  std::vector<std::string> list_;
  std::unordered_set<std::string> set_;
};

std::string read_reference(const JsonReader& r, const KnownNames& known, const std::string& kind) {
  const std::string s = r.string();
  if (!known.has(s)) r.fail(fmt::format("no {} is named {}{}", kind, quote(s), did_you_mean(s, known.list())));
  return s;
}

// Newell's Σ P_i × P_(i+1): twice the vector area, zero for a degenerate polygon (refused at vs).
Vec3 newell_normal(const std::vector<Vec3>& corners, const JsonReader& vs) {
  Vec3 newell{};
  for (size_t i = 0; i < corners.size(); ++i) newell = newell + cross(corners[i], corners[(i + 1) % corners.size()]);
  if (length(newell) < 1e-9) vs.fail("the points enclose no area, so they define no normal");
  return newell;
}

Face read_face(const JsonReader& r) {
  r.require_object({"name", "normal", "plane", "vertices"});
  Face f;
  f.name = read_name(r);
  f.pointer = r.pointer();
  const int routes = r.has("normal") + r.has("plane") + r.has("vertices");
  if (routes != 1) r.fail("a face needs exactly one of \"normal\", \"plane\" or \"vertices\"");
  if (r.has("normal")) {
    f.given = Face::Given::Normal;
    f.normal = r.at("normal").nonzero_vec3();
  } else if (r.has("plane")) {
    f.given = Face::Given::Plane;
    const auto p = r.at("plane").numbers(4);
    f.normal = {p[0], p[1], p[2]};
    f.plane_d = p[3];
    if (length(f.normal) < 1e-9) r.at("plane").fail("the plane's normal (a, b, c) has length 0");
  } else {
    f.given = Face::Given::Vertices;
    const JsonReader vs = r.at("vertices");
    const size_t n = vs.array_size(3, "an array of at least 3 points [x, y, z], or of at least 3 vertex names");
    if (n > kMaxCorners) vs.fail(fmt::format("{} points; a face has at most {}", n, kMaxCorners));
    const bool by_name = vs.at(size_t{0}).value().is_string();  // their positions are read with the vertices
    for (size_t i = 0; i < n; ++i) {
      if (vs.at(i).value().is_string() != by_name) {
        vs.at(i).fail("give every corner as a point [x, y, z], or every corner as a vertex's name, not a mix");
      }
      if (by_name)
        f.corner_vertices.push_back(vs.at(i).string());
      else
        f.corners.push_back(vs.at(i).vec3());
    }
    if (!by_name) f.normal = newell_normal(f.corners, vs);
  }
  return f;
}

// A face whose corners are named vertices ("vertices": ["A", "B", "C"]) takes their positions,
// each once; then its normal by Newell's method, as for corners given as points.
void take_corner_positions(const JsonReader& root, Problem& p, const KnownNames& vertex_names) {
  for (size_t k = 0; k < p.faces.size(); ++k) {
    Face& f = p.faces[k];
    if (f.corner_vertices.empty()) continue;
    const JsonReader vs = root.at("faces").at(k).at("vertices");
    for (size_t i = 0; i < f.corner_vertices.size(); ++i) {
      const std::string& name = read_reference(vs.at(i), vertex_names, "vertex");
      if (std::find(f.corner_vertices.begin(), f.corner_vertices.begin() + static_cast<std::ptrdiff_t>(i), name) !=
          f.corner_vertices.begin() + static_cast<std::ptrdiff_t>(i)) {
        vs.at(i).fail(fmt::format("vertex {} is a corner of polygon {} twice", quote(name), quote(f.name)));
      }
      const Vertex& v = p.vertex(name);
      if (!v.position) {
        vs.at(i).fail(fmt::format("vertex {} has no \"position\", which polygon {} takes for its corner", quote(name),
                                  quote(f.name)));
      }
      f.corners.push_back(*v.position);
    }
    f.normal = newell_normal(f.corners, vs);
  }
}

// An intensity or a coefficient: a number ≥ 0, or one per channel, [r, g, b].
Value intensity(const JsonReader& r) {
  const std::string what = "a number ≥ 0 or a colour [r, g, b] of numbers ≥ 0";
  if (r.holds_number()) return Value::number(r.number_at_least(0, what));
  if (!r.value().is_array() || r.value().size() != 3) r.expected(what);
  Vec3 rgb;
  for (int i = 0; i < 3; ++i) rgb[i] = r.at(static_cast<size_t>(i)).number_at_least(0, what);
  return Value::colour(rgb);
}

// The elements of an array of at least min_size and at most max_size (limits.h) `kind`.
std::vector<JsonReader> items(const JsonReader& r, size_t min_size, const std::string& what, size_t max_size,
                              const std::string& kind) {
  const size_t n = r.array_size(min_size, what);
  if (n > max_size) r.fail(fmt::format("{} {}; at most {} are read", n, kind, max_size));
  std::vector<JsonReader> out;
  for (size_t i = 0; i < n; ++i) out.push_back(r.at(i));
  return out;
}

// The names of Q and R for a point placed by its coordinates or weights: "edge_names", or Q
// and R (Q1 and R1, Q2 and R2, … for the points of "points"). Like every name they are unique.
std::array<std::string, 2> edge_point_names(const JsonReader& pt, const Problem& p, const SamplePoint& s,
                                            std::optional<size_t> index) {
  const std::string n = index ? std::to_string(*index + 1) : "";
  std::array<std::string, 2> names{"Q" + n, "R" + n};
  if (pt.has("edge_names")) {
    const JsonReader en = pt.at("edge_names");
    if (!en.value().is_array() || en.value().size() != 2) en.expected("two names [Q, R]");
    for (size_t i = 0; i < 2; ++i) {
      names[i] = en.at(i).string();
      if (names[i].empty() || utf8_length(names[i]) > kMaxNameLength ||
          names[i].find_first_of("@.") != std::string::npos) {
        en.at(i).expected(fmt::format("a name of 1 to {} characters, without \"@\" or \".\"", kMaxNameLength));
      }
    }
  }
  for (size_t i = 0; i < 2; ++i) {
    bool taken = names[i] == s.name || (i == 1 && names[1] == names[0]);
    for (const auto& f : p.faces) taken = taken || f.name == names[i];
    for (const auto& v : p.vertices) taken = taken || v.name == names[i];
    if (taken) {
      const JsonReader at = pt.has("edge_names") ? pt.at("edge_names").at(i) : pt;
      at.fail(fmt::format("the edge point would be named {}, which is taken; name Q and R with \"edge_names\"",
                          quote(names[i])));
    }
  }
  return names;
}

// The three vertices a "screen" or "barycentric" object names, each a vertex of the problem,
// in the order of "vertices"; `extra` is the one other key allowed (P's own name, in screen).
std::array<std::string, 3> three_vertices(const JsonReader& r, const Problem& p, const std::string& extra) {
  std::vector<std::string> names, known;
  for (const auto& v : p.vertices) known.push_back(v.name);
  if (!r.value().is_object()) r.expected("an object");
  for (const auto& [key, value] : r.value().items()) {
    if (key == extra) continue;
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      r.at(key).fail(fmt::format("no vertex is named {}{}", quote(key), did_you_mean(key, known)));
    }
  }
  for (const auto& v : p.vertices) {
    if (r.has(v.name)) names.push_back(v.name);
  }
  if (names.size() != 3) r.fail(fmt::format("expected three vertices of the triangle, got {}", names.size()));
  return {names[0], names[1], names[2]};
}

// "scanlines": {"from": y0, "to": y1}, two whole numbers, each a scan line that meets the
// triangle (from its lowest y, lo, to its highest, hi), as tests/reference/README.md sets out.
void read_scanlines(const JsonReader& r, double lo, double hi, SamplePoint& s) {
  r.require_object({"from", "to"});
  int ends[2];
  for (int i = 0; i < 2; ++i) {
    const JsonReader y = r.at(i == 0 ? "from" : "to").plain();
    const json& v = y.value();
    if (!v.is_number() || std::floor(v.get<double>()) != v.get<double>() || std::fabs(v.get<double>()) > 1e9) {
      y.expected("a scan line, a whole number y");
    }
    const double at = v.get<double>();
    if (at < lo - 1e-9 || at > hi + 1e-9) {
      y.fail(fmt::format("the scan line y = {} does not meet the triangle, which runs from y = {} to {}", at, lo, hi));
    }
    ends[i] = static_cast<int>(at);
  }
  s.scanlines = ScanLines{ends[0], ends[1], r.pointer()};
}

// P placed by its screen coordinates: the scan line through it, the two edges it meets, Q on
// the left one and R on the right, and the ratios, as tests/reference/README.md sets out.
void place_on_screen(const JsonReader& pt, const Problem& p, SamplePoint& s, std::optional<size_t> index) {
  const JsonReader sc = pt.at("screen");
  s.triangle = three_vertices(sc, p, s.name);
  for (size_t i = 0; i < 3; ++i) {
    const auto c = sc.at(s.triangle[i]).numbers(2);
    s.screen[i] = {c[0], c[1]};
  }
  const auto c = sc.at(s.name).numbers(2);
  s.screen_P = {c[0], c[1]};
  using P2 = std::array<double, 2>;
  auto sub = [](P2 a, P2 b) { return P2{a[0] - b[0], a[1] - b[1]}; };
  auto len = [](P2 a) { return std::hypot(a[0], a[1]); };
  const P2 ab = sub(s.screen[1], s.screen[0]), ac = sub(s.screen[2], s.screen[0]);
  if (std::fabs(ab[0] * ac[1] - ab[1] * ac[0]) <= 1e-12 * len(ab) * len(ac)) {
    sc.fail("the three vertices are in one line (or two coincide), so they make no triangle");
  }
  // From the top: T, M, B; equal heights leftmost first.
  std::array<size_t, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return s.screen[a][1] != s.screen[b][1] ? s.screen[a][1] > s.screen[b][1] : s.screen[a][0] < s.screen[b][0];
  });
  const size_t T = order[0], M = order[1], B = order[2];
  const double y = s.screen_P[1];
  const JsonReader at_P = sc.at(s.name);
  auto outside = [&] {
    at_P.fail(fmt::format("{} at ({}, {}) lies outside the triangle {}{}{}", s.name, s.screen_P[0], y, s.triangle[0],
                          s.triangle[1], s.triangle[2]));
  };
  if (y > s.screen[T][1] + 1e-9 || y < s.screen[B][1] - 1e-9) outside();
  // The scan line of the middle vertex belongs to the upper part; a horizontal edge is never one of the two.
  const bool upper = s.screen[T][1] > s.screen[M][1] && y >= s.screen[M][1];
  std::array<std::array<size_t, 2>, 2> edges = upper ? std::array<std::array<size_t, 2>, 2>{{{T, M}, {T, B}}}
                                                     : std::array<std::array<size_t, 2>, 2>{{{M, B}, {T, B}}};
  // Left and right in the middle of the two edges' common heights, where they are apart.
  const double lo = std::max(s.screen[edges[0][1]][1], s.screen[edges[1][1]][1]);
  const double hi = std::min(s.screen[edges[0][0]][1], s.screen[edges[1][0]][1]);
  auto x_at = [&](const std::array<size_t, 2>& e, double at) {
    const P2 u = s.screen[e[0]], l = s.screen[e[1]];
    return u[0] + (u[1] - at) / (u[1] - l[1]) * (l[0] - u[0]);
  };
  if (x_at(edges[0], (lo + hi) / 2) > x_at(edges[1], (lo + hi) / 2)) std::swap(edges[0], edges[1]);
  const auto names = edge_point_names(pt, p, s, index);
  double x[2];
  for (size_t i = 0; i < 2; ++i) {
    const P2 u = s.screen[edges[i][0]], l = s.screen[edges[i][1]];
    const double ratio = std::clamp((u[1] - y) / (u[1] - l[1]), 0.0, 1.0);
    x[i] = u[0] + ratio * (l[0] - u[0]);
    s.edges[i] = {names[i], s.triangle[edges[i][0]], s.triangle[edges[i][1]], ratio, sc.pointer()};
  }
  if (s.screen_P[0] < x[0] - 1e-9 || s.screen_P[0] > x[1] + 1e-9) outside();
  s.span_ratio = x[1] > x[0] ? std::clamp((s.screen_P[0] - x[0]) / (x[1] - x[0]), 0.0, 1.0) : 0;
  s.placement = Placement::Screen;
  if (pt.has("scanlines")) read_scanlines(pt.at("scanlines"), s.screen[B][1], s.screen[T][1], s);
}

// P = αA + βB + γC: the scan line through P parallel to BC meets AB at Q and AC at R, with
// AQ/AB = AR/AC = β + γ and QP/QR = γ/(β + γ); A is the first of the three in "vertices".
void place_by_weights(const JsonReader& pt, const Problem& p, SamplePoint& s, std::optional<size_t> index) {
  if (pt.has("centroid")) {
    const JsonReader c = pt.at("centroid");
    if (!c.value().is_boolean() || !c.value().get<bool>()) c.expected("true");
    if (p.vertices.size() != 3) {
      c.fail(fmt::format("the centroid is of a triangle, and the problem has {} vertices", p.vertices.size()));
    }
    for (size_t i = 0; i < 3; ++i) s.triangle[i] = p.vertices[i].name;
    s.barycentric = {1.0 / 3, 1.0 / 3, 1.0 / 3};
  } else {
    const JsonReader w = pt.at("barycentric");
    s.triangle = three_vertices(w, p, "");
    double sum = 0;
    for (size_t i = 0; i < 3; ++i) {
      s.barycentric[i] = w.at(s.triangle[i]).number_at_least(0, "a weight ≥ 0");
      sum += s.barycentric[i];
    }
    if (std::fabs(sum - 1) > 1e-9) w.fail(fmt::format("the weights add up to {}, not 1", sum));
  }
  const auto names = edge_point_names(pt, p, s, index);
  const double bc = s.barycentric[1] + s.barycentric[2];
  const std::string pointer = pt.pointer() + (pt.has("centroid") ? "/centroid" : "/barycentric");
  s.edges[0] = {names[0], s.triangle[0], s.triangle[1], bc, pointer};
  s.edges[1] = {names[1], s.triangle[0], s.triangle[2], bc, pointer};
  s.span_ratio = bc > 0 ? s.barycentric[2] / bc : 0;
  s.placement = Placement::Barycentric;
}

void place_point(const JsonReader& pt, const Problem& p, SamplePoint& s, std::optional<size_t> index) {
  if (pt.has("screen"))
    place_on_screen(pt, p, s, index);
  else
    place_by_weights(pt, p, s, index);
}

// Every face, vertex, point and edge-point name, each once: claim() fails at the second.
class Names {
 public:
  // `hint` follows the message: how to rename a name the file did not write.
  void claim(const JsonReader& at, const std::string& name, const std::string& hint = "") {
    const auto [it, added] = first_.emplace(name, at.pointer());
    if (added) return;
    const bool across = it->second.rfind("/points/", 0) == 0;  // say where, among many points
    at.fail(fmt::format("the name {} is used twice{}{}", quote(name), across ? " (first at " + it->second + ")" : "",
                        hint));
  }

 private:
  std::map<std::string, std::string> first_;  // each name, and the pointer of its first use
};

// One point: the single point with its own normal, or a point on the polygon, given by
// "edges" or placed by "screen", "barycentric" or "centroid". index is its place in
// "points" (none for "point").
SamplePoint read_point(const JsonReader& pt, const Problem& p, bool single, std::optional<size_t> index,
                       const KnownNames& face_names, const KnownNames& vertex_names, Names& names) {
  pt.require_object(kPointKeys);
  SamplePoint s;
  s.pointer = pt.pointer();
  s.name = read_name(pt);
  names.claim(pt.at("name"), s.name);
  if (single) {
    for (const char* key :
         {"face", "edges", "span_ratio", "screen", "barycentric", "centroid", "edge_names", "scanlines"}) {
      if (pt.has(key))
        pt.at(key).fail(
            fmt::format("a single point with a \"normal\" lies on no polygon, so leave {} out", quote(key)));
    }
    s.normal = pt.at("normal").nonzero_vec3();
    if (pt.has("position")) s.position = pt.at("position").vec3();
    return s;
  }
  if (index && pt.has("normal")) {
    pt.at("normal").fail(
        "the points of \"points\" lie on the polygon; the light at a single point with its own "
        "normal is asked with \"point\"");
  }
  if (pt.has("position")) {
    pt.at("position").fail("a point on a polygon is placed by its ratios; give the vertices their positions instead");
  }
  const int forms = pt.has("edges") + pt.has("screen") + pt.has("barycentric") + pt.has("centroid");
  if (forms != 1) {
    pt.fail(
        "a point on a polygon needs exactly one of \"edges\" (with \"span_ratio\"), \"screen\", "
        "\"barycentric\" or \"centroid\"");
  }
  if (pt.has("scanlines") && !pt.has("screen"))
    pt.at("scanlines").fail("scan lines need the triangle in \"screen\" coordinates");
  const bool flat = std::find(p.techniques.begin(), p.techniques.end(), Technique::Flat) != p.techniques.end();
  // Format 1 names P's polygon; given intensities need none unless flat shading lights it.
  if (pt.has("face") || flat || (pt.has("edges") && !p.given_intensities())) {
    s.face = read_reference(pt.at("face"), face_names, "face");
  }
  if (!pt.has("edges")) {
    if (pt.has("span_ratio")) {
      pt.at("span_ratio").fail("\"span_ratio\" goes with \"edges\"; here the ratios follow from where P is");
    }
    place_point(pt, p, s, index);
    for (size_t i = 0; i < 2; ++i) {
      if (pt.has("edge_names"))
        names.claim(pt.at("edge_names").at(i), s.edges[i].name);
      else
        names.claim(pt, s.edges[i].name, "; name Q and R with \"edge_names\"");
    }
    return s;
  }
  if (pt.has("edge_names")) pt.at("edge_names").fail("the edge points are named in \"edges\" itself");
  const JsonReader edges = pt.at("edges");
  if (!edges.value().is_array() || edges.value().size() != 2) edges.expected("an array of two edge points");
  for (size_t i = 0; i < 2; ++i) {
    const JsonReader er = edges.at(i);
    er.require_object({"name", "from", "to", "ratio"});
    EdgePoint& e = s.edges[i];
    e.name = read_name(er);
    names.claim(er.at("name"), e.name);
    e.from = read_reference(er.at("from"), vertex_names, "vertex");
    e.to = read_reference(er.at("to"), vertex_names, "vertex");
    if (e.from == e.to) er.at("to").fail("an edge needs two different vertices");
    e.ratio = er.at("ratio").number_between(0, 1, "a ratio from 0 to 1");
    e.pointer = er.pointer();
  }
  s.span_ratio = pt.at("span_ratio").number_between(0, 1, "a ratio from 0 to 1");
  return s;
}

// The value of the word r holds, one of the words of `choices` (else an InputError lists them).
template <typename E>
E read_choice(const JsonReader& r, const Choices<E>& choices) {
  std::vector<std::string> words;
  words.reserve(choices.size());
  for (const auto& c : choices) words.push_back(c.first);
  const std::string word = r.choice(words);
  for (const auto& [w, e] : choices) {
    if (w == word) return e;
  }
  throw std::logic_error("a choice that is none of its words");
}

// "conventions", read once with the command line's words: the specular term, the weights
// and the vertex normals.
void read_conventions(const JsonReader& c, Problem& p) {
  if (c.has("specular")) p.specular = read_choice(c.at("specular"), kSpecularWords);
  c.require_object({"weights", "vertex_normals", "specular"});
  if (c.has("weights")) p.weights = read_choice(c.at("weights"), kWeightsWords);
  if (c.has("vertex_normals")) p.vertex_normals = read_choice(c.at("vertex_normals"), kVertexNormalsWords);
}

// A vertex has one place on the screen: every point given by "screen" must put it there.
void require_one_screen(const std::vector<SamplePoint>& points, const JsonReader& list) {
  std::map<std::string, std::pair<std::array<double, 2>, std::string>> placed;  // where, and by which point
  for (size_t i = 0; i < points.size(); ++i) {
    const SamplePoint& s = points[i];
    if (s.placement != Placement::Screen) continue;
    for (size_t k = 0; k < 3; ++k) {
      const auto [it, added] = placed.emplace(s.triangle[k], std::make_pair(s.screen[k], s.pointer));
      if (added || it->second.first == s.screen[k]) continue;
      list.at(i)
          .at("screen")
          .at(s.triangle[k])
          .fail(fmt::format("vertex {} is at ({}, {}) here but at ({}, {}) in {}: one surface has one screen",
                            s.triangle[k], s.screen[k][0], s.screen[k][1], it->second.first[0], it->second.first[1],
                            it->second.second));
    }
  }
}

// The light at a single point: a point with its own normal, and no polygon at all. Whether
// the problem is one; a point that is neither fails here.
bool read_single_point(const JsonReader& root) {
  const bool single = root.has("point") && root.at("point").has("normal");
  if (single) {
    for (const char* key : {"faces", "vertices", "techniques"}) {
      if (root.has(key)) {
        root.at(key).fail(fmt::format("a single point with a \"normal\" has no polygon, so leave {} out", quote(key)));
      }
    }
  } else if (root.has("point") && root.at("point").value().is_object() && !root.at("point").has("face") &&
             !root.at("point").has("edges") && !root.at("point").has("screen") &&
             !root.at("point").has("barycentric") && !root.at("point").has("centroid")) {
    root.at("point").require_object(kPointKeys);  // a misspelt "normal" is named as such
    root.at("point").fail(
        "a point needs a \"normal\" (the light at a single point), or \"edges\", \"screen\", \"barycentric\" or "
        "\"centroid\" (a point on a polygon)");
  }
  return single;
}

// "faces": each polygon; their names, for the vertices to refer to.
KnownNames read_faces(const JsonReader& root, Problem& p, Names& names) {
  KnownNames face_names;
  size_t corners = 0;
  for (const auto& fr : items(root.at("faces"), 1, "an array of at least one face", kMaxFaces, "faces")) {
    p.faces.push_back(read_face(fr));
    corners += fr.has("vertices") ? fr.at("vertices").array_size(0, "") : 0;
    if (corners > kMaxCornersInAll) {
      fr.at("vertices")
          .fail(fmt::format("the faces up to here have {} corners; at most {} are read in all", corners,
                            kMaxCornersInAll));
    }
    names.claim(fr.at("name"), p.faces.back().name);
    face_names.add(p.faces.back().name);
  }
  return face_names;
}

Vertex read_vertex(const JsonReader& vr, const KnownNames& face_names, Names& names) {
  vr.require_object({"name", "faces", "normal", "intensity", "position"});
  Vertex v;
  v.name = read_name(vr);
  v.pointer = vr.pointer();
  names.claim(vr.at("name"), v.name);
  if (vr.has("faces") + vr.has("normal") + vr.has("intensity") != 1) {
    vr.fail("a vertex needs exactly one of \"faces\", \"normal\" or \"intensity\" (given in place of being lit)");
  }
  if (vr.has("intensity")) {
    v.intensity = intensity(vr.at("intensity"));
  } else if (vr.has("normal")) {
    v.normal = vr.at("normal").nonzero_vec3();
  } else {
    const JsonReader fs = vr.at("faces");
    KnownNames listed;
    for (const auto& f : items(fs, 1, "an array of the names of the faces that meet there", kMaxFaces, "faces")) {
      const std::string name = read_reference(f, face_names, "face");
      if (listed.has(name)) f.fail(fmt::format("face {} is listed twice", quote(name)));
      listed.add(name);
      v.faces.push_back(name);
    }
  }
  if (vr.has("position")) v.position = vr.at("position").vec3();
  return v;
}

// "vertices": each vertex, by its normal or the faces that meet there; their names.
KnownNames read_vertices(const JsonReader& root, Problem& p, const KnownNames& face_names, Names& names) {
  KnownNames vertex_names;
  for (const auto& vr : items(root.at("vertices"), 1, "an array of vertices", kMaxVertices, "vertices")) {
    p.vertices.push_back(read_vertex(vr, face_names, names));
    vertex_names.add(p.vertices.back().name);
    // Given intensities or lit vertices, not both: an interpolation never mixes the two.
    const bool given = p.vertices.back().intensity.has_value();
    if (given != p.vertices.front().intensity.has_value()) {
      vr.fail(fmt::format(
          "vertex {} has {} \"intensity\" but vertex {} has {}: give every vertex its intensity, or none",
          quote(p.vertices.back().name), given ? "an" : "no", quote(p.vertices.front().name), given ? "none" : "one"));
    }
  }
  return vertex_names;
}

void read_lights(const JsonReader& root, Problem& p) {
  const JsonReader lights = root.at("lights");
  if (lights.value().is_array() && lights.value().size() > kMaxLights) {
    lights.fail(fmt::format("more than {} lights; an exercise needs a few", kMaxLights));
  }
  for (const auto& lr : items(lights, 1, "an array of at least one light", kMaxLights, "lights")) {
    lr.require_object({"direction", "position", "intensity"});
    if (lr.has("direction") == lr.has("position")) {
      lr.fail("a light needs exactly one of \"direction\" (a light at infinity) or \"position\" (a point light)");
    }
    Light l;
    if (lr.has("direction"))
      l.direction = lr.at("direction").nonzero_vec3();
    else
      l.position = lr.at("position").vec3();
    l.intensity = intensity(lr.at("intensity"));
    l.pointer = lr.pointer();
    p.lights.push_back(l);
  }
}

void read_eye(const JsonReader& root, Problem& p) {
  const bool specular = p.specular != Specular::None;
  // The eye: a direction (at infinity) or a position, and neither only without a specular term.
  if (root.has("viewer") && root.has("eye")) {
    root.at("eye").fail("give the eye's direction (\"viewer\") or its position (\"eye\"), not both");
  }
  if (root.has("viewer"))
    p.viewer = root.at("viewer").nonzero_vec3();
  else if (root.has("eye"))
    p.eye = root.at("eye").vec3();
  else if (specular)
    root.fail("missing required key \"viewer\" (the direction of the eye) or \"eye\" (its position)");
}

// The material's constants: k_s and n only with a specular term.
void read_material(const JsonReader& root, Problem& p) {
  const bool specular = p.specular != Specular::None;
  const JsonReader m = root.at("material");
  m.require_object({"ka", "kd", "ks", "n"});
  if (!specular) {
    for (const char* key : {"ks", "n"}) {
      if (m.has(key)) m.at(key).fail("there is no specular term (\"specular\": \"none\"), so leave this out");
    }
  }
  p.material = {intensity(m.at("ka")), intensity(m.at("kd")), specular ? intensity(m.at("ks")) : Value::number(0),
                specular ? m.at("n").number_at_least(0, "a number ≥ 0") : 0};
}

void read_components(const JsonReader& c, Problem& p) {
  if (!c.value().is_boolean()) c.expected("true or false");
  p.components = c.value().get<bool>();
}

// "attenuation": the notes' d and K, or the factor 1/(a0 + a1 d + a2 d²) of point lights.
void read_attenuation(const JsonReader& a, Problem& p) {
  a.require_object({"d", "K", "a0", "a1", "a2", "clamp"});
  const bool notes = a.has("d") || a.has("K");
  const bool distance = a.has("a0") || a.has("a1") || a.has("a2") || a.has("clamp");
  if (notes && distance) {
    a.fail("use either the notes' {\"d\", \"K\"} or {\"a0\", \"a1\", \"a2\"}, not both");
  }
  if (distance) {
    p.attenuation.form = Attenuation::Form::Distance;
    p.attenuation.a0 = a.at("a0").number_at_least(0, "a number ≥ 0");
    p.attenuation.a1 = a.at("a1").number_at_least(0, "a number ≥ 0");
    p.attenuation.a2 = a.at("a2").number_at_least(0, "a number ≥ 0");
    if (a.has("clamp")) {
      const JsonReader c = a.at("clamp");
      if (!c.value().is_boolean()) c.expected("true or false");
      p.attenuation.clamp = c.value().get<bool>();
    }
    if (p.attenuation.a0 + p.attenuation.a1 + p.attenuation.a2 <= 0) {
      a.fail("a0, a1 and a2 are all 0, so the factor 1/(a0 + a1 d + a2 d²) is undefined");
    }
    // The factor needs the distance to the light, which a light at infinity does not have.
    for (const auto& l : p.lights) {
      if (l.at_infinity()) {
        throw InputError(p.file, l.pointer,
                         "attenuation by a0, a1 and a2 needs the distance to the light, but this light is at "
                         "infinity; give it a \"position\"");
      }
    }
  } else {
    p.attenuation.form = Attenuation::Form::Notes;  // given, if only as {}: written as the notes write it
    if (a.has("d")) p.attenuation.d = a.at("d").number_at_least(0, "a number ≥ 0");
    if (a.has("K")) p.attenuation.K = a.at("K").number_at_least(0, "a number ≥ 0");
    // The light term is divided by d + K: a smaller sum makes it absurdly large.
    if (!(p.attenuation.d + p.attenuation.K >= kMinAttenuation)) {
      a.fail(fmt::format("d + K must be at least 1e-6, got {} + {}", p.attenuation.d, p.attenuation.K));
    }
  }
}

// "techniques": which of the techniques of shading, in the table's order.
void read_techniques(const JsonReader& t, Problem& p) {
  p.techniques.clear();
  std::vector<std::string> all;  // the techniques of shading, by name
  for (const TechniqueInfo& info : kTechniques) {
    if (info.shading) all.push_back(info.name);
  }
  std::set<std::string> chosen;
  for (const auto& item : items(t, 1, "an array of techniques", SIZE_MAX, "techniques")) {
    if (!chosen.insert(item.choice(all)).second) item.fail("technique listed twice");
  }
  for (const TechniqueInfo& info : kTechniques) {
    if (chosen.count(info.name)) p.techniques.push_back(info.technique);  // always in the table's order
  }
}

// Whether the file gives its vertices' intensities, seen before they are read, since it
// decides what else the problem needs (read_vertices refuses a mix of given and lit).
bool gives_intensities(const JsonReader& root) {
  if (!root.has("vertices")) return false;
  const json& vs = root.at("vertices").value();
  return vs.is_array() && !vs.empty() && vs[0].is_object() && vs[0].contains("intensity");
}

// With the vertices' intensities given, Gouraud shading (the default then) interpolates them
// and nothing is lit; flat shading lights P's polygon and needs what it needs in any problem,
// and Phong shading, which interpolates normals, has none to interpolate.
void settle_lighting(const JsonReader& root, Problem& p) {
  if (!root.has("techniques")) {
    p.techniques = {Technique::Gouraud};
    p.lit = false;
    return;
  }
  const JsonReader t = root.at("techniques");
  p.lit = false;
  for (size_t i = 0; i < t.value().size(); ++i) {
    const std::string name = t.at(i).string();
    if (name == technique_info(Technique::Phong).name) {
      t.at(i).fail(
          "Phong shading interpolates the normals at the vertices, and these vertices have their "
          "intensities given in place of normals");
    }
    if (name != technique_info(Technique::Flat).name) continue;
    p.lit = true;
    for (const char* key : {"faces", "lights", "ambient", "material"}) {
      if (!root.has(key)) {
        t.at(i).fail(
            fmt::format("flat shading lights P's polygon by the illumination model, so it needs {}, "
                        "although the vertices' intensities are given",
                        quote(key)));
      }
    }
  }
}

// Nothing is lit: every key of the illumination model would be data that no step reads.
void refuse_unlit(const JsonReader& root) {
  const std::string why =
      "the vertices' intensities are given and Gouraud shading only interpolates them, so "
      "nothing is lit: leave {} out";
  for (const char* key : {"lights", "ambient", "material", "viewer", "eye", "attenuation", "components"}) {
    if (root.has(key)) root.at(key).fail(fmt::format(fmt::runtime(why), quote(key)));
  }
  if (!root.has("conventions")) return;
  for (const char* key : {"specular", "vertex_normals"}) {
    if (root.at("conventions").has(key))
      root.at("conventions").at(key).fail(fmt::format(fmt::runtime(why), quote(key)));
  }
}

// The lights, the eye, the material and how the light fades, for a problem that is lit.
void read_illumination(const JsonReader& root, Problem& p) {
  read_lights(root, p);
  // The specular convention decides which of the material's keys and the eye are needed.
  if (root.has("conventions")) read_conventions(root.at("conventions"), p);
  p.ambient = intensity(root.at("ambient"));
  read_eye(root, p);
  read_material(root, p);
  if (root.has("components")) read_components(root.at("components"), p);
  if (root.has("attenuation")) read_attenuation(root.at("attenuation"), p);
}

// The point, or several points of the one surface ("points", each shaped like "point"); the
// reader of the first.
JsonReader read_points(const JsonReader& root, Problem& p, bool single, const KnownNames& face_names,
                       const KnownNames& vertex_names, Names& names) {
  if (root.has("points")) {
    if (root.has("point")) root.at("points").fail("give \"point\" or \"points\", not both");
    const JsonReader list = root.at("points");
    const auto entries = items(list, 1, "an array of at least one point", kMaxPoints, "points");
    p.several_points = true;
    p.points.reserve(entries.size());
    for (size_t i = 0; i < entries.size(); ++i) {
      p.points.push_back(read_point(entries[i], p, false, i, face_names, vertex_names, names));
    }
    require_one_screen(p.points, list);
    const auto table = [](const SamplePoint& s) { return s.scanlines.has_value(); };
    if (std::count_if(p.points.begin(), p.points.end(), table) > 1) {
      const auto second =
          std::find_if(std::find_if(p.points.begin(), p.points.end(), table) + 1, p.points.end(), table);
      list.at(second - p.points.begin())
          .at("scanlines")
          .fail("only one point of a problem can ask for the scan-line table");
    }
  } else {
    p.points.push_back(read_point(root.at("point"), p, single, std::nullopt, face_names, vertex_names, names));
    if (single) p.techniques = {Technique::Lighting};
  }
  p.point = p.points.front();
  return root.has("points") ? root.at("points").at(size_t{0}) : root.at("point");
}

// A point light or an eye position needs the position of every point the model is evaluated at.
void require_positions(const JsonReader& pt, const Problem& p, bool single) {
  if (const std::string why = p.needs_positions(); !why.empty()) {
    if (single && !p.point.position) {
      pt.fail(fmt::format("point {} has no \"position\"; it is needed because {}", quote(p.point.name), why));
    }
    for (const auto& name : p.edge_vertices()) {
      const Vertex& v = p.vertex(name);
      if (!v.position) {
        throw InputError(p.file, v.pointer,
                         fmt::format("vertex {} has no \"position\"; it is needed because {}", quote(name), why));
      }
    }
  }
}

// P's edge vertices lie in P's polygon: a position off the plane of the polygon's corners,
// given as points, contradicts them. The tolerance is relative, kOffPlane of the polygon's size
// (the greatest distance between two of its corners), so that coordinates rounded to a few
// places still pass.
constexpr double kOffPlane = 1e-3;

void require_on_plane(const Problem& p) {
  for (const SamplePoint& s : p.points) {
    if (s.face.empty()) continue;
    const Face& f = p.face(s.face);
    if (f.given != Face::Given::Vertices || !f.corner_vertices.empty()) continue;  // named corners are on it
    double size = 0;
    for (const Vec3& a : f.corners) {
      for (const Vec3& b : f.corners) size = std::max(size, length(b - a));
    }
    const Vec3 n = normalized(f.normal);
    for (const auto& name : p.edge_vertices(s)) {
      const Vertex& v = p.vertex(name);
      const double off = v.position ? std::fabs(dot(*v.position - f.corners[0], n)) : 0;
      if (off > kOffPlane * size) {
        throw InputError(p.file, v.pointer + "/position",
                         fmt::format("vertex {} is {:g} from the plane of polygon {}'s corners (more than {:g} of the "
                                     "polygon's size, {:g}): its position and the corners contradict each other",
                                     quote(name), off, quote(f.name), kOffPlane, size));
      }
    }
  }
}

// Coordinates and weights fix each end's weight: the interpolation is the linear one, and
// the derivation says that the notes' convention, if asked for, does not apply. A point
// given by its ratios among them still follows the convention (the solver decides per point).
void settle_weights(Problem& p) {
  if (p.weights == Weights::Notes) {
    const auto located = [](const SamplePoint& s) { return s.placement != Placement::Ratios; };
    if (std::any_of(p.points.begin(), p.points.end(), located)) p.notes_weights_ignored = true;
    if (std::all_of(p.points.begin(), p.points.end(), located)) p.weights = Weights::Linear;
  }
}

void read_precision(const JsonReader& pr, Problem& p) {
  pr.require_object({"decimals", "carry"});
  if (pr.has("decimals")) p.decimals = pr.at("decimals").integer_between(0, 10);
  if (pr.has("carry")) p.carry = read_choice(pr.at("carry"), kCarryWords);
}

// "variant": where a variant made by `shadestep vary` came from.
void read_variant(const JsonReader& variant, Problem& p) {
  const JsonReader v = variant.plain();
  v.require_object({"template", "seed", "student", "name"});
  const JsonReader seed = v.at("seed");
  if (!seed.value().is_number_unsigned() && !(seed.value().is_number_integer() && seed.value().get<int64_t>() >= 0))
    seed.expected("a whole number ≥ 0");
  p.variant = VariantOrigin{v.at("template").string(), seed.value().get<uint64_t>(), v.at("student").string(),
                            v.has("name") ? v.at("name").string() : ""};
}

}  // namespace

Problem parse_problem(const json& document, const std::string& file) {
  Problem p;
  const JsonReader root(document, file, "", &p.written);  // numbers may be written as expressions
  root.require_object({"title", "statement", "faces", "vertices", "lights", "ambient", "viewer", "eye", "material",
                       "attenuation", "point", "points", "techniques", "conventions", "components", "precision",
                       "checking", "variant"});
  p.file = file;
  p.title = root.at("title").string();
  if (root.has("statement")) {
    const JsonReader statement = root.at("statement");
    p.statement = statement.string();
    // Its $…$ is typeset in every document: math that would break one is refused here.
    if (const std::string why = statement_math_error(*p.statement); !why.empty()) statement.fail(why);
  }

  Names names;  // every face, vertex and point name, for duplicates
  const bool single = read_single_point(root);
  if (root.has("techniques")) read_techniques(root.at("techniques"), p);
  if (!single && gives_intensities(root)) settle_lighting(root, p);
  // Given intensities lit by nothing need no polygon; flat shading would.
  const bool faces = !single && (p.lit || root.has("faces"));
  const KnownNames face_names = faces ? read_faces(root, p, names) : KnownNames{};
  const KnownNames vertex_names = single ? KnownNames{} : read_vertices(root, p, face_names, names);
  p.index_names();
  take_corner_positions(root, p, vertex_names);
  if (p.lit) {
    read_illumination(root, p);
  } else {
    refuse_unlit(root);
    if (root.has("conventions")) read_conventions(root.at("conventions"), p);
  }
  const JsonReader pt = read_points(root, p, single, face_names, vertex_names, names);
  require_positions(pt, p, single);
  require_on_plane(p);
  settle_weights(p);
  if (root.has("precision")) read_precision(root.at("precision"), p);
  if (root.has("checking")) p.checking = parse_checking(root.at("checking"), p.decimals);
  if (root.has("variant")) read_variant(root.at("variant"), p);
  return p;
}

Problem load_problem(const std::string& path) {
  const std::string file = path == "-" ? "<stdin>" : path;
  return parse_problem(parse_json_text(read_input_file(path), file), file);
}

}  // namespace shadestep
