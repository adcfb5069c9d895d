// Sentences with math in them, independent of the output format.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace shadestep {

// Marks latex as a math span inside a sentence. The markers are control characters,
// which no name from a problem file may contain, so text from the file can never open
// or close a math span; each renderer escapes the text and delimits the math its own way.
std::string math(const std::string& latex);

// A place in a sentence where a list of wide math spans (a polygon's corners) may break its
// line ragged. LaTeX justifies a paragraph, and a line that must end between two wide
// points cannot stretch enough to fill itself, so it overflowed instead. The mark is a
// control character: latex_escape_text writes the break, markdown_escape and rich_to_plain
// write nothing, so Markdown and JSON read as before.
inline constexpr char kListBreak = '\x03';
std::string list_break();

// How an output format appends a run of text to what it has written: escaped, or as math
// between its delimiters. A plain function, called once per run with no string made.
using AppendText = void (*)(std::string& out, std::string_view text);

// Appends rich text to out: each text run through append_text, each math span through append_math.
void append_rich(std::string& out, std::string_view rich, AppendText append_text, AppendText append_math);

// Math between dollars, "$x$", as Markdown and LaTeX write it inline.
void append_dollar_math(std::string& out, std::string_view latex);

// The pieces one after another, in one string allocated once: a sentence put together
// without a string for each piece.
std::string concat(std::initializer_list<std::string_view> pieces);

// "a", "a and b", "a, b and c": items listed in a sentence.
std::string and_list(const std::vector<std::string>& items);

// The sentence with math spans as $…$ and text as it is: for JSON and plain reading.
std::string rich_to_plain(const std::string& rich);

}  // namespace shadestep
