// libFuzzer target: any bytes through the spec reader, the schema validator and the
// lowering to a BlobTree, then the tree dump and the diagnostics as reefc prints them (text
// with the source line and caret, and SARIF). It never meshes (far too slow to fuzz).
// Timelines (their frames are lowered), contact lists and patterns are parts of a spec:
// the seeds in tests/fuzz/seeds hold each. An input may start with a mode line:
//   "#!json\n"        the rest is a .json spec (the strict JSON reader first)
//   "#!population\n"  three lines (seeds, shard, output template), then a spec: what
//                     `reefc compile --seeds` parses, and each seed's spec text
// Built with -DREEF_FUZZ=ON (clang); run with tests/fuzz/run.sh.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "reef/compiler/compile.hpp"
#include "reef/compiler/dump/tree_dump.hpp"
#include "reef/compiler/population.hpp"
#include "reef/compiler/source/excerpt.hpp"
#include "reef/compiler/source/sarif.hpp"

namespace {

using namespace reef::compiler;

void check_spec(const std::string& text, const std::string& name) {
  const LoadedSpec loaded = load_spec_text(text, name);
  if (loaded.spec) {
    const std::string dump = dump_tree(*loaded.spec);
    if (dump.empty()) __builtin_trap();
  } else if (!loaded.diagnostics.has_errors()) {
    __builtin_trap();  // an invalid spec must say why
  }
  const SourceLines lines(loaded.source);
  for (const Diagnostic& d : loaded.diagnostics.list()) {
    if (d.message.empty()) __builtin_trap();  // every diagnostic explains itself
    const std::string shown = format_text_diagnostic(d, lines, false);
    if (shown.empty()) __builtin_trap();
    for (const char c : shown)
      if (c == '\x1b' || c == '\a') __builtin_trap();  // nothing from the spec reaches a terminal raw
    if (format_diagnostic(d, DiagnosticFormat::github).find('\n') != std::string::npos) __builtin_trap();
  }
  const std::string sarif = format_sarif(loaded.diagnostics.list(), {{name, loaded.source}}, "0");
  if (sarif.empty()) __builtin_trap();
}

// The next line of `rest`, taken off it.
std::string take_line(std::string_view& rest) {
  const std::size_t nl = rest.find('\n');
  const std::string line(rest.substr(0, nl));
  rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
  return line;
}

void check_population(std::string_view rest) {
  const std::string seeds_text = take_line(rest), shard_text = take_line(rest), tmpl = take_line(rest);
  std::string error;
  const auto seeds = parse_seed_list(seeds_text, error);
  if (!seeds && error.empty()) __builtin_trap();  // a refusal says why
  if (seeds) {
    for (std::size_t i = 1; i < seeds->size(); ++i)
      if ((*seeds)[i - 1] >= (*seeds)[i]) __builtin_trap();  // sorted, each seed once
    if (const auto shard = parse_shard(shard_text, error)) {
      const std::vector<std::uint32_t> mine = shard_seeds(*seeds, *shard);
      if (mine.size() > seeds->size()) __builtin_trap();
    }
    if (check_output_template(tmpl, seeds->size()).empty() && !seeds->empty()) {
      const std::string out = expand_output_template(tmpl, "name", seeds->front());
      if (out.find("{seed}") != std::string::npos) __builtin_trap();
    }
  }
  const std::string text(rest);
  std::string where;
  if (const auto slot = locate_seed(text, "fuzz.yaml", where)) check_spec(text_with_seed(text, *slot, 7), "fuzz.yaml");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view input(reinterpret_cast<const char*>(data), size);
  constexpr std::string_view json_mode = "#!json\n", population_mode = "#!population\n";
  if (input.substr(0, json_mode.size()) == json_mode) {
    check_spec(std::string(input.substr(json_mode.size())), "fuzz.json");
  } else if (input.substr(0, population_mode.size()) == population_mode) {
    check_population(input.substr(population_mode.size()));
  } else {
    check_spec(std::string(input), "fuzz.yaml");
  }
  return 0;
}
