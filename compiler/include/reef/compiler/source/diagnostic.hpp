#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "reef/compiler/source/document.hpp"
#include "reef/format.hpp"

namespace reef::compiler {

enum class Severity : std::uint8_t { error, warning };

// Stable diagnostic codes: CI pipelines match on them, so never rename one.
#define REEF_DIAGNOSTIC_CODES(X)                                                      \
  X(io_error, "io-error")                 /* the file cannot be read */               \
  X(file_too_large, "file-too-large")     /* above the size limit */                  \
  X(syntax_error, "syntax-error")         /* not well-formed YAML or JSON */          \
  X(too_deep, "too-deep")                 /* nesting beyond the depth limit */        \
  X(alias_limit, "alias-limit")           /* aliases expand beyond the limit */       \
  X(unknown_alias, "unknown-alias")       /* an alias to no anchor */                 \
  X(unsupported_tag, "unsupported-tag")   /* a YAML tag Reef does not know */         \
  X(duplicate_key, "duplicate-key")       /* the same key twice in one mapping */     \
  X(not_finite, "not-finite")             /* NaN or an infinity */                    \
  X(type_mismatch, "type-mismatch")       /* a value of the wrong type */             \
  X(unknown_key, "unknown-key")           /* a key the schema does not define */      \
  X(missing_key, "missing-key")           /* a required key is absent */              \
  X(enum_mismatch, "enum-mismatch")       /* not one of the allowed values */         \
  X(out_of_range, "out-of-range")         /* a number outside its range */            \
  X(bad_length, "bad-length")             /* a list or string of the wrong length */  \
  X(bad_format, "bad-format")             /* a string not in the expected form */     \
  X(semantic, "semantic")                 /* valid by the schema, but not buildable */ \
  X(unknown_name, "unknown-name")         /* a reference to a name that is not defined */ \
  X(duplicate_name, "duplicate-name")     /* two nodes with one name */               \
  X(limit, "limit")                       /* a size limit of the compiled model */    \
  X(empty_document, "empty-document")     /* the file holds no document */         \
  X(has_no_effect, "has-no-effect")       /* a value that changes nothing (a warning) */ \
  X(outside_bounds, "outside-bounds")     /* an item that misses mesh.bounds (a warning) */ \
  X(too_many, "too-many-diagnostics")     /* the rest of a file's diagnostics, not shown */

enum class DiagnosticCode : std::uint8_t {
#define REEF_X(name, text) name,
  REEF_DIAGNOSTIC_CODES(REEF_X)
#undef REEF_X
};
std::string_view code_text(DiagnosticCode code);
// What a code means, in a few words (SARIF's shortDescription), and at length: why it is
// reported and what to do (SARIF's fullDescription and help, `reefc explain CODE`).
std::string_view code_description(DiagnosticCode code);
std::string_view code_explanation(DiagnosticCode code);
// The code a text such as "unknown-key" names.
std::optional<DiagnosticCode> code_from_text(std::string_view text);
// Every code, in the order of REEF_DIAGNOSTIC_CODES.
std::vector<DiagnosticCode> all_codes();

struct Diagnostic {
  DiagnosticCode code = DiagnosticCode::semantic;
  Severity severity = Severity::error;
  std::string file;
  Position position;
  std::string pointer;  // JSON pointer to the value, "" for the document
  std::string message;  // what was found and what was expected
  std::string hint;     // "did you mean ...", or empty
  bool token = false;   // the position starts the offending key or scalar: the caret underlines it whole
};

class Diagnostics {
 public:
  void add(Diagnostic d) { list_.push_back(std::move(d)); }
  // The diagnostic added, to mark it further (.token); valid until the next add.
  Diagnostic& error(DiagnosticCode code, Position pos, std::string pointer, std::string message, std::string hint = {});
  Diagnostic& warning(DiagnosticCode code, Position pos, std::string pointer, std::string message, std::string hint = {});
  bool has_errors() const;
  bool empty() const { return list_.empty(); }
  const std::vector<Diagnostic>& list() const { return list_; }
  void set_file(const std::string& file);
  // Sorted by position, then code: a stable order for printing and golden tests.
  void sort();
  // Keeps the first `shown` (0: all) and puts in place of the rest one too-many-diagnostics
  // saying how many there were, so that one broken spec cannot flood a log.
  void cap(std::size_t shown);

 private:
  std::vector<Diagnostic> list_;
};

enum class DiagnosticFormat : std::uint8_t { text, json, github };
std::string format_diagnostic(const Diagnostic& d, DiagnosticFormat format);

// Text a spec or a file name contributes, safe to print on a terminal or in a workflow
// command: control characters (C0, DEL, C1) written as escapes (\e, \a, \n, \x7f, \u009b);
// everything else as it is.
std::string printable(std::string_view text);

// The runtime's, so that a kind's builder and the compiler print numbers alike.
using reef::format_number;

// "1 item", "3 items": a count with its noun, singular or plural.
std::string count_of(std::size_t n, std::string_view singular, std::string_view plural);

// Edit distance, for "did you mean".
std::size_t edit_distance(std::string_view a, std::string_view b);
// The closest candidate within a sensible distance, or empty.
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace reef::compiler
