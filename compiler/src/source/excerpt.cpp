#include "reef/compiler/source/excerpt.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace reef::compiler {

namespace {

constexpr std::string_view kReset = "\033[0m", kBold = "\033[1m", kRed = "\033[1;31m", kMagenta = "\033[1;35m",
                           kGreen = "\033[1;32m";

constexpr int kTabStop = 4;
// Lines wider than this show a window around the caret, cut with "...".
constexpr std::size_t kMaxCells = 120, kWindowBefore = 40;

bool is_blank(char c) { return c == ' ' || c == '\t'; }
bool is_flow_indicator(char c) { return c == ',' || c == '[' || c == ']' || c == '{' || c == '}'; }

// One source line as the terminal shows it: a cell per character, tabs expanded, control
// characters (a spec's own escape sequences among them) shown as '?'. cell_of[b] is the
// cell of byte b; cell_of[size] the cell just past the end.
// A cell is a byte range of the line, or (`shown` set) one character in its place; no
// string per cell, so a long line's excerpt costs no allocation per character.
struct Cell {
  std::size_t from, size;
  char shown;
};
struct Cells {
  std::vector<Cell> cells;
  std::vector<std::size_t> cell_of;
};

Cells cells_of(std::string_view line) {
  Cells out;
  out.cell_of.resize(line.size() + 1);
  for (std::size_t i = 0; i < line.size();) {
    const auto c = static_cast<unsigned char>(line[i]);
    out.cell_of[i] = out.cells.size();
    if (c == '\t') {
      do out.cells.push_back({i, 1, ' '});
      while (out.cells.size() % kTabStop != 0);
      ++i;
      continue;
    }
    if (c < 0x20 || c == 0x7f) {
      out.cells.push_back({i, 1, '?'});
      ++i;
      continue;
    }
    // A UTF-8 sequence is one cell; a C1 control (U+0080..U+009F) is shown as '?' too.
    std::size_t n = c < 0x80 ? 1 : c >= 0xf0 ? 4 : c >= 0xe0 ? 3 : c >= 0xc0 ? 2 : 1;
    n = std::min(n, line.size() - i);
    for (std::size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(line[i + k]) & 0xc0) != 0x80) n = k;  // a broken sequence ends early
    const bool c1 = c == 0xc2 && n == 2 && static_cast<unsigned char>(line[i + 1]) < 0xa0;
    out.cells.push_back({i, n, c1 ? '?' : '\0'});
    for (std::size_t k = 1; k < n; ++k) out.cell_of[i + k] = out.cells.size() - 1;
    i += n;
  }
  out.cell_of[line.size()] = out.cells.size();
  return out;
}

std::string paint(std::string_view text, std::string_view style, bool colour) {
  if (!colour) return std::string(text);
  return std::string(style) + std::string(text) + std::string(kReset);
}

}  // namespace

std::optional<ColourMode> colour_mode_from(std::string_view name) {
  if (name == "auto") return ColourMode::automatic;
  if (name == "always") return ColourMode::always;
  if (name == "never") return ColourMode::never;
  return std::nullopt;
}

bool use_colour(ColourMode mode, bool is_terminal, const char* no_color, const char* term) {
  if (mode != ColourMode::automatic) return mode == ColourMode::always;
  const bool dumb = term != nullptr && std::string_view(term) == "dumb";  // a terminal that takes no escapes
  return is_terminal && !dumb && (no_color == nullptr || *no_color == '\0');
}

SourceLines::SourceLines(std::string_view text) : text_(text) {
  if (text.empty()) return;
  starts_.push_back(0);
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n' && i + 1 < text.size()) starts_.push_back(i + 1);
}

std::optional<std::string_view> SourceLines::line(int n) const {
  if (n < 1 || n > count()) return std::nullopt;
  const std::size_t begin = starts_[static_cast<std::size_t>(n - 1)];
  std::size_t end = text_.find('\n', begin);
  if (end == std::string_view::npos) end = text_.size();
  if (end > begin && text_[end - 1] == '\r') --end;
  return text_.substr(begin, end - begin);
}

int code_point_column(std::string_view line, int column) {
  int out = 1;
  const std::size_t stop = static_cast<std::size_t>(std::max(column - 1, 0));
  for (std::size_t i = 0; i < stop; ++i)
    if (i >= line.size() || (static_cast<unsigned char>(line[i]) & 0xc0) != 0x80) ++out;
  return out;
}

Diagnostic as_shown(const Diagnostic& d, const SourceLines& source) {
  Diagnostic out = d;
  if (const auto line = source.line(d.position.line); line && d.position.column > 0)
    out.position.column = code_point_column(*line, d.position.column);
  return out;
}

namespace {
// The bytes of the UTF-8 character at byte `at` (1 for a stray byte), cut short by a broken
// sequence or the end of the line, and its UTF-16 units.
std::pair<std::size_t, int> utf8_character(std::string_view line, std::size_t at) {
  const auto c = static_cast<unsigned char>(line[at]);
  std::size_t n = c < 0xc0 ? 1 : c >= 0xf0 ? 4 : c >= 0xe0 ? 3 : 2;
  n = std::min(n, line.size() - at);
  for (std::size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(line[at + k]) & 0xc0) != 0x80) n = k;
  return {n, n == 4 ? 2 : 1};
}
}  // namespace

int utf16_offset(std::string_view line, int column) {
  const std::size_t stop = static_cast<std::size_t>(std::max(column - 1, 0));
  int units = 0;
  std::size_t i = 0;
  while (i < stop && i < line.size()) {
    const auto [n, w] = utf8_character(line, i);
    if (i + n > stop) break;  // a column inside a character: that character's start
    units += w;
    i += n;
  }
  if (stop > line.size()) units += static_cast<int>(stop - line.size());
  return units;
}

int byte_column_at_utf16(std::string_view line, int units) {
  int u = 0;
  std::size_t i = 0;
  while (i < line.size() && u < units) {
    const auto [n, w] = utf8_character(line, i);
    if (u + w > units) break;
    u += w;
    i += n;
  }
  if (i >= line.size() && u < units) i = line.size() + static_cast<std::size_t>(units - u);
  return static_cast<int>(std::min<std::size_t>(i, std::numeric_limits<int>::max() - 1)) + 1;
}

int token_end_column(std::string_view line, int column) {
  if (column < 1 || static_cast<std::size_t>(column - 1) >= line.size()) return column;
  const std::size_t at = static_cast<std::size_t>(column - 1);
  const char c = line[at];
  if (c == '"' || c == '\'') {
    for (std::size_t i = at + 1; i < line.size(); ++i) {
      if (c == '"' && line[i] == '\\') {
        ++i;
      } else if (line[i] == c) {
        if (c == '\'' && i + 1 < line.size() && line[i + 1] == '\'') ++i;  // '' is a quote inside single quotes
        else return static_cast<int>(i) + 2;
      }
    }
    return static_cast<int>(line.size()) + 1;  // the string goes on to the next line: underline to the end of this one
  }
  const bool indicator_alone = (c == '-' || c == '?' || c == ':' || c == '|' || c == '>') &&
                               (at + 1 == line.size() || is_blank(line[at + 1]));
  if (is_blank(c) || c == '#' || is_flow_indicator(c) || indicator_alone) return column;
  // A plain scalar or key: up to ': ', ' #' or a flow indicator, trailing blanks left out.
  std::size_t end = at;
  for (std::size_t i = at; i < line.size(); ++i) {
    const char x = line[i];
    if (is_flow_indicator(x)) break;
    if (x == ':' && (i + 1 == line.size() || is_blank(line[i + 1]))) break;
    if (x == '#' && i > at && is_blank(line[i - 1])) break;
    if (!is_blank(x)) end = i + 1;
  }
  return static_cast<int>(end) + 1;
}

std::string diagnostic_body(const Diagnostic& d) {
  std::string body;
  if (!d.pointer.empty()) body += d.pointer + ": ";
  body += d.message;
  if (!d.hint.empty()) body += " (" + d.hint + ")";
  return body;
}

std::string diagnostic_line(const Diagnostic& d, bool colour) {
  std::string where = printable(d.file);
  if (d.position.line > 0) where += ":" + std::to_string(d.position.line) + ":" + std::to_string(d.position.column);
  where += ":";
  const bool error = d.severity == Severity::error;
  const std::string body = printable(diagnostic_body(d));  // a key or file name may hold escape sequences
  return paint(where, kBold, colour) + " " + paint(error ? "error:" : "warning:", error ? kRed : kMagenta, colour) + " " +
         paint(body, kBold, colour) + " [" + std::string(code_text(d.code)) + "]";
}

std::string source_excerpt(const Diagnostic& d, const SourceLines& source, bool colour) {
  const std::optional<std::string_view> text = source.line(d.position.line);
  if (!text || d.position.column < 1) return {};
  const Cells c = cells_of(*text);
  const std::size_t at = std::min(static_cast<std::size_t>(d.position.column - 1), text->size());
  const std::size_t caret = c.cell_of[at];
  std::size_t end = caret + 1;  // the cells the marker covers: the caret, then tildes
  if (d.token) {
    const auto stop = static_cast<std::size_t>(std::max(token_end_column(*text, d.position.column) - 1, 0));
    end = std::max(end, c.cell_of[std::min(stop, text->size())]);
  }

  // A long line: a window around the caret, so that it stays in view.
  std::size_t first = 0, last = c.cells.size();
  if (c.cells.size() > kMaxCells) {
    first = caret > kWindowBefore ? caret - kWindowBefore : 0;
    last = std::min(c.cells.size(), first + kMaxCells);
    if (last == c.cells.size()) first = last - kMaxCells;
  }
  const std::string before = first > 0 ? "..." : "", after = last < c.cells.size() ? "..." : "";
  std::string shown = before;
  for (std::size_t i = first; i < last; ++i) {
    const Cell& cell = c.cells[i];
    if (cell.shown != '\0') shown += cell.shown;
    else shown.append(*text, cell.from, cell.size);
  }
  shown += after;
  end = std::min(end, std::max(last, caret + 1));

  std::string marker(before.size() + (caret - first), ' ');
  marker += paint("^" + std::string(end - caret - 1, '~'), kGreen, colour);

  const std::string number = std::to_string(d.position.line);
  const std::size_t width = std::max<std::size_t>(3, number.size());
  const std::string gutter(width, ' ');
  return std::string(width - number.size(), ' ') + number + " | " + shown + "\n" + gutter + " | " + marker + "\n";
}

std::string format_text_diagnostic(const Diagnostic& d, const SourceLines& source, bool colour) {
  return diagnostic_line(as_shown(d, source), colour) + "\n" + source_excerpt(d, source, colour);
}

}  // namespace reef::compiler
