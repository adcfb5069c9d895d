// The figure of the polygon on which P lies: its vertices at the ends of the two edges,
// the edge points Q and R at their ratios, P on QR at its ratio, the scan line dashed. A point
// placed by barycentric weights (or the centroid) is found in one step, P = αA + βB + γC, with
// no Q, R or scan line: its figure is the triangle, its vertices labelled, and P marked.
// When the problem places the polygon (positions, or the triangle on the screen) it is drawn
// to scale; with ratios only the layout is schematic, but every ratio in it is the problem's.
#pragma once

#include <string>
#include <vector>

#include "problem/spec.h"

namespace shadestep {

struct FigurePoint {
  std::string name;     // as in the problem file
  double x = 0, y = 0;  // centimetres, y up
};

// One label of the figure. Points that coincide (Q at a ratio of 0 or 1 is a vertex, P at a
// span ratio of 0 or 1 is Q or R) share one label, "P = Q = B", so no name is drawn on top
// of another.
struct FigureLabel {
  std::vector<std::string> names;  // P, Q, R, then the vertex, as many as coincide there
  double x = 0, y = 0;             // centre of the label, centimetres
  double width = 0, height = 0;    // its estimated size, centimetres
};

struct FigureLayout {
  std::vector<FigurePoint> outline;  // the polygon's vertices, in order around it
  FigurePoint Q, R, P;               // the edge points and the shaded point
  bool scan_line = true;             // Q, R and the scan line drawn; false for barycentric weights
  double scan_x0 = 0, scan_x1 = 0;   // the dashed scan line runs from (scan_x0, Q.y) …
  double scan_y0 = 0, scan_y1 = 0;   // … to (scan_x1, R.y): through Q and R, a little beyond
  std::vector<FigureLabel> labels;   // one per distinct position; none overlaps another or a point
};

// Whether the problem has a figure: a single point lies on no polygon, so it has none.
inline bool has_figure(const Problem& p) { return !p.single_point(); }

// Lays the figure out. To scale, when the vertices at the ends of P's edges have positions
// or the triangle is on the screen: the polygon as the pictures draw it (picture_polygon:
// seen from the front, QR level), its longer side 6 cm. Otherwise schematic: when the edges
// share a vertex S (AB and BC) the polygon is the triangle, with S at the top and the other
// two vertices placed so that QR is horizontal, as a scan line is; when they share none (AB
// and CD) it is the quadrilateral A B D C.
FigureLayout figure_layout(const Problem& p);

// What the figure shows, in words (its alternative text), plain: "Polygon 3 with the scan line
// through Q, P and R", or for barycentric weights "Polygon 3 with its vertices and P marked".
std::string figure_description(const Problem& p);

// The figure as a TikZ picture (inside a center environment), every name through latex_name.
std::string figure_tikz(const FigureLayout& f);

// The figure as a standalone SVG document, every name XML-escaped.
std::string figure_svg(const FigureLayout& f);

}  // namespace shadestep
