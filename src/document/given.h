// The problem's data described in sentences, for the Given section and composed statements.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "problem/spec.h"

namespace shadestep {

// One rich-text sentence (see rich_text.h) per datum: each polygon, each vertex, the
// lights, the eye, the constants, the position of the point.
std::vector<std::string> describe_given(const Problem& p);

// "2z - 4 = 0" for the plane (0, 0, 2, -4); a coefficient the file wrote as an expression
// is given as its LaTeX in written (in the order a, b, c, d), else left empty.
std::string plane_latex(const Vec3& normal, double d, const std::array<std::string, 4>& written = {});

// The question in the notes' voice, for a problem file without a statement: the data of
// describe_given, the conventions that change the answer, and what to calculate.
std::string compose_statement(const Problem& p);
// The same from the sentences describe_given(p) already made, which it then does not make again.
std::string compose_statement(const Problem& p, const std::vector<std::string>& given);

// How the numbers are rounded and carried, in one sentence.
std::string describe_precision(const Problem& p);

}  // namespace shadestep
