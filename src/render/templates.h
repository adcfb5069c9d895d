// The document frames: Mustache templates compiled in, or a lecturer's own file.
#pragma once

#include <functional>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "document/document.h"

namespace shadestep {

// Where rendered text goes, piece by piece.
using Sink = std::function<void(std::string_view)>;

// The compiled-in template at its path below templates/ ("templates/markdown/solution.md.mustache").
std::optional<std::string_view> embedded_template(std::string_view name);

// A template compiled once into a flat list of operations, rendered by walking the list. It
// renders the same bytes as kainjow's Mustache (the tests compare the two): {{x}}, {{{x}}} and
// {{&x}}, sections over lists, objects, true and strings, inverted sections, {{.}}, dotted
// names, comments, set-delimiter tags, and kainjow's standalone lines (a line that holds a
// rendered section tag and otherwise only spaces or tabs is left out). Partials are refused.
class Template {
 public:
  // The compiled-in template `name` (parsed once, then kept), or the file `override_path`
  // when it is set. A template that does not parse is an InputError naming its file.
  static std::shared_ptr<const Template> load(const std::string& name, const std::optional<std::string>& override_path);
  // A compiled-in template's text cut at each of `markers` (lines of the template, or tags,
  // each occurring once, in this order) into the parts between them, each parsed once and
  // kept. Rendering the parts around what the markers stood for gives the bytes of the whole.
  static std::vector<std::shared_ptr<const Template>> parts(const std::string& name,
                                                            const std::vector<std::string>& markers);

  // How {{x}} escapes its value: as it is (shadestep's values are already escaped for their
  // format, so {{x}} = {{{x}}}), or for HTML as kainjow does (& < > " ').
  enum class Escape { None, Html };

  explicit Template(const std::string& text, std::string file, Escape escape = Escape::None);
  ~Template();

  // Renders with Mustache's context stack `layers`, the first at the bottom: a name is looked
  // up in the last layer first.
  void render(std::initializer_list<const TemplateData*> layers, const Sink& sink) const;
  std::string render(std::initializer_list<const TemplateData*> layers) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string file_;
};

}  // namespace shadestep
