// The most shadestep reads and writes. Each is far beyond any exercise, and small enough
// that a hostile or broken file gets a one-line message naming the limit instead of
// exhausting the machine. The README lists them.
#pragma once

#include <cstddef>

namespace shadestep {

// An input file (a problem, an answer file, a template), and the depth of its JSON.
inline constexpr size_t kMaxInputBytes = 10u << 20;  // 10 MiB
inline constexpr int kMaxJsonDepth = 64;

// A problem's faces and vertices. A lecturer's mesh exported from a modeller fits in
// 10,000 of each; a face given by its corners has at most 64 of them.
inline constexpr size_t kMaxFaces = 10000;
inline constexpr size_t kMaxVertices = 10000;
inline constexpr size_t kMaxCorners = 64;
// The corners of all the faces given by their corners: 30,000, a mesh of 10,000 triangles.
// Each is printed and worked (Newell's method), and marking works the derivation again for
// every mistake it looks for; a file of more is refused as it is read, before that work.
inline constexpr size_t kMaxCornersInAll = 30000;
// The points of one problem ("points"): a lecturer's table of points fits in 1,000. Each
// point is some sixty steps, and marking works them again for every mistake it looks for:
// 1,000 points mark in a second or so, 10,000 took half a minute and 3 GB.
inline constexpr size_t kMaxPoints = 1000;

// The entries of an answer file: a derivation has some hundred steps at most, and every
// entry, known or not, becomes a line of the report; 100,000 such lines are a few MB.
inline constexpr size_t kMaxAnswers = 100000;

// Any single output (a document, a figure, a PDF, a report, a gradebook) unless
// --max-output raises it.
inline constexpr size_t kMaxOutputBytes = 64u << 20;  // 64 MiB

// The pixels of an incremental scan-line table (a scan line counts at least one, for its
// row), unless --max-pixels raises it: each pixel is a few lines of output.
inline constexpr size_t kMaxScanPixels = 10'000'000;

}  // namespace shadestep
