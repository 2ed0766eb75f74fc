// libFuzzer target: any bytes through the spec reader, the schema validator and the
// lowering to a BlobTree, then the tree dump and the diagnostics as reefc prints them (text
// with the source line and caret, and SARIF). It never meshes (far too slow to fuzz).
// Built with -DREEF_FUZZ=ON (clang); run with tests/fuzz/run.sh.
#include <cstddef>
#include <cstdint>
#include <string>

#include "reef/compiler/compile.hpp"
#include "reef/compiler/dump/tree_dump.hpp"
#include "reef/compiler/source/excerpt.hpp"
#include "reef/compiler/source/sarif.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const reef::compiler::LoadedSpec loaded = reef::compiler::load_spec_text(text, "fuzz.yaml");
  if (loaded.spec) {
    const std::string dump = reef::compiler::dump_tree(*loaded.spec);
    if (dump.empty()) __builtin_trap();
  } else if (!loaded.diagnostics.has_errors()) {
    __builtin_trap();  // an invalid spec must say why
  }
  const reef::compiler::SourceLines lines(loaded.source);
  for (const reef::compiler::Diagnostic& d : loaded.diagnostics.list()) {
    if (d.message.empty()) __builtin_trap();  // every diagnostic explains itself
    if (reef::compiler::format_text_diagnostic(d, lines, true).empty()) __builtin_trap();
  }
  const std::string sarif = reef::compiler::format_sarif(loaded.diagnostics.list(), {{"fuzz.yaml", loaded.source}}, "0");
  if (sarif.empty()) __builtin_trap();
  return 0;
}
