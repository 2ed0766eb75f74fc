// `reefc explain CODE`: what a diagnostic code means and what to do, from the same table as
// SARIF's rule help.
#include <iostream>

#include "reef/compiler/api.hpp"
#include "reef/compiler/source/diagnostic.hpp"

namespace reef::compiler {

ExitCode run_explain(const std::string& code) {
  std::vector<std::string> names;
  for (const DiagnosticCode c : all_codes()) names.emplace_back(code_text(c));
  if (code.empty()) {
    for (const DiagnosticCode c : all_codes())
      std::cout << code_text(c) << ": " << code_description(c) << "\n";
    return ExitCode::ok;
  }
  const std::optional<DiagnosticCode> found = code_from_text(code);
  if (!found) {
    std::cerr << "reefc explain: unknown code '" << printable(code) << "'";
    if (const std::string guess = closest_match(code, names); !guess.empty()) std::cerr << " (did you mean '" << guess << "'?)";
    std::cerr << "; 'reefc explain' lists them\n";
    return ExitCode::usage;
  }
  std::cout << code_text(*found) << ": " << code_description(*found) << "\n\n" << code_explanation(*found) << "\n";
  return ExitCode::ok;
}

}  // namespace reef::compiler
