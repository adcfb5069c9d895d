#include "render/figure.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "render/picture.h"
#include "text/latex.h"
#include "text/xml.h"

namespace shadestep {

namespace {

constexpr double kHeight = 4.0;     // cm from the top vertex to the lowest
constexpr double kHalfWidth = 3.0;  // cm from the middle to a side vertex
constexpr double kMinSquash = 0.4;  // below this height ratio a level scan line would flatten the polygon
constexpr double kOverhang = 0.8;   // cm the scan line runs beyond Q and R
constexpr double kToScale = 6.0;    // cm along the longer side of a polygon drawn to scale

// Labels. Their size is estimated, the same for TikZ (10 to 12 pt math) and the SVG (16 px
// at 40 px a centimetre): a capital is about 0.28 cm wide and 0.35 cm high either way.
constexpr double kNameWidth = 0.28;       // cm a character of a name takes
constexpr double kEqualsWidth = 0.5;      // cm " = " takes between two names
constexpr double kLabelHeight = 0.35;     // cm
constexpr double kLabelGap = 0.175;       // cm from a point to the nearest side of its label
constexpr double kDotClearance = 0.08;    // cm a label keeps from every point (a dot is 0.05 cm)
constexpr double kLabelClearance = 0.05;  // cm between two labels
constexpr double kLineClearance = 0.05;   // cm a label would rather keep from every line
constexpr double kCoincide = 1e-9;        // cm: points closer than this are one point
constexpr double kPi = 3.14159265358979323846;

FigurePoint at(const std::string& name, double x, double y) { return {name, x, y}; }

FigurePoint between(const std::string& name, const FigurePoint& a, const FigurePoint& b, double ratio) {
  return at(name, a.x + ratio * (b.x - a.x), a.y + ratio * (b.y - a.y));  // a + ratio (b − a)
}

struct Box {
  double x0, y0, x1, y1;
};

Box box_of(const FigureLabel& l) {
  return {l.x - l.width / 2, l.y - l.height / 2, l.x + l.width / 2, l.y + l.height / 2};
}

bool boxes_meet(const Box& a, const Box& b, double clearance) {
  return a.x0 < b.x1 + clearance && b.x0 < a.x1 + clearance && a.y0 < b.y1 + clearance && b.y0 < a.y1 + clearance;
}

double distance_to_box(double x, double y, const Box& b) {
  const double dx = std::max({b.x0 - x, 0.0, x - b.x1}), dy = std::max({b.y0 - y, 0.0, y - b.y1});
  return std::hypot(dx, dy);
}

// Whether the segment from a to b passes through the box (Liang and Barsky's clipping).
bool segment_meets_box(double ax, double ay, double bx, double by, const Box& b) {
  double t0 = 0, t1 = 1;
  auto clip = [&](double p, double q) {  // keeps the t with p t ≤ q
    if (p == 0) return q >= 0;
    const double t = q / p;
    if (p < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    return t0 <= t1;
  };
  return clip(ax - bx, ax - b.x0) && clip(bx - ax, b.x1 - ax) && clip(ay - by, ay - b.y0) && clip(by - ay, b.y1 - ay);
}

// A point to be labelled and the direction its label would rather lie in.
struct Labelled {
  const FigurePoint* point;
  int rank;  // the order of names in a shared label: P, Q, R, then the vertex
  double dx, dy;
};

// One label for each distinct position, placed in the preferred direction of its first
// point when that is clear of the other labels, of every point and of every line; else in
// the nearest direction, turning by 22.5° each way, that is; else clear of labels and points
// only. Points that coincide share the label, so a ratio of 0 or 1 never draws two names on
// one spot.
std::vector<FigureLabel> place_labels(const FigureLayout& f, const std::vector<Labelled>& points) {
  struct Group {
    const FigurePoint* at;
    std::vector<const Labelled*> members;
  };
  std::vector<Group> groups;
  for (const auto& l : points) {
    auto same = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
      return std::hypot(g.at->x - l.point->x, g.at->y - l.point->y) < kCoincide;
    });
    if (same == groups.end())
      groups.push_back({l.point, {&l}});
    else
      same->members.push_back(&l);
  }
  std::vector<std::pair<FigurePoint, FigurePoint>> segments;
  for (size_t i = 0; i + 1 < f.outline.size(); ++i) segments.emplace_back(f.outline[i], f.outline[i + 1]);
  if (f.outline.size() > 2) segments.emplace_back(f.outline.back(), f.outline.front());
  if (f.scan_line) segments.emplace_back(at("", f.scan_x0, f.scan_y0), at("", f.scan_x1, f.scan_y1));

  std::vector<FigureLabel> placed;
  for (const auto& g : groups) {
    FigureLabel label;
    std::vector<const Labelled*> by_rank = g.members;
    std::stable_sort(by_rank.begin(), by_rank.end(), [](auto* a, auto* b) { return a->rank < b->rank; });
    size_t characters = 0;
    for (const auto* m : by_rank) label.names.push_back(m->point->name), characters += m->point->name.size();
    label.width = kNameWidth * characters + kEqualsWidth * (by_rank.size() - 1);
    label.height = kLabelHeight;
    auto placed_towards = [&](double angle) {
      FigureLabel l = label;
      const double dx = std::cos(angle), dy = std::sin(angle);
      // From the point to the centre: the gap, then the box's own reach back towards the point.
      const double reach = kLabelGap + l.width / 2 * std::fabs(dx) + l.height / 2 * std::fabs(dy);
      l.x = g.at->x + reach * dx, l.y = g.at->y + reach * dy;
      return l;
    };
    auto clear = [&](const FigureLabel& l, bool of_lines) {
      const Box b = box_of(l);
      for (const auto& other : placed) {
        if (boxes_meet(b, box_of(other), kLabelClearance)) return false;
      }
      for (const auto& p : points) {
        if (distance_to_box(p.point->x, p.point->y, b) < kDotClearance) return false;
      }
      if (of_lines) {
        const Box wide{b.x0 - kLineClearance, b.y0 - kLineClearance, b.x1 + kLineClearance, b.y1 + kLineClearance};
        for (const auto& [a, e] : segments) {
          if (segment_meets_box(a.x, a.y, e.x, e.y, wide)) return false;
        }
      }
      return true;
    };
    const double preferred = std::atan2(g.members.front()->dy, g.members.front()->dx);
    std::optional<FigureLabel> chosen;
    for (bool of_lines : {true, false}) {
      for (int turn = 0; turn <= 8 && !chosen; ++turn) {
        for (int side : {1, -1}) {
          const FigureLabel l = placed_towards(preferred + side * turn * kPi / 8);
          if (clear(l, of_lines)) {
            chosen = l;
            break;
          }
          if (turn == 0 || turn == 8) break;  // one direction each, not two
        }
      }
      if (chosen) break;
    }
    placed.push_back(chosen ? *chosen : placed_towards(preferred));
  }
  return placed;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  append_xml_escaped(out, s);
  return out;
}

// The figure to scale, when the problem places the polygon (its vertices' positions, or
// the triangle on the screen): its corners as the pictures draw them (picture_polygon: in
// the polygon's plane seen from the front, the scan line level), scaled so that the longer
// side of their bounding box is kToScale, centred on x = 0; Q and R on their edges at their
// ratios. False, with f untouched, when the problem does not place it.
bool lay_out_to_scale(const Problem& p, FigureLayout& f) {
  const std::optional<PicturePolygon> poly = picture_polygon(p);
  if (!poly) return false;
  double x0 = poly->screen[0].x, x1 = x0, y0 = poly->screen[0].y, y1 = y0;
  for (const Vec2& v : poly->screen) {
    x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
  }
  const double k = kToScale / std::max(x1 - x0, y1 - y0), mid = (x0 + x1) / 2;
  for (size_t i = 0; i < poly->names.size(); ++i) {
    f.outline.push_back(at(poly->names[i], (poly->screen[i].x - mid) * k, (poly->screen[i].y - y0) * k));
  }
  auto corner = [&](const std::string& name) {
    return *std::find_if(f.outline.begin(), f.outline.end(), [&](const FigurePoint& v) { return v.name == name; });
  };
  for (const EdgePoint* e : {&p.point.edges[0], &p.point.edges[1]}) {
    (e == &p.point.edges[0] ? f.Q : f.R) = between(e->name, corner(e->from), corner(e->to), e->ratio);
  }
  return true;
}

// The figure from the ratios alone: schematic (see figure_layout).
void lay_out_schematic(const Problem& p, FigureLayout& f) {
  const EdgePoint& e1 = p.point.edges[0];
  const EdgePoint& e2 = p.point.edges[1];
  std::string shared;
  for (const auto& v : {e1.from, e1.to}) {
    if (v == e2.from || v == e2.to) shared = v;
  }
  const bool same_edge = (e1.from == e2.from && e1.to == e2.to) || (e1.from == e2.to && e1.to == e2.from);
  if (!shared.empty() && !same_edge) {
    // Triangle: S at the top, X1 (the other end of Q's edge) left, X2 right.
    const std::string& X1 = e1.from == shared ? e1.to : e1.from;
    const std::string& X2 = e2.from == shared ? e2.to : e2.from;
    const double s1 = e1.from == shared ? e1.ratio : 1 - e1.ratio;  // SQ/SX1
    const double s2 = e2.from == shared ? e2.ratio : 1 - e2.ratio;  // SR/SX2
    // Q and R are level when s1 h1 = s2 h2, h the drops of X1 and X2 below S.
    double h1 = kHeight, h2 = kHeight;
    if (s1 > 0 && s2 > 0 && std::min(s1, s2) / std::max(s1, s2) >= kMinSquash) {
      if (s1 < s2)
        h2 = kHeight * s1 / s2;
      else
        h1 = kHeight * s2 / s1;
    }
    const FigurePoint S = at(shared, 0, kHeight);
    f.outline = {at(X1, -kHalfWidth, kHeight - h1), S, at(X2, kHalfWidth, kHeight - h2)};
    f.Q = between(e1.name, S, f.outline[0], s1);
    f.R = between(e2.name, S, f.outline[2], s2);
  } else {
    // No shared vertex: Q's edge on the left, R's on the right, both running downwards
    // from their first vertex, the right one raised by δ so that QR is level.
    const double delta = kHeight * (e2.ratio - e1.ratio);
    std::vector<FigurePoint> pts{at(e1.from, -kHalfWidth + 0.5, kHeight), at(e1.to, -kHalfWidth - 0.5, 0),
                                 at(e2.from, kHalfWidth - 0.5, kHeight + delta), at(e2.to, kHalfWidth + 0.5, delta)};
    if (same_edge) {
      // Both points on one edge: the edge alone, Q and R on it.
      f.outline = {pts[0], pts[1]};
      f.Q = between(e1.name, pts[0], pts[1], e1.ratio);
      const bool reversed = e2.from == e1.to;
      f.R = between(e2.name, pts[0], pts[1], reversed ? 1 - e2.ratio : e2.ratio);
    } else {
      f.outline = {pts[0], pts[1], pts[3], pts[2]};  // A B D C around the quadrilateral
      f.Q = between(e1.name, pts[0], pts[1], e1.ratio);
      f.R = between(e2.name, pts[2], pts[3], e2.ratio);
    }
  }
}

// The points the figure marks with a dot: Q, R and P, or P alone.
std::vector<const FigurePoint*> dots(const FigureLayout& f) {
  if (f.scan_line) return {&f.Q, &f.R, &f.P};
  return {&f.P};
}

}  // namespace

FigureLayout figure_layout(const Problem& p) {
  if (!has_figure(p)) throw std::logic_error("a single point has no polygon to draw");
  FigureLayout f;
  if (!lay_out_to_scale(p, f)) lay_out_schematic(p, f);
  // Barycentric weights: the parser's Q and R (on AB and AC at β + γ, QP/QR = γ/(β + γ)) put P
  // at αA + βB + γC, but the solution uses neither, so neither is drawn.
  f.P = between(p.point.name, f.Q, f.R, p.point.span_ratio);
  f.scan_line = p.point.placement != Placement::Barycentric;

  if (f.scan_line) {
    const double dx = f.R.x - f.Q.x, dy = f.R.y - f.Q.y, len = std::hypot(dx, dy);
    const double ux = len > 0 ? dx / len : 1, uy = len > 0 ? dy / len : 0;
    f.scan_x0 = f.Q.x - kOverhang * ux, f.scan_y0 = f.Q.y - kOverhang * uy;
    f.scan_x1 = f.R.x + kOverhang * ux, f.scan_y1 = f.R.y + kOverhang * uy;
  }

  // Vertices labelled away from the middle of the polygon; Q and R above the scan line,
  // clear of the dashes; P above it.
  double cx = 0, cy = 0;
  for (const auto& v : f.outline) cx += v.x / f.outline.size(), cy += v.y / f.outline.size();
  std::vector<Labelled> points;
  for (const auto& v : f.outline) {
    const double len_v = std::hypot(v.x - cx, v.y - cy);
    points.push_back({&v, 3, len_v > 0 ? v.x - cx : 0, len_v > 0 ? v.y - cy : 1});
  }
  if (f.scan_line) {
    points.push_back({&f.Q, 1, -0.6, 1});
    points.push_back({&f.R, 2, 0.6, 1});
  }
  points.push_back({&f.P, 0, 0, 1});
  f.labels = place_labels(f, points);
  return f;
}

std::string figure_description(const Problem& p) {
  const SamplePoint& P = p.point;
  const std::string polygon = P.face.empty() ? "The triangle" : "Polygon " + P.face;
  if (P.placement == Placement::Barycentric) return polygon + " with its vertices and " + P.name + " marked";
  return polygon + " with the scan line through " + P.edges[0].name + ", " + P.name + " and " + P.edges[1].name;
}

std::string figure_tikz(const FigureLayout& f) {
  auto xy = [](double x, double y) { return fmt::format("({:.3f},{:.3f})", x, y); };
  std::string s = "\\begin{center}\n\\begin{tikzpicture}\n  \\draw[thick] ";
  for (size_t i = 0; i < f.outline.size(); ++i) s += (i ? " -- " : "") + xy(f.outline[i].x, f.outline[i].y);
  s += f.outline.size() > 2 ? " -- cycle;\n" : ";\n";
  if (f.scan_line) s += "  \\draw[dashed] " + xy(f.scan_x0, f.scan_y0) + " -- " + xy(f.scan_x1, f.scan_y1) + ";\n";
  for (const FigurePoint* p : dots(f)) s += "  \\fill " + xy(p->x, p->y) + " circle (1.5pt);\n";
  for (const auto& l : f.labels) {
    std::string names;
    for (const auto& name : l.names) names += (names.empty() ? "" : " = ") + latex_name(name);
    s += "  \\node at " + xy(l.x, l.y) + " {$" + names + "$};\n";
  }
  return s + "\\end{tikzpicture}\n\\end{center}";
}

std::string figure_svg(const FigureLayout& f) {
  constexpr double kScale = 40, kMargin = 12;  // pixels per cm, pixels around the drawing and its labels
  double x0 = f.outline.front().x, x1 = x0, y0 = f.outline.front().y, y1 = y0;
  auto extend = [&](double x, double y) {
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  };
  if (f.scan_line) extend(f.scan_x0, f.scan_y0), extend(f.scan_x1, f.scan_y1);
  for (const auto& v : f.outline) extend(v.x, v.y);
  for (const auto& l : f.labels)
    extend(l.x - l.width / 2, l.y - l.height / 2), extend(l.x + l.width / 2, l.y + l.height / 2);
  const double width = (x1 - x0) * kScale + 2 * kMargin, height = (y1 - y0) * kScale + 2 * kMargin;
  auto X = [&](double x) { return (x - x0) * kScale + kMargin; };
  auto Y = [&](double y) { return (y1 - y) * kScale + kMargin; };  // SVG's y runs down

  std::string s = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} "
      "{1:.0f}\">\n",
      width, height);
  s += "  <polygon fill=\"none\" stroke=\"black\" stroke-width=\"2\" points=\"";
  for (size_t i = 0; i < f.outline.size(); ++i)
    s += fmt::format("{}{:.1f},{:.1f}", i ? " " : "", X(f.outline[i].x), Y(f.outline[i].y));
  s += "\"/>\n";
  if (f.scan_line) {
    s += fmt::format(
        "  <line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"black\" stroke-dasharray=\"6 "
        "4\"/>\n",
        X(f.scan_x0), Y(f.scan_y0), X(f.scan_x1), Y(f.scan_y1));
  }
  for (const FigurePoint* p : dots(f)) {
    s += fmt::format("  <circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"black\"/>\n", X(p->x), Y(p->y));
  }
  for (const auto& l : f.labels) {
    std::string names;
    for (const auto& name : l.names) names += (names.empty() ? "" : " = ") + xml_escape(name);
    s += fmt::format(
        "  <text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\" dominant-baseline=\"central\" "
        "font-family=\"serif\" font-style=\"italic\" font-size=\"16\">{}</text>\n",
        X(l.x), Y(l.y), names);
  }
  return s + "</svg>\n";
}

}  // namespace shadestep
