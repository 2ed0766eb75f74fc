#include "reef/compiler/source/diagnostic.hpp"

#include "reef/compiler/source/excerpt.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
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

std::string_view code_description(DiagnosticCode code) {
  switch (code) {
    case DiagnosticCode::io_error: return "The file cannot be read.";
    case DiagnosticCode::file_too_large: return "The file is above the size limit.";
    case DiagnosticCode::syntax_error: return "The file is not well-formed YAML or JSON.";
    case DiagnosticCode::too_deep: return "Values are nested beyond the depth limit.";
    case DiagnosticCode::alias_limit: return "Aliases expand beyond the limit.";
    case DiagnosticCode::unknown_alias: return "An alias refers to no anchor.";
    case DiagnosticCode::unsupported_tag: return "A YAML tag Reef does not know.";
    case DiagnosticCode::duplicate_key: return "The same key twice in one mapping.";
    case DiagnosticCode::not_finite: return "NaN or an infinity where a finite number is expected.";
    case DiagnosticCode::type_mismatch: return "A value of the wrong type.";
    case DiagnosticCode::unknown_key: return "A key the schema does not define.";
    case DiagnosticCode::missing_key: return "A required key is absent.";
    case DiagnosticCode::enum_mismatch: return "Not one of the allowed values.";
    case DiagnosticCode::out_of_range: return "A number outside its range.";
    case DiagnosticCode::bad_length: return "A list or string of the wrong length.";
    case DiagnosticCode::bad_format: return "A string not in the expected form.";
    case DiagnosticCode::semantic: return "Valid by the schema, but not buildable.";
    case DiagnosticCode::unknown_name: return "A reference to a name that is not defined.";
    case DiagnosticCode::duplicate_name: return "Two nodes with one name.";
    case DiagnosticCode::limit: return "A size limit of the compiled model.";
    case DiagnosticCode::empty_document: return "The file holds no document.";
    default: break;  // a code added without a description: SARIF then gives none (a test notices)
  }
  return "";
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

namespace {
std::string github_escape(std::string_view s) {
  // GitHub workflow commands: %, CR and LF must be escaped in the message.
  std::string out;
  for (char c : s) {
    if (c == '%') out += "%25";
    else if (c == '\r') out += "%0D";
    else if (c == '\n') out += "%0A";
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
      j["line"] = d.position.line;
      j["column"] = d.position.column;
      j["pointer"] = d.pointer;
      j["code"] = std::string(code_text(d.code));
      j["severity"] = severity;
      j["message"] = d.message;
      if (!d.hint.empty()) j["hint"] = d.hint;
      return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    }
    case DiagnosticFormat::github: {
      std::string out = "::" + severity + " file=" + d.file;
      if (d.position.line > 0) out += ",line=" + std::to_string(d.position.line) + ",col=" + std::to_string(d.position.column);
      out += ",title=" + std::string(code_text(d.code)) + "::";
      if (!d.pointer.empty()) out += github_escape(d.pointer) + ": ";
      return out + github_escape(message);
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
