// What the notes say about each technique: its name, how it works, its drawback.
#pragma once

#include <string>

#include "problem/spec.h"

namespace shadestep {

std::string technique_heading(Technique t);  // "Gouraud shading"
std::string technique_phrase(Technique t);   // inside a sentence: "flat shading", "Gouraud shading"
std::string technique_intro(Technique t);    // one or two sentences on the method
std::string technique_drawback(Technique t); // the notes' remark on its weakness ("" for Lighting)

// The section of a problem about a single point: "The light at P", and what it does.
std::string lighting_heading(const Problem& p);
std::string lighting_intro(const Problem& p);

}  // namespace shadestep
