#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "reef/compiler/source/diagnostic.hpp"
#include "reef/compiler/source/document.hpp"

namespace reef::compiler {

struct ReaderLimits {
  std::size_t max_bytes = 4u << 20;        // larger files are refused before parsing
  int max_depth = 64;                      // nesting of mappings and sequences
  std::size_t max_alias_nodes = 100'000;   // values that aliases may expand into, in all
  std::size_t max_diagnostics = 100;       // shown per file, the rest counted in one (0: all)
};

// Parses YAML (and so JSON, which yaml-cpp also reads) into a Document. Errors go to
// `diagnostics`; nullopt when nothing usable was read.
std::optional<Value> read_document(std::string_view text, const std::string& file, Diagnostics& diagnostics,
                                   const ReaderLimits& limits = {});

}  // namespace reef::compiler
