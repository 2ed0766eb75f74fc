#pragma once
// Populations' pieces: one spec compiled under many seeds (`reefc compile SPEC --seeds 1-100
// -o 'out/{name}-{seed}.glb'`, run by reef/compiler/api.hpp's run_compile): seed lists,
// shards, output templates, the seed written into the spec's text, and the manifest's hashes.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace reef::compiler {

// "1-100", "1,5,9", "3-7,20": sorted, each seed once. nullopt (and `error`) when malformed
// or outside 0..4294967295, the range of a spec's seed.
std::optional<std::vector<std::uint32_t>> parse_seed_list(std::string_view text, std::string& error);

// `--shard K/N`: the K-th (1-based) of N shards.
struct Shard {
  unsigned index = 1;
  unsigned count = 1;
};
std::optional<Shard> parse_shard(std::string_view text, std::string& error);
// Round-robin over the sorted list: the i-th seed (0-based) goes to shard i % N + 1.
std::vector<std::uint32_t> shard_seeds(const std::vector<std::uint32_t>& seeds, Shard shard);

// An output template may hold {name} (the spec file's stem) and {seed}, nothing else in
// braces; {seed} is required when there is more than one seed. Empty when fine.
std::string check_output_template(const std::string& tmpl, std::size_t seed_count);
std::string expand_output_template(const std::string& tmpl, const std::string& name, std::uint32_t seed);

// Where the spec's top-level seed is written, so that each seed's text is the spec with
// that seed written in: the value's own spelling replaced, or, when the spec has no seed,
// `seed: N` appended as a last line (YAML) or `"seed": N, ` after the opening brace (JSON).
struct SeedSlot {
  std::size_t offset = 0, length = 0;  // the bytes replaced
  std::string prefix, suffix;          // written around the number
};
std::optional<SeedSlot> locate_seed(const std::string& text, const std::string& file, std::string& error);
std::string text_with_seed(const std::string& text, const SeedSlot& slot, std::uint32_t seed);

// SHA-256 of bytes, lower-case hex (as sha256sum prints it).
std::string sha256_hex(std::span<const unsigned char> bytes);

}  // namespace reef::compiler
