#pragma once
// SARIF 2.1.0 (OASIS): one log, one run of reefc, for the diagnostics of every file
// validated, as GitHub code scanning and other SARIF viewers read it.
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "reef/compiler/source/diagnostic.hpp"

namespace reef::compiler {

// A file's text by its name (Diagnostic::file), for the columns and the token spans.
using SourceTexts = std::map<std::string, std::string_view, std::less<>>;

// The log as JSON text. Rules are every code of REEF_DIAGNOSTIC_CODES; each result has its
// rule, level, message, its file and (when known) its line and column, and the JSON pointer
// in its properties. Columns count Unicode code points (run.columnKind), converted from the
// reader's byte columns with the file's text when it is in `sources`.
std::string format_sarif(const std::vector<Diagnostic>& diagnostics, const SourceTexts& sources,
                         std::string_view tool_version);

// A file name as a SARIF artifact URI: a relative path stays relative (percent-encoded),
// an absolute one becomes a file:// URI.
std::string sarif_uri(std::string_view path);

}  // namespace reef::compiler
