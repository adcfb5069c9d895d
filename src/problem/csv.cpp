#include "problem/csv.h"

#include <fmt/format.h>

#include "problem/error.h"

namespace shadestep {

namespace {

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

}  // namespace

char sniff_csv_separator(std::string_view text) {
  if (starts_with(text, kByteOrderMark)) text.remove_prefix(kByteOrderMark.size());
  size_t commas = 0, semicolons = 0;
  bool quoted = false;
  for (char c : text) {
    if (c == '"')
      quoted = !quoted;  // "" inside quotes toggles twice
    else if (!quoted && (c == '\n' || c == '\r'))
      break;
    else if (!quoted && c == ',')
      ++commas;
    else if (!quoted && c == ';')
      ++semicolons;
  }
  return semicolons > commas ? ';' : ',';
}

std::vector<CsvRecord> parse_csv(const std::string& text, const std::string& file, char separator) {
  std::vector<CsvRecord> records;
  size_t i = 0, line = 1, row = 0;
  if (starts_with(text, kByteOrderMark)) i = kByteOrderMark.size();  // a spreadsheet's byte-order mark
  auto at_line_end = [&](size_t k) { return k >= text.size() || text[k] == '\n' || text.compare(k, 2, "\r\n") == 0; };
  while (i < text.size()) {
    CsvRecord record{line, ++row, {}};
    std::string field;
    bool quoted_field = false;
    for (;;) {
      if (i < text.size() && text[i] == '"' && field.empty() && !quoted_field) {
        quoted_field = true;
        const size_t opened = line;
        for (++i;; ++i) {
          if (i >= text.size())
            throw InputError(file, "", fmt::format("line {}: a quoted field is never closed", opened));
          if (text[i] == '"') {
            if (i + 1 < text.size() && text[i + 1] == '"') {
              field += '"';
              ++i;
              continue;
            }
            ++i;
            break;
          }
          if (text[i] == '\n') ++line;
          field += text[i];
        }
        if (!at_line_end(i) && text[i] != separator) {
          throw InputError(
              file, "",
              fmt::format("line {}: text after a closing quote; a quote inside a quoted field is written \"\"", line));
        }
        continue;
      }
      if (at_line_end(i)) {
        record.fields.push_back(std::move(field));
        if (i < text.size()) i += text[i] == '\r' ? 2 : 1;
        ++line;
        break;
      }
      if (text[i] == separator) {
        record.fields.push_back(std::move(field));
        field.clear();
        quoted_field = false;
        ++i;
        continue;
      }
      if (text[i] == '"') throw InputError(file, "", fmt::format("line {}: a quote inside an unquoted field", line));
      field += text[i++];
    }
    const bool blank = record.fields.size() == 1 && record.fields[0].empty() && !quoted_field;
    if (!blank) records.push_back(std::move(record));
  }
  return records;
}

std::string csv_field(std::string_view s, char separator) {
  const bool plain = s.find_first_of(std::string{'"', '\r', '\n', separator}) == std::string_view::npos &&
                     (s.empty() || (s.front() != ' ' && s.back() != ' '));
  if (plain) return std::string(s);
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string_view trim_blanks(std::string_view s) {
  const size_t a = s.find_first_not_of(" \t");
  if (a == std::string_view::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

std::string ascii_lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

std::string column_letters(size_t k) {
  std::string out;
  for (size_t n = k + 1; n > 0; n = (n - 1) / 26) out.insert(out.begin(), static_cast<char>('A' + (n - 1) % 26));
  return out;
}

}  // namespace shadestep
