#include "reef/compiler/dump/golden.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <span>
#include <sstream>

#include "reef/compiler/dump/tree_diff.hpp"
#include "reef/io/atomic_file.hpp"

namespace reef::compiler {

namespace {

constexpr int kOk = 0, kMismatch = 1, kIo = 2;

int write_golden(const std::string& dump, const std::string& golden, const char* verb, std::ostream& err) {
  // A golden for a new spec often goes in a folder of its own: --update makes it.
  if (const auto parent = std::filesystem::path(golden).parent_path(); !parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec) {
      err << "reefc: error: cannot create the folder " << parent.string() << ": " << ec.message() << "\n";
      return kIo;
    }
  }
  const Status s =
      write_file_atomically(golden, std::span(reinterpret_cast<const unsigned char*>(dump.data()), dump.size()));
  if (!s.ok()) {
    err << "reefc: error: " << s.message << "\n";
    return kIo;
  }
  err << "reefc: " << verb << " " << golden << "\n";
  return kOk;
}

}  // namespace

int check_golden(const std::string& dump, const std::string& spec_name, const std::string& golden, bool update,
                 std::ostream& out, std::ostream& err) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto status = fs::status(golden, ec);
  // Missing is a failed check, not an I/O error: like a mismatch, --update is the fix.
  if (status.type() == fs::file_type::not_found) {
    if (update) return write_golden(dump, golden, "created", err);
    err << "reefc: error: " << golden << ": no such golden file (create it with: reefc tree " << spec_name
        << " --check " << golden << " --update)\n";
    return kMismatch;
  }
  errno = 0;
  std::ifstream in(golden, std::ios::binary);
  std::ostringstream bytes;
  if (ec || fs::is_directory(status) || !in || !(bytes << in.rdbuf())) {
    err << "reefc: error: cannot read the golden '" << golden << "'" << (errno ? std::string(": ") + std::strerror(errno) : "")
        << "\n";
    return kIo;
  }
  const std::string text = bytes.str();
  const nlohmann::json current = nlohmann::json::parse(dump);
  nlohmann::json expected;
  try {
    expected = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // A merge conflict left in a golden reads like this.
    if (update) return write_golden(dump, golden, "rewrote", err);
    err << "reefc: error: " << golden << " is not JSON (" << e.what() << "); rewrite it with --update\n";
    return kMismatch;
  }
  const std::vector<TreeChange> changes = diff_tree_dumps(expected, current);
  if (changes.empty()) {
    // Equal as JSON; --update still makes the bytes canonical.
    if (update && text != dump) return write_golden(dump, golden, "reformatted", err);
    return kOk;
  }
  out << golden << ": the tree of " << spec_name << " differs in " << changes.size()
      << (changes.size() == 1 ? " place" : " places") << " (golden -> now):\n"
      << format_tree_diff(changes);
  if (update) return write_golden(dump, golden, "updated", err);
  err << "reefc: error: " << spec_name << " no longer matches " << golden
      << " (after an intended change, accept it with --update)\n";
  return kMismatch;
}

}  // namespace reef::compiler
