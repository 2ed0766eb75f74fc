// The docs keep up with the code: schema/reef.schema.json is what `reefc schema` prints
// today (the schema the code generates), schema/REFERENCE.md is what `reefc schema
// --markdown` prints, every example has a preview image in docs/images/ that the README
// shows, the README and docs/ link to nothing that is gone, every reefc command they show
// still parses, and the README's two commands are what they say (and what CI runs).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "reef/compiler/check/schema.hpp"
#include "reef/compiler/dump/reference.hpp"
#include "support/helpers.hpp"
#include "support/read_text.hpp"
#include "support/run_reefc.hpp"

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
  // The bed's viewer page, which the spec writer's guide shows beside the bed's render.
  known.insert("reef_bed_viewer");
  EXPECT_NE(read_text(root / "docs" / "spec-writers-guide.md").find("images/reef_bed_viewer.png"), std::string::npos)
      << "docs/spec-writers-guide.md does not show the bed's viewer page";
  // No image outlives its example.
  if (fs::exists(root / "docs" / "images"))
    for (const auto& e : fs::directory_iterator(root / "docs" / "images"))
      if (e.path().extension() == ".png") {
        EXPECT_TRUE(known.count(e.path().stem().string())) << e.path().filename() << " belongs to no example";
      }
}

// The README and the pages of docs/, each with its path.
std::vector<fs::path> doc_pages() {
  const fs::path root = test::source_dir();
  std::vector<fs::path> pages{root / "README.md"};
  for (const auto& e : fs::directory_iterator(root / "docs"))
    if (e.path().extension() == ".md") pages.push_back(e.path());
  std::sort(pages.begin(), pages.end());
  return pages;
}

// GitHub's anchor of a heading: lower case, spaces to hyphens, other punctuation dropped.
std::string anchor_of(const std::string& heading) {
  std::string out;
  for (unsigned char c : heading) {
    if (std::isalnum(c)) out += static_cast<char>(std::tolower(c));
    else if (c == ' ' || c == '-') out += '-';
    else if (c == '_') out += '_';
  }
  return out;
}

std::set<std::string> anchors_of(const fs::path& page) {
  std::set<std::string> anchors;
  for (const std::string& line : lines_of(read_text(page))) {
    const std::size_t hashes = line.find_first_not_of('#');
    if (hashes == 0 || hashes == std::string::npos || line[hashes] != ' ') continue;
    anchors.insert(anchor_of(line.substr(hashes + 1)));
  }
  return anchors;
}

TEST(Docs, NoDeadRelativeLinks) {
  const std::regex link(R"(\]\(([^)\s]+)\))");
  std::size_t checked = 0;
  for (const fs::path& page : doc_pages()) {
    const std::string text = read_text(page);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), link); it != std::sregex_iterator(); ++it) {
      const std::string target = (*it)[1];
      if (target.rfind("http://", 0) == 0 || target.rfind("https://", 0) == 0 || target.rfind("mailto:", 0) == 0) continue;
      const std::size_t hash = target.find('#');
      const std::string file = target.substr(0, hash);
      const fs::path resolved = file.empty() ? page : page.parent_path() / file;
      ++checked;
      if (!fs::exists(resolved)) {
        ADD_FAILURE() << page.filename() << " links to " << target << ", which does not exist";
        continue;
      }
      if (hash != std::string::npos && resolved.extension() == ".md") {
        EXPECT_TRUE(anchors_of(resolved).count(target.substr(hash + 1)))
            << page.filename() << " links to " << target << ": no such heading in " << resolved.filename();
      }
    }
  }
  EXPECT_GT(checked, 20u) << "the link pattern found almost nothing";
}

TEST(Docs, HeadingAnchorsAreGitHubs) {
  EXPECT_EQ(anchor_of("Golden tree dumps: `reefc tree --check`"), "golden-tree-dumps-reefc-tree---check");
  EXPECT_EQ(anchor_of("Reef's own CI"), "reefs-own-ci");
  EXPECT_EQ(anchor_of("Populations: one spec, many seeds"), "populations-one-spec-many-seeds");
}

// Every `reefc SUB ...` a page shows in code (a code block's line or an inline code span),
// cut at the first shell operator, with each of its options.
struct ShownCommand {
  std::string page, sub;
  std::vector<std::string> options;
  std::string text;
};

std::vector<ShownCommand> shown_commands() {
  std::vector<ShownCommand> commands;
  const std::regex reefc(R"((?:^|[\s/(`'"])reefc\s+([a-z]+)((?:\s+[^\s]+)*))");
  const std::regex span(R"(`([^`]+)`)");
  for (const fs::path& page : doc_pages()) {
    std::vector<std::string> code;
    bool fenced = false;
    for (const std::string& line : lines_of(read_text(page))) {
      if (line.rfind("```", 0) == 0) {
        fenced = !fenced;
        continue;
      }
      if (fenced || line.rfind("    ", 0) == 0) {
        code.push_back(line);
        continue;
      }
      for (auto it = std::sregex_iterator(line.begin(), line.end(), span); it != std::sregex_iterator(); ++it)
        code.push_back((*it)[1]);
    }
    for (const std::string& c : code) {
      std::smatch m;
      if (!std::regex_search(c, m, reefc)) continue;
      ShownCommand shown{page.filename().string(), m[1], {}, m[0]};
      std::istringstream words(m[2].str());
      for (std::string w; words >> w;) {
        if (w == "&&" || w == "||" || w == "|" || w == ";" || w[0] == '>' || w[0] == '#' || w == "\\") break;
        w.erase(std::remove_if(w.begin(), w.end(), [](char ch) { return ch == '[' || ch == ']' || ch == '(' || ch == ')'; }),
                w.end());
        if (w.size() < 2 || w[0] != '-') continue;
        shown.options.push_back(w.substr(0, w.find('=')));
      }
      commands.push_back(shown);
    }
  }
  return commands;
}

// Whether `help` names `option` as an option (not as the start of a longer one).
bool names_option(const std::string& help, const std::string& option) {
  for (std::size_t at = help.find(option); at != std::string::npos; at = help.find(option, at + 1)) {
    const std::size_t end = at + option.size();
    const bool starts = at == 0 || help[at - 1] == ' ' || help[at - 1] == ',';
    const bool ends = end == help.size() || !(std::isalnum(static_cast<unsigned char>(help[end])) || help[end] == '-');
    if (starts && ends) return true;
  }
  return false;
}

TEST(Docs, EveryShownReefcCommandParses) {
  const test::ReefcRun top = test::run_reefc("--help");
  ASSERT_EQ(top.code, 0) << top.err;
  std::map<std::string, std::string> help;
  const std::vector<ShownCommand> commands = shown_commands();
  std::size_t options = 0;
  for (const ShownCommand& c : commands) {
    if (!help.count(c.sub)) {
      const test::ReefcRun sub = test::run_reefc(c.sub + " --help");
      help[c.sub] = names_option(top.out, c.sub) && sub.code == 0 ? sub.out : "";
    }
    const std::string& h = help[c.sub];
    if (h.empty()) {
      ADD_FAILURE() << c.page << " shows `" << c.text << "`: reefc has no subcommand " << c.sub;
      continue;
    }
    for (const std::string& o : c.options) {
      ++options;
      EXPECT_TRUE(names_option(h, o)) << c.page << " shows `" << c.text << "`: `reefc " << c.sub << " --help` has no " << o;
    }
  }
  EXPECT_GE(help.size(), 5u) << "the docs should show compile, validate, tree, render and schema";
  EXPECT_GT(options, 30u) << "the command pattern found almost no options";
  // The check can fail: an option no subcommand has.
  EXPECT_FALSE(names_option(help["compile"], "--no-such-option"));
  EXPECT_FALSE(names_option(help["compile"], "--qual"));
  EXPECT_TRUE(names_option(help["compile"], "--quality"));
}

// The README's two commands: the lines of a code block that start with tools/setup.sh.
std::vector<std::string> readme_commands() {
  std::vector<std::string> commands;
  for (const std::string& line : lines_of(read_text(fs::path(test::source_dir()) / "README.md")))
    if (line.rfind("    tools/setup.sh", 0) == 0) commands.push_back(line.substr(4));
  return commands;
}

TEST(Docs, TheReadmesFirstCommandBuildsReefcAloneAndCompilesTheAnemone) {
  const std::vector<std::string> commands = readme_commands();
  ASSERT_EQ(commands.size(), 2u);
  const std::string& first = commands[0];
  EXPECT_EQ(first.rfind("tools/setup.sh && ", 0), 0u) << "the first command installs only what reefc needs: " << first;
  EXPECT_NE(first.find(" -DREEF_BUILD_TESTS=OFF "), std::string::npos) << first;
  EXPECT_NE(first.find("cmake --build build -j2 --target reefc && "), std::string::npos) << first;
  EXPECT_EQ(first.find("ctest"), std::string::npos) << first;
  const std::string compile = "./build/reefc compile examples/stomphia_coccinea_72.yaml -o stomphia_coccinea_72.glb";
  EXPECT_EQ(first.substr(first.size() - std::min(first.size(), compile.size())), compile) << first;
  EXPECT_TRUE(fs::exists(fs::path(test::source_dir()) / "examples" / "stomphia_coccinea_72.yaml"));
}

// The first command's configure step, run as the README writes it (into a scratch build
// folder): it needs no test tool and gives no test or benchmark target, only reefc and its
// libraries.
TEST(Docs, TheReadmesFirstConfigureHasNoTestTargets) {
  const std::vector<std::string> commands = readme_commands();
  ASSERT_EQ(commands.size(), 2u);
  const std::string& first = commands[0];
  const std::size_t from = first.find("cmake -S . -B build ");
  ASSERT_NE(from, std::string::npos) << first;
  const std::size_t to = first.find(" && ", from);
  std::string configure = first.substr(from, to - from);
  const fs::path dir = fs::temp_directory_path() / ("reef_first_command_" + std::to_string(::getpid()));
  configure.replace(configure.find("-B build "), 9, "-B " + dir.string() + " ");
  const test::ReefcRun run = test::run_command("cd " + std::string(REEF_SOURCE_DIR) + " && " + configure + " >/dev/null && cmake --build " +
                                               dir.string() + " --target help");
  fs::remove_all(dir);
  ASSERT_EQ(run.code, 0) << configure << "\n" << run.err;
  EXPECT_NE(run.out.find("... reefc"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("_tests"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("... bench"), std::string::npos) << run.out;
}

TEST(Docs, CiRunsTheReadmesSecondCommand) {
  const std::vector<std::string> commands = readme_commands();
  ASSERT_EQ(commands.size(), 2u);
  const std::string& second = commands[1];
  EXPECT_EQ(second.rfind("tools/setup.sh --test && ", 0), 0u) << second;
  // Every build tree it configures is built and tested.
  for (const std::string tree : {"build", "build-asan", "build-tsan"}) {
    EXPECT_NE(second.find("cmake -S . -B " + tree + " "), std::string::npos) << tree;
    EXPECT_NE(second.find("cmake --build " + tree + " -j2"), std::string::npos) << tree;
    EXPECT_NE(second.find("ctest --test-dir " + tree + " --output-on-failure -j2"), std::string::npos) << tree;
  }
  // The Release tree runs everything: no label left out there.
  EXPECT_NE(second.find("ctest --test-dir build --output-on-failure -j2 && "), std::string::npos) << second;
  const test::ReefcRun ci = test::run_command(std::string(REEF_SOURCE_DIR) + "/.ci/run --print");
  ASSERT_EQ(ci.code, 0) << ci.err;
  EXPECT_EQ(ci.out, second + "\n");
}

// The README's first spec validates as it stands.
TEST(Docs, TheReadmesFirstSpecIsValid) {
  std::string spec;
  bool in_section = false;
  for (const std::string& line : lines_of(read_text(fs::path(test::source_dir()) / "README.md"))) {
    if (line.rfind("## ", 0) == 0) {
      if (in_section) break;
      in_section = line == "## A first spec";
      continue;
    }
    if (in_section && line.rfind("    ", 0) == 0) spec += line.substr(4) + "\n";
  }
  ASSERT_NE(spec.find("scene:"), std::string::npos) << "no spec under the README's \"## A first spec\"";
  const fs::path file = fs::temp_directory_path() / ("reef_readme_spec_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(file) << spec;
  const test::ReefcRun v = test::run_reefc("validate " + file.string());
  EXPECT_EQ(v.code, 0) << spec << v.out << v.err;
  fs::remove(file);
}

}  // namespace
}  // namespace reef
