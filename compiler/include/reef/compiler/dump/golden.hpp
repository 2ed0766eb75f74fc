#pragma once
// `reefc tree SPEC --check GOLDEN [--update]`: a spec's tree dump against a golden file
// kept in the user's own repository.
#include <ostream>
#include <string>

namespace reef::compiler {

// Compares `dump` (dump_tree's output for `spec_name`) with the file at `golden`. A match
// is equality as JSON: line endings, indentation and key order do not count. Prints the
// structural diff (golden -> current) to `out` and what went wrong to `err`.
//
// Returns the exit code: 0 when they match, or with `update` once the golden holds `dump`
// (written atomically; an equal golden is left alone unless its bytes differ); 1 when they
// differ, when the golden is missing or is not JSON (all fixed by --update); 2 when the
// golden exists but cannot be read, or cannot be written.
int check_golden(const std::string& dump, const std::string& spec_name, const std::string& golden, bool update,
                 std::ostream& out, std::ostream& err);

}  // namespace reef::compiler
