#include "latex.h"

#include <cctype>

namespace shadestep {

std::string latex_escape_text(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '#': case '$': case '%': case '&': case '_': case '{': case '}':
        out += '\\';
        out += c;
        break;
      case '~': out += "\\textasciitilde{}"; break;
      case '^': out += "\\textasciicircum{}"; break;
      case '\\': out += "\\textbackslash{}"; break;
      case '<': out += "\\textless{}"; break;
      case '>': out += "\\textgreater{}"; break;
      case '|': out += "\\textbar{}"; break;
      case '"': out += "\\textquotedbl{}"; break;
      default: out += c;
    }
  }
  return out;
}

std::string latex_name(const std::string& name) {
  bool plain = true, letters_only = true;
  for (unsigned char c : name) {
    plain = plain && std::isalnum(c);
    letters_only = letters_only && std::isalpha(c);
  }
  if (plain && (name.size() == 1 || !letters_only)) {
    // One letter, or a number such as 12 or a label such as P1: written as is,
    // except that a longer one is grouped upright.
    return name.size() == 1 ? name : "\\mathrm{" + name + "}";
  }
  if (plain) return "\\mathrm{" + name + "}";
  return "\\text{" + latex_escape_text(name) + "}";
}

std::string markdown_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (std::string_view("\\`*_[]<>$|#").find(c) != std::string_view::npos) out += '\\';
    out += c;
  }
  return out;
}

}  // namespace shadestep
