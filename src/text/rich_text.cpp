#include "text/rich_text.h"

#include <algorithm>

namespace shadestep {

namespace {
constexpr char kOpen = '\x01', kClose = '\x02';
}

std::string math(const std::string& latex) { return std::string(1, kOpen) + latex + kClose; }

std::string list_break() { return std::string(1, kListBreak); }

std::string render_rich(const std::string& rich, const std::function<std::string(const std::string&)>& escape_text,
                        const std::function<std::string(const std::string&)>& wrap_math) {
  std::string out, piece;  // piece: each run in turn, in one buffer
  out.reserve(rich.size() + rich.size() / 4);
  size_t i = 0;
  while (i < rich.size()) {
    const size_t open = rich.find(kOpen, i);
    piece.assign(rich, i, open == std::string::npos ? std::string::npos : open - i);
    out += escape_text(piece);
    if (open == std::string::npos) break;
    const size_t close = rich.find(kClose, open);
    piece.assign(rich, open + 1, close - open - 1);
    out += wrap_math(piece);
    i = close == std::string::npos ? rich.size() : close + 1;
  }
  return out;
}

void append_rich(std::string& out, std::string_view rich, AppendText append_text, AppendText append_math) {
  size_t i = 0;
  while (i < rich.size()) {
    const size_t open = rich.find(kOpen, i);
    append_text(out, rich.substr(i, open == std::string_view::npos ? std::string_view::npos : open - i));
    if (open == std::string_view::npos) break;
    const size_t close = rich.find(kClose, open);
    append_math(out, rich.substr(open + 1, close == std::string_view::npos ? std::string_view::npos : close - open - 1));
    i = close == std::string_view::npos ? rich.size() : close + 1;
  }
}

void append_dollar_math(std::string& out, std::string_view latex) {
  out += '$';
  out += latex;
  out += '$';
}

std::string rich_to_plain(const std::string& rich) {
  auto plain = [](std::string s) {
    s.erase(std::remove(s.begin(), s.end(), kListBreak), s.end());
    return s;
  };
  return render_rich(rich, plain,
                     [](const std::string& m) { return "$" + m + "$"; });
}

std::string concat(std::initializer_list<std::string_view> pieces) {
  size_t size = 0;
  for (std::string_view piece : pieces) size += piece.size();
  std::string out;
  out.reserve(size);
  for (std::string_view piece : pieces) out += piece;
  return out;
}

std::string and_list(const std::vector<std::string>& items) {
  std::string s;
  for (size_t i = 0; i < items.size(); ++i) s += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
  return s;
}

}  // namespace shadestep
