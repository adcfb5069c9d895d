// What the notes say about the model at a single point (each technique's name, method and
// drawback are its row of problem/technique_info.h).
#pragma once

#include <string>

#include "problem/spec.h"

namespace shadestep {

// The section of a problem about a single point: "The light at P", and what it does.
std::string lighting_heading(const Problem& p);
std::string lighting_intro(const Problem& p);

// What a technique's section begins with: its row's intro, or, for Gouraud shading of
// intensities the problem gives at the vertices, what is left of the method.
std::string shading_intro(const Problem& p, Technique t);
// What it ends with: its row's drawback, or, for intensities given at the vertices, the part of
// it that holds when nothing is lit (no illumination model at the vertices, no averaged normals).
std::string shading_drawback(const Problem& p, Technique t);

}  // namespace shadestep
