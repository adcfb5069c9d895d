// The problem a lecturer sets, as read from its JSON file (format 1), fully validated.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "math/value.h"
#include "math/vec.h"
#include "problem/checking.h"
#include "problem/conventions.h"
#include "problem/exact_number.h"

namespace shadestep {

// A polygon, given by one of three routes to its normal.
struct Face {
  enum class Given { Normal, Plane, Vertices };
  std::string name;
  Given given = Given::Normal;
  Vec3 normal;                // Normal and Plane: (a, b, c); Vertices: Newell's Σ P_i × P_(i+1)
  double plane_d = 0;         // Plane: the d of ax + by + cz + d = 0
  std::vector<Vec3> corners;  // Vertices: counter-clockwise seen from the front
  // Vertices by name ("vertices": ["A", "B", "C"]): the vertices whose positions the corners
  // are, in order; empty when the corners are given as coordinates.
  std::vector<std::string> corner_vertices;
  std::string pointer;
};

// A polygon vertex: the polygons that meet there, or its normal outright, or its intensity
// given in place of being lit (a screen-space exercise's "intensities 5, 9 and 14").
struct Vertex {
  std::string name;
  std::vector<std::string> faces;  // empty when normal or intensity is given
  std::optional<Vec3> normal;
  std::optional<Value> intensity;  // given directly: Gouraud interpolates it, nothing lights the vertex
  std::optional<Vec3> position;    // needed with a point light or an eye position
  std::string pointer;
};

// A light at infinity, given by its direction, or a point light, given by its position.
struct Light {
  Vec3 direction;                // at infinity: from the surface towards the light
  std::optional<Vec3> position;  // a point light: where it is
  Value intensity;               // a number, or a colour (r, g, b)
  std::string pointer;
  bool at_infinity() const { return !position; }
};

// Each coefficient a number or a colour (r, g, b); with no specular term k_s is 0 and n unused.
struct Material {
  Value ka, kd, ks;
  double n = 0;
};

// How the light fades: not at all when the problem gives no attenuation (the light term is
// I_l itself), the notes' 1/(d + K), with d and K given constants, or Hearn and Baker's
// f = 1/(a0 + a1 d + a2 d²), d the distance to a point light, optionally min(1, f).
struct Attenuation {
  enum class Form { None, Notes, Distance };
  Form form = Form::None;
  double d = 0, K = 1;
  double a0 = 1, a1 = 0, a2 = 0;
  bool clamp = false;
  std::string pointer = "/attenuation";
};

// A point on a polygon edge: AQ/AB = ratio for from = A, to = B.
struct EdgePoint {
  std::string name, from, to;
  double ratio = 0;
  std::string pointer;
};

// The point being shaded, between two edge points on one scan line, or a single point
// with its own normal and no polygon (then face, edges and span_ratio are unused).
// Screen coordinates and several points per problem will come as other ways to fill it.
// How P is placed on a polygon: by the ratios of format 1, by its screen coordinates (the
// scan line through P meets two edges of a triangle), or by barycentric weights.
enum class Placement { Ratios, Screen, Barycentric };

// The notes' incremental method over the scan lines from y = from to y = to, each included,
// in that order (downwards when from > to, as the notes go): a point on the screen may ask for it.
struct ScanLines {
  int from = 0, to = 0;
  std::string pointer;  // of "scanlines"
};

struct SamplePoint {
  std::string name, face;
  // Q and R, however P was placed; from Screen and Barycentric the parser fills them in (each
  // edge from its upper vertex to its lower one, Q on the left), ratios included.
  std::array<EdgePoint, 2> edges;
  double span_ratio = 0;  // QP/QR
  Placement placement = Placement::Ratios;
  std::array<std::string, 3> triangle;            // Screen, Barycentric: the three vertices
  std::array<std::array<double, 2>, 3> screen{};  // Screen: each one's (x, y), y upwards
  std::array<double, 2> screen_P{};               // and P's
  std::array<double, 3> barycentric{};            // Barycentric: the weight of each one
  std::optional<ScanLines> scanlines;             // Screen: the incremental method, when asked for
  std::optional<Vec3> normal;                     // lighting at a single point: the normal there, as given
  std::optional<Vec3> position;                   // and where it is, when a point light or the eye's position needs it
  std::string pointer = "/point";
};

// Where a variant made by `shadestep vary` came from: its template's file name, the seed
// and the student (with --count, the variant's number, "001"), with their name when the
// roster gave one ("" else).
struct VariantOrigin {
  std::string template_name;
  uint64_t seed = 0;
  std::string student;
  std::string name;
};

struct Problem {
  std::string file;  // for error messages
  std::string title;
  std::optional<std::string> statement;
  std::vector<Face> faces;
  std::vector<Vertex> vertices;
  std::vector<Light> lights;
  Value ambient;               // a number, or a colour (r, g, b)
  std::optional<Vec3> viewer;  // the direction of the eye, at infinity
  std::optional<Vec3> eye;     // or its position; neither only when there is no specular term
  Material material;
  Attenuation attenuation;
  SamplePoint point;                // the point; with "points", the first of them
  std::vector<SamplePoint> points;  // every point asked for, in order: "point" alone, or each of "points"
  bool several_points = false;      // given as "points": the results are per point
  std::vector<Technique> techniques{Technique::Flat, Technique::Gouraud, Technique::Phong};
  // Whether the illumination model is used: not when every vertex's intensity is given and
  // Gouraud shading alone is asked, and then the problem has no lights, ambient or material.
  bool lit = true;
  Weights weights = Weights::Linear;
  bool notes_weights_ignored = false;  // the notes' weights were asked for P placed by coordinates
  VertexNormals vertex_normals = VertexNormals::Sum;
  Specular specular = Specular::Phong;
  bool components = false;  // the ambient, diffuse and specular terms as steps of their own
  int decimals = 2;
  Carry carry = Carry::Exact;
  Checking checking;  // for shadestep check; its step ids are checked by validate_checking
  // The numbers the file wrote as strings ("1/sqrt(3)"), by JSON pointer, for Given to
  // print as written; the fields above hold their values.
  WrittenNumbers written;
  std::optional<VariantOrigin> variant;  // "variant", in a file `shadestep vary` wrote

  const Face& face(const std::string& name) const;
  const Vertex& vertex(const std::string& name) const;
  // Where each face and vertex is, by name, for face() and vertex(): a mesh looks them up by
  // the thousand. index_names() makes it for a mesh (load_problem calls it); an exercise's
  // few, and a problem made without it, are searched.
  std::unordered_map<std::string, size_t> face_at, vertex_at;
  void index_names();
  // Whether the problem asks for the light at a single point with a given normal: no
  // faces, no vertices, no techniques, and Technique::Lighting alone.
  bool single_point() const { return point.normal.has_value(); }
  // The vertices at the ends of the point's two edges, each once, in order; without a
  // point, those of every point.
  std::vector<std::string> edge_vertices(const SamplePoint& s) const;
  std::vector<std::string> edge_vertices() const;
  // Whether the vertices carry their intensities ("intensity"), in place of being lit.
  bool given_intensities() const { return !vertices.empty() && vertices.front().intensity.has_value(); }
  // Whether any intensity or coefficient is given per channel: then every intensity is a colour.
  bool colour() const;
  // Whether the illumination model has a specular term (one not zero in every channel).
  bool has_specular() const;
  // Why every point where the model is evaluated needs a position ("the problem has a
  // point light"), or "" when none does.
  std::string needs_positions() const;
  // The number at pointer as the file wrote it, if it gave a string there.
  const WrittenNumber* written_at(const std::string& pointer) const;
  // Whether the number at pointer, or any number inside it ("/viewer" for its three), was
  // written as an expression other than a plain decimal.
  bool has_expression(const std::string& pointer) const;
};

// Validates and reads a problem; throws InputError naming `file` and the JSON pointer.
Problem parse_problem(const nlohmann::json& document, const std::string& file);

// Reads, parses and validates the file at path ("-" for standard input).
Problem load_problem(const std::string& path);

}  // namespace shadestep
