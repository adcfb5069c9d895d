#include "templates.h"

#include <kainjow/mustache.hpp>

#include <stdexcept>

#include "error.h"
#include "json_reader.h"

namespace shadestep {

namespace {

// Mustache's data type from JSON: objects, lists, strings and booleans.
kainjow::mustache::data to_data(const nlohmann::json& j) {
  using kainjow::mustache::data;
  if (j.is_object()) {
    data d{data::type::object};
    for (const auto& [key, value] : j.items()) d.set(key, to_data(value));
    return d;
  }
  if (j.is_array()) {
    data list{data::type::list};
    for (const auto& item : j) list.push_back(to_data(item));
    return list;
  }
  if (j.is_string()) return data{j.get<std::string>()};
  if (j.is_boolean()) return j.get<bool>() ? data{data::type::bool_true} : data{data::type::bool_false};
  if (j.is_null()) return data{data::type::bool_false};
  return data{j.dump()};
}

}  // namespace

std::string render_template(const std::string& name, const std::optional<std::string>& override_path,
                            const nlohmann::json& data) {
  std::string text, file = name;
  if (override_path) {
    text = read_input_file(*override_path);
    file = *override_path;
  } else {
    auto embedded = embedded_template(name);
    if (!embedded) throw std::logic_error("no compiled-in template " + name);
    text = std::string(*embedded);
  }
  kainjow::mustache::mustache tmpl{text};
  if (!tmpl.is_valid()) throw InputError(file, "", "invalid template: " + tmpl.error_message());
  std::string out = tmpl.render(to_data(data));
  if (!tmpl.is_valid()) throw InputError(file, "", "invalid template: " + tmpl.error_message());
  return out;
}

}  // namespace shadestep
