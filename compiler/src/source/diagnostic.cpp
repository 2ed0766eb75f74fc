#include "reef/compiler/source/diagnostic.hpp"

#include "reef/compiler/source/excerpt.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <tuple>

namespace reef::compiler {

std::string_view code_text(DiagnosticCode code) {
  switch (code) {
#define REEF_X(name, text) \
  case DiagnosticCode::name: return text;
    REEF_DIAGNOSTIC_CODES(REEF_X)
#undef REEF_X
  }
  return "unknown";
}

namespace {

// Every code's summary and explanation, in the order of REEF_DIAGNOSTIC_CODES: SARIF's rule
// descriptions and help, and what `reefc explain CODE` prints, all come from here.
struct CodeText {
  DiagnosticCode code;
  std::string_view summary;
  std::string_view explanation;
};

constexpr CodeText kCodeTexts[] = {
    {DiagnosticCode::io_error, "The file cannot be read.",
     "reefc could not read the spec: the file does not exist, is not readable, is a folder or a device, or a read "
     "failed part way. The message gives the system's reason. This is exit code 2, not 1: the spec was never seen. "
     "Check the path, and pass '-' to read the spec from stdin."},
    {DiagnosticCode::file_too_large, "The file is above the size limit.",
     "A spec is read with a size limit (4 MiB), enforced while the bytes arrive, so that a wrong file or an endless "
     "pipe cannot fill the memory. A spec is a few kilobytes: check that this is the file meant, or split a large "
     "scene into several specs."},
    {DiagnosticCode::syntax_error, "The file is not well-formed YAML or JSON.",
     "The text cannot be read as YAML (or, for a .json file, as strict JSON: no comments, no trailing commas, no "
     "single quotes, every string in double quotes). The message says what was found at the position and what was "
     "expected there. Common causes are tabs in the indentation, an unclosed bracket or quote, and a second document "
     "after '---'."},
    {DiagnosticCode::too_deep, "Values are nested beyond the depth limit.",
     "Mappings and lists may nest at most 64 levels deep. Deeper nesting is refused before parsing, so that a "
     "hostile file cannot exhaust the stack. No real spec comes near the limit: look for a runaway generator."},
    {DiagnosticCode::alias_limit, "Aliases expand beyond the limit.",
     "YAML aliases ('*name') copy the value of an anchor ('&name'). Nested aliases can expand exponentially (a "
     "'billion laughs' file), so the values they expand into are limited to 100 000 in all. Write the values out, "
     "or use fewer nested aliases."},
    {DiagnosticCode::unknown_alias, "An alias refers to no anchor.",
     "An alias '*name' must refer to an anchor '&name' written earlier in the file. Either the anchor is misspelt, "
     "comes only later, or is missing; the message says which and suggests the closest anchor name."},
    {DiagnosticCode::unsupported_tag, "A YAML tag Reef does not know.",
     "Reef reads plain YAML values: strings, numbers, booleans, null, lists and mappings. A tag such as '!!binary' "
     "or '!custom' asks for a type Reef has no meaning for. Remove the tag."},
    {DiagnosticCode::duplicate_key, "The same key twice in one mapping.",
     "A mapping holds each key once. YAML loaders disagree on which of two equal keys wins, so Reef refuses both "
     "rather than guess. Keep one of them."},
    {DiagnosticCode::not_finite, "NaN or an infinity where a finite number is expected.",
     "A model needs finite numbers. '.nan', '.inf' and numbers too large for a double (1e999) are refused where a "
     "number is read."},
    {DiagnosticCode::type_mismatch, "A value of the wrong type.",
     "The schema expects another type here: a number where text was written, a list where a mapping was, and so on. "
     "The message names both. 'reefc schema --markdown' lists every key with its type."},
    {DiagnosticCode::unknown_key, "A key the schema does not define.",
     "The key is not one the schema defines at this place. Most often it is a misspelling: the message suggests the "
     "closest key that is allowed (and says when that key is required and missing). Unknown keys are refused rather "
     "than ignored, so that a typo never silently changes nothing."},
    {DiagnosticCode::missing_key, "A required key is absent.",
     "The schema requires this key at this place, and the mapping does not have it. Add it; 'reefc schema "
     "--markdown' gives its type and meaning."},
    {DiagnosticCode::enum_mismatch, "Not one of the allowed values.",
     "The value must be one of a fixed set of words (a kind, a preset, a pattern). The message lists them and "
     "suggests the closest."},
    {DiagnosticCode::out_of_range, "A number outside its range.",
     "The number is outside the range the schema allows for this key (for example a negative radius). The message "
     "gives the range."},
    {DiagnosticCode::bad_length, "A list or string of the wrong length.",
     "A list (a vector of 3 numbers, a colour of 3 or 4) or a string has fewer or more entries than the schema "
     "allows here."},
    {DiagnosticCode::bad_format, "A string not in the expected form.",
     "The string does not match the form the schema expects here, for example a name with characters that are not "
     "allowed or a colour that is not '#rrggbb'."},
    {DiagnosticCode::semantic, "Valid by the schema, but not buildable.",
     "Every value is of the right type and range, but together they describe something Reef cannot build: a "
     "contact between items that do not touch, a timeline whose phases overlap, an item that cannot be meshed. The "
     "message says what and why."},
    {DiagnosticCode::unknown_name, "A reference to a name that is not defined.",
     "A value refers by name to a node, item, anchor or phase that the spec does not define. The message suggests "
     "the closest defined name."},
    {DiagnosticCode::duplicate_name, "Two nodes with one name.",
     "Names are how one part of a spec refers to another, so each must be unique where it is defined. Rename one "
     "of the two."},
    {DiagnosticCode::limit, "A size limit of the compiled model.",
     "The compiled model went past one of its limits: the number of nodes or pattern copies, the triangle budget "
     "(mesh.max_triangles), the time limit, or the number of pieces of a scene item. Raise the limit in the spec, "
     "or make the model smaller."},
    {DiagnosticCode::empty_document, "The file holds no document.",
     "The file is empty, or holds only comments. A spec starts with 'version: 1'."},
    {DiagnosticCode::has_no_effect, "A value that has no effect here.",
     "The spec is valid, but a value it sets changes nothing in the combination it is in: a grid's spacing along "
     "an axis of one copy (a value of its own there, not one spacing written for every axis), a phyllotaxis's "
     "cycle_scale values past its listed cycles. This is a warning: the spec compiles; "
     "'validate --warnings-as-errors' fails on it. Remove the value, or change what makes it void."},
    {DiagnosticCode::outside_bounds, "A scene item that lies wholly outside mesh.bounds.",
     "mesh.bounds declares the box every surface must lie in. This item's own box (which holds all of its surface) "
     "does not meet it, so meshing the item is certain to fail. 'validate' reports it as a warning before any "
     "meshing ('--warnings-as-errors' fails on it). Move the item, or widen mesh.bounds."},
    {DiagnosticCode::too_many, "More diagnostics in the file than are shown.",
     "At most 100 diagnostics are shown for one file (sorted by position), so that one broken or hostile spec "
     "cannot flood a terminal or a CI log. This last one stands for the rest and says how many there were; it "
     "keeps the severity of the worst of them. Fix the first ones and validate again, or pass "
     "'reefc validate --max-diagnostics 0' to see them all."},
};

}  // namespace

std::string_view code_description(DiagnosticCode code) {
  for (const CodeText& t : kCodeTexts)
    if (t.code == code) return t.summary;
  return "";
}

std::string_view code_explanation(DiagnosticCode code) {
  for (const CodeText& t : kCodeTexts)
    if (t.code == code) return t.explanation;
  return "";
}

std::optional<DiagnosticCode> code_from_text(std::string_view text) {
#define REEF_X(name, t) \
  if (text == t) return DiagnosticCode::name;
  REEF_DIAGNOSTIC_CODES(REEF_X)
#undef REEF_X
  return std::nullopt;
}

std::vector<DiagnosticCode> all_codes() {
  return {
#define REEF_X(name, t) DiagnosticCode::name,
      REEF_DIAGNOSTIC_CODES(REEF_X)
#undef REEF_X
  };
}

Diagnostic& Diagnostics::error(DiagnosticCode code, Position pos, std::string pointer, std::string message, std::string hint) {
  list_.push_back({code, Severity::error, {}, pos, std::move(pointer), std::move(message), std::move(hint)});
  return list_.back();
}

Diagnostic& Diagnostics::warning(DiagnosticCode code, Position pos, std::string pointer, std::string message, std::string hint) {
  list_.push_back({code, Severity::warning, {}, pos, std::move(pointer), std::move(message), std::move(hint)});
  return list_.back();
}

bool Diagnostics::has_errors() const {
  return std::any_of(list_.begin(), list_.end(), [](const Diagnostic& d) { return d.severity == Severity::error; });
}

void Diagnostics::set_file(const std::string& file) {
  for (Diagnostic& d : list_)
    if (d.file.empty()) d.file = file;
}

void Diagnostics::sort() {
  std::stable_sort(list_.begin(), list_.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.file, a.position.line, a.position.column, a.pointer) <
           std::tie(b.file, b.position.line, b.position.column, b.pointer);
  });
}

void Diagnostics::cap(std::size_t shown) {
  if (shown == 0 || list_.size() <= shown) return;
  const Diagnostic first = list_[shown];
  const std::size_t rest = list_.size() - shown;
  const bool errors = std::any_of(list_.begin() + static_cast<std::ptrdiff_t>(shown), list_.end(),
                                  [](const Diagnostic& d) { return d.severity == Severity::error; });
  list_.resize(shown);
  Diagnostic& d = errors ? error(DiagnosticCode::too_many, first.position, first.pointer, "")
                         : warning(DiagnosticCode::too_many, first.position, first.pointer, "");
  d.file = first.file;
  d.message = "this and " + count_of(rest - 1, "more diagnostic", "more diagnostics") + " after it are not shown: at most " +
              std::to_string(shown) + " are shown per file";
  d.hint = "fix the first ones and validate again, or pass --max-diagnostics 0 to see them all";
}

std::string printable(std::string_view text) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == 0xc2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
        static_cast<unsigned char>(text[i + 1]) < 0xa0) {  // a C1 control (CSI among them) in UTF-8
      const auto c1 = static_cast<unsigned char>(text[++i]);
      out += "\\u00";
      out += hex[c1 >> 4];
      out += hex[c1 & 15];
      continue;
    }
    if (c >= 0x20 && c != 0x7f) {
      out += static_cast<char>(c);
      continue;
    }
    switch (c) {
      case 0x1b: out += "\\e"; break;
      case '\a': out += "\\a"; break;
      case '\b': out += "\\b"; break;
      case '\t': out += "\\t"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      default:
        out += "\\x";
        out += hex[c >> 4];
        out += hex[c & 15];
    }
  }
  return out;
}

namespace {
// GitHub's workflow commands: a message escapes %, CR and LF; a property value ',' and ':'
// too (they would end the property). Control characters are made printable first.
std::string github_escape(std::string_view s, bool property) {
  std::string out;
  for (char c : printable(s)) {
    if (c == '%') out += "%25";
    else if (c == '\r') out += "%0D";
    else if (c == '\n') out += "%0A";
    else if (property && c == ':') out += "%3A";
    else if (property && c == ',') out += "%2C";
    else out += c;
  }
  return out;
}
}  // namespace

std::string format_diagnostic(const Diagnostic& d, DiagnosticFormat format) {
  const std::string severity = d.severity == Severity::error ? "error" : "warning";
  std::string message = d.message;
  if (!d.hint.empty()) message += " (" + d.hint + ")";
  switch (format) {
    case DiagnosticFormat::text: return diagnostic_line(d, false);
    case DiagnosticFormat::json: {
      nlohmann::ordered_json j;
      j["file"] = d.file;
      if (d.position.line > 0) {  // an I/O error has no position: no line, no column
        j["line"] = d.position.line;
        j["column"] = d.position.column;
      }
      j["pointer"] = d.pointer;
      j["code"] = std::string(code_text(d.code));
      j["severity"] = severity;
      j["message"] = d.message;
      if (!d.hint.empty()) j["hint"] = d.hint;
      return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    }
    case DiagnosticFormat::github: {
      std::string out = "::" + severity + " file=" + github_escape(d.file, true);
      if (d.position.line > 0) out += ",line=" + std::to_string(d.position.line) + ",col=" + std::to_string(d.position.column);
      out += ",title=" + std::string(code_text(d.code)) + "::";
      if (!d.pointer.empty()) out += github_escape(d.pointer, false) + ": ";
      return out + github_escape(message, false);
    }
  }
  return message;
}

std::string count_of(std::size_t n, std::string_view singular, std::string_view plural) {
  return std::to_string(n) + " " + std::string(n == 1 ? singular : plural);
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Optimal string alignment: a swapped pair of letters is one slip, not two.
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::size_t> d((n + 1) * (m + 1));
  auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * (m + 1) + j]; };
  for (std::size_t i = 0; i <= n; ++i) at(i, 0) = i;
  for (std::size_t j = 0; j <= m; ++j) at(0, j) = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
    }
  return at(n, m);
}

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const std::string& c : candidates) {
    // The distance is at least the difference in length: skip the O(n m) table for a
    // candidate that cannot win (a 20 000 character key made this quadratic).
    if ((word.size() > c.size() ? word.size() - c.size() : c.size() - word.size()) >= best_d) continue;
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

}  // namespace reef::compiler
