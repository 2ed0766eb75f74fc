// The docs keep up with the code: schema/reef.schema.json is what `reefc schema` prints
// today (the schema the code generates), schema/REFERENCE.md is what `reefc schema
// --markdown` prints, and every example has a preview image in docs/images/ that the
// README shows.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "reef/compiler/check/schema.hpp"
#include "reef/compiler/dump/reference.hpp"
#include "support/helpers.hpp"
#include "support/read_text.hpp"

namespace reef {
namespace {

using test::read_text;

namespace fs = std::filesystem;

const char* const kRefresh = "./build/reefc schema --markdown > schema/REFERENCE.md";
const char* const kRefreshSchema = "./build/reefc schema > schema/reef.schema.json";

// stdout of reefc with `args`, and its exit code.
std::string reefc_stdout(const std::string& args, int& code) {
  const std::string cmd = std::string(REEF_REEFC) + " " + args;
  std::string out;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) {
    code = -1;
    return out;
  }
  std::array<char, 4096> buf{};
  for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0;) out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The examples' file names (examples/NAME.yaml or NAME.json), sorted.
std::vector<fs::path> example_files() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(test::source_dir()) / "examples"))
    if (e.path().extension() == ".yaml" || e.path().extension() == ".json") files.push_back(e.path().filename());
  std::sort(files.begin(), files.end());
  return files;
}

// Empty when the committed file `name` (under the source tree) holds `generated`; else
// where they part, and how to refresh it.
std::string staleness(const std::string& name, const std::string& generated, const char* refresh, const char* by) {
  const fs::path committed_path = fs::path(test::source_dir()) / name;
  if (!fs::exists(committed_path)) return name + " is missing; create it with: " + refresh;
  const std::string committed = read_text(committed_path);
  if (committed == generated) return "";
  const std::vector<std::string> a = lines_of(committed), b = lines_of(generated);
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  std::ostringstream out;
  out << name << " is stale: it differs from `" << by << "` from line " << i + 1 << ":\n"
      << "  committed: " << (i < a.size() ? a[i] : "(end of file)") << "\n"
      << "  generated: " << (i < b.size() ? b[i] : "(end of file)") << "\n"
      << "Refresh it (after building reefc) with: " << refresh;
  return out.str();
}

TEST(Docs, ReferenceIsFresh) {
  int code = 0;
  const std::string generated = reefc_stdout("schema --markdown", code);
  ASSERT_EQ(code, 0);
  EXPECT_EQ(generated, compiler::schema_reference_markdown()) << "reefc and the library print different references";
  const std::string stale = staleness("schema/REFERENCE.md", generated, kRefresh, "reefc schema --markdown");
  EXPECT_TRUE(stale.empty()) << stale;
}

// Editors and ajv read the committed file; the validator reads the schema the code builds.
TEST(Docs, SchemaIsFresh) {
  int code = 0;
  const std::string generated = reefc_stdout("schema", code);
  ASSERT_EQ(code, 0);
  EXPECT_EQ(generated, std::string(compiler::schema_text())) << "reefc and the library print different schemas";
  const std::string stale = staleness("schema/reef.schema.json", generated, kRefreshSchema, "reefc schema");
  EXPECT_TRUE(stale.empty()) << stale;
}

TEST(Docs, ReferenceIsDeterministic) {
  int first_code = 0, second_code = 0;
  const std::string first = reefc_stdout("schema --markdown", first_code);
  const std::string second = reefc_stdout("schema --markdown", second_code);
  EXPECT_EQ(first_code, 0);
  EXPECT_EQ(second_code, 0);
  EXPECT_EQ(first, second);
  EXPECT_EQ(compiler::schema_reference_markdown(), compiler::schema_reference_markdown());
}

// A section for every top-level key and every definition (each node kind, each common
// type), and a sub-table for every nested object of a creature.
TEST(Docs, ReferenceCoversTheSchema) {
  const std::string md = compiler::schema_reference_markdown();
  const nlohmann::json& schema = compiler::schema_json();
  for (const auto& [key, prop] : schema["properties"].items())
    EXPECT_NE(md.find("\n### `" + key + "`\n"), std::string::npos) << "no section for the top-level key " << key;
  for (const auto& [name, def] : schema["definitions"].items()) {
    if (name == "node") {
      EXPECT_NE(md.find("\n## Nodes\n"), std::string::npos);
      continue;
    }
    EXPECT_NE(md.find("\n### `" + name + "`\n"), std::string::npos) << "no section for " << name;
    if (!def.contains("properties")) continue;
    for (const auto& [field, prop] : def["properties"].items()) {
      EXPECT_NE(md.find("| `" + field + "` |"), std::string::npos) << name << "." << field << " is in no table";
      if (prop.contains("properties")) {
        EXPECT_NE(md.find("\n#### `" + name + "." + field + "`\n"), std::string::npos)
            << "no sub-table for " << name << "." << field;
      }
    }
  }
  // Ranges, enums and the number-or-range forms read as such.
  EXPECT_NE(md.find("a number more than 0 and at most 1000"), std::string::npos);
  EXPECT_NE(md.find("one of `wyvill`, `soft_objects`"), std::string::npos);
  EXPECT_NE(md.find("or {min, max}"), std::string::npos);
  EXPECT_NE(md.find("array of 3 numbers"), std::string::npos);
}

TEST(Docs, EveryExampleHasAPreviewInTheReadme) {
  const fs::path root = test::source_dir();
  const std::string readme = read_text(root / "README.md");
  EXPECT_NE(readme.find("schema/REFERENCE.md"), std::string::npos) << "the README should link schema/REFERENCE.md";
  const std::vector<fs::path> examples = example_files();
  ASSERT_FALSE(examples.empty());
  std::set<std::string> known;
  for (const fs::path& example : examples) {
    const std::string name = example.stem().string();
    known.insert(name);
    const std::string image = "docs/images/" + name + ".png";
    const std::string render =
        "./build/reefc render examples/" + example.string() + " -o " + image + " --size 640x480 --quiet";
    const fs::path path = root / image;
    if (!fs::exists(path)) {
      ADD_FAILURE() << image << " is missing; render it with: " << render;
      continue;
    }
    EXPECT_LT(fs::file_size(path), 300u * 1024u) << image << " is over 300 KB";
    EXPECT_EQ(read_text(path).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << image << " is not a PNG";
    EXPECT_NE(readme.find(image), std::string::npos) << "the README does not show " << image;
  }
  // The viewer page's screenshot, which the README's "A page to look at" shows.
  known.insert("viewer");
  EXPECT_NE(readme.find("docs/images/viewer.png"), std::string::npos) << "the README does not show the viewer page";
  // No image outlives its example.
  if (fs::exists(root / "docs" / "images"))
    for (const auto& e : fs::directory_iterator(root / "docs" / "images"))
      if (e.path().extension() == ".png") {
        EXPECT_TRUE(known.count(e.path().stem().string())) << e.path().filename() << " belongs to no example";
      }
}

}  // namespace
}  // namespace reef
