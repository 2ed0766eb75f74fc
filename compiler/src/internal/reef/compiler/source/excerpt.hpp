#pragma once
// Text diagnostics as clang and rustc print them: the message line, then the offending
// source line under a line-number gutter, with a caret (and tildes under a key or scalar)
// at the column. Colour only where asked for.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "reef/compiler/source/diagnostic.hpp"

namespace reef::compiler {

enum class ColourMode : std::uint8_t { automatic, always, never };
// "auto", "always" or "never"; nullopt for anything else.
std::optional<ColourMode> colour_mode_from(std::string_view name);
// always and never as said; auto colours a terminal only, and not when NO_COLOR is set to
// anything but "" (no-color.org) nor when TERM is "dumb". `no_color` and `term` are
// getenv("NO_COLOR") and getenv("TERM"), null when unset.
bool use_colour(ColourMode mode, bool is_terminal, const char* no_color, const char* term = nullptr);

// A file's text split into lines once, for many diagnostics. Views into `text`, which must
// outlive it. A final line break starts no line, as in the reader.
class SourceLines {
 public:
  explicit SourceLines(std::string_view text);
  int count() const { return static_cast<int>(starts_.size()); }
  // Line n (1-based) without its line break (nor a '\r' before it); nullopt past the end.
  std::optional<std::string_view> line(int n) const;

 private:
  std::string_view text_;
  std::vector<std::size_t> starts_;
};

// Every format shows columns as Unicode code points from 1 (SARIF's columnKind
// unicodeCodePoints); the reader counts bytes. Byte column `column` of `line` in code
// points (past the end each byte counts one), and a diagnostic with its column so.
int code_point_column(std::string_view line, int column);
Diagnostic as_shown(const Diagnostic& d, const SourceLines& source);

// LSP positions count UTF-16 code units from 0 (a character beyond U+FFFF is two). Byte
// column `column` (from 1) of `line` as the UTF-16 units before it, and back: the byte
// column where `units` units end (a unit inside a character: that character's start).
// Past the end of the line each byte counts one unit, both ways.
int utf16_offset(std::string_view line, int column);
int byte_column_at_utf16(std::string_view line, int units);

// Where the key or scalar written at byte column `column` (1-based) of `line` ends: the
// byte column just past it (quotes included), or `column` itself when no such token starts
// there (a bracket, a blank, the end of the line).
int token_end_column(std::string_view line, int column);

// What a diagnostic says, without its place and code: "POINTER: MESSAGE (HINT)", as its
// text line words it (not made printable).
std::string diagnostic_body(const Diagnostic& d);

// The diagnostic's one line: format_diagnostic's text form, in bold and red or magenta
// when `colour`.
std::string diagnostic_line(const Diagnostic& d, bool colour);
// The caret block under it (two lines, each ending in '\n'), or "" when the diagnostic
// has no position or its line is not in `source`.
std::string source_excerpt(const Diagnostic& d, const SourceLines& source, bool colour);
// Both, as reefc prints a text diagnostic (ends in '\n').
std::string format_text_diagnostic(const Diagnostic& d, const SourceLines& source, bool colour);

}  // namespace reef::compiler
