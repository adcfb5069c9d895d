// The Moodle question bank of `solve --format moodle`, marked as `check` marks: each required
// step's accepted range and marks, and the wrong values that name a mistake, come from the
// checker (Marker), and render/render_moodle writes them. It lives here, above render,
// because render may not reach the checker.
#pragma once

#include <string>
#include <vector>

#include "check/checker.h"
#include "render/render_moodle.h"

namespace shadestep {

// The question of one problem, in `category`. Each required step is a sub-question per
// component (a vector or colour has three boxes): the right answer is the checker's accepted
// range, then a 0% answer with the checker's message for each mistake the checker names for
// some number handed in for the step alone, over the numbers from the first it names to the
// last, ordered so that the first answer holding a number (as Moodle grades) is the
// checker's choice; none beyond 1e9 (kMaxMagnitude). Marks are the `checking`
// weights, a vector's split evenly over its components, all scaled by the smallest whole
// factor (up to 3000) that makes every box's marks whole, as Cloze needs; beyond that they
// are rounded.
MoodleQuestion moodle_question(const Marker& marker, const std::string& category);

// The bank of the problems, one category each, named after the problem file's stem (the
// title for standard input); the variants of one template (`shadestep vary`) share the
// category named after the template's stem. The problems are solved by the Marker of each.
// With `warn`, a line there for each step whose boxes cannot tell a named mistake from the
// right answer (warn_indistinct).
std::string moodle_bank(const std::vector<Problem>& problems, std::ostream* warn = nullptr);

}  // namespace shadestep
