// `reefc merge`: shards of one spec's items (compile --shard K/N) back into the one file.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <stdexcept>

#include "reef/compiler/api.hpp"
#include "reef/compiler/api/console.hpp"
#include "reef/compiler/api/pipeline.hpp"
#include "reef/export/gltf.hpp"
#include "reef/io/read_file.hpp"

namespace reef::compiler {

namespace {

namespace fs = std::filesystem;

// What a shard's file says of itself (asset.extras, written by compile --shard).
constexpr const char* kShard = "shard";
constexpr const char* kShardItems = "shard_items";
constexpr const char* kItem = "item";  // a node's

ExitCode bad_parts(const std::string& message) {
  std::cerr << "reefc merge: error: " << printable(message) << "\n";
  return ExitCode::invalid;
}

std::optional<std::size_t> parse_count(const std::string& s) {
  if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  return std::stoul(s);
}

struct PartInfo {
  Shard shard;
  std::size_t items = 0;
};

// Its shard and item count; empty `why` when the part says both.
PartInfo info_of(const std::string& path, const GltfPart& part, std::string& why) {
  PartInfo info;
  const auto shard = part.extras.find(kShard);
  const auto items = part.extras.find(kShardItems);
  std::string error;
  const std::optional<Shard> s = shard == part.extras.end() ? std::nullopt : parse_shard(shard->second, error);
  const std::optional<std::size_t> n = items == part.extras.end() ? std::nullopt : parse_count(items->second);
  if (!s || !n) {
    why = path + " is not a part written by reefc compile --shard K/N: its asset.extras name no shard";
    return info;
  }
  info.shard = *s;
  info.items = *n;
  return info;
}

// The first asset field in which two parts differ, said; empty when they agree but for the shard.
std::string difference(const GltfPart& a, const GltfPart& b) {
  if (a.generator != b.generator) return "the generator is '" + a.generator + "' against '" + b.generator + "'";
  std::set<std::string> keys;
  for (const auto& [k, v] : a.extras) keys.insert(k);
  for (const auto& [k, v] : b.extras) keys.insert(k);
  for (const std::string& k : keys) {
    if (k == kShard) continue;
    const auto x = a.extras.find(k), y = b.extras.find(k);
    const std::string vx = x == a.extras.end() ? "(none)" : x->second, vy = y == b.extras.end() ? "(none)" : y->second;
    if (vx != vy) return k + " is '" + vx + "' against '" + vy + "'";
  }
  return {};
}

// Every shard 1..N once, all from one spec with one set of options.
std::string check_shards(const std::vector<std::string>& paths, const std::vector<GltfPart>& parts, const std::vector<PartInfo>& info) {
  std::map<unsigned, std::size_t> by_shard;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (const std::string d = difference(parts[0], parts[i]); !d.empty())
      return paths[i] + " and " + paths[0] + " are parts of different specs or options: " + d;
    if (info[i].shard.count != info[0].shard.count)
      return paths[i] + " is one of " + std::to_string(info[i].shard.count) + " shards, " + paths[0] + " one of " +
             std::to_string(info[0].shard.count);
    const auto [it, fresh] = by_shard.try_emplace(info[i].shard.index, i);
    if (!fresh)
      return paths[it->second] + " and " + paths[i] + " are both shard " + std::to_string(info[i].shard.index) + "/" +
             std::to_string(info[i].shard.count);
  }
  std::string missing, given;
  for (unsigned k = 1; k <= info[0].shard.count; ++k)
    if (!by_shard.count(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(info[0].shard.count);
  for (const auto& [k, i] : by_shard) given += (given.empty() ? "" : ", ") + std::to_string(k);
  if (!missing.empty()) return "shard " + missing + " missing (given: shards " + given + ")";
  return {};
}

// Each item of the whole once, from the node that holds it.
std::string pick_items(const std::vector<std::string>& paths, const std::vector<GltfPart>& parts, std::size_t items,
                       std::vector<GltfPick>& picks) {
  std::vector<std::optional<GltfPick>> at(items);
  for (std::size_t p = 0; p < parts.size(); ++p)
    for (std::size_t n = 0; n < parts[p].node_extras.size(); ++n) {
      const auto it = parts[p].node_extras[n].find(kItem);
      const std::optional<std::size_t> i = it == parts[p].node_extras[n].end() ? std::nullopt : parse_count(it->second);
      if (!i || *i >= items)
        return paths[p] + ": node " + std::to_string(n) + " names no item of the " + std::to_string(items) + " (its extras.item)";
      if (at[*i]) return "item " + std::to_string(*i) + " is in both " + paths[at[*i]->part] + " and " + paths[p];
      at[*i] = GltfPick{p, n};
    }
  for (std::size_t i = 0; i < items; ++i) {
    if (!at[i]) return "item " + std::to_string(i) + " of " + std::to_string(items) + " is in no part";
    picks.push_back(*at[i]);
  }
  return {};
}

}  // namespace

ExitCode run_merge(const MergeRequest& r) {
  const bool to_stdout = r.output == "-";
  const Writer* w = to_stdout ? writer_named("glb") : writer_for_path(r.output);
  if (!w || (w->extension != ".glb" && w->extension != ".gltf"))
    return refuse("merge writes a .glb, or a .gltf with its .bin, found '" + r.output + "'");
  if (!to_stdout)
    if (const std::string why = unwritable(r.output); !why.empty()) return refuse(why);
  if (r.parts.empty()) return refuse("merge needs the parts that compile --shard K/N wrote");
  std::vector<GltfPart> parts(r.parts.size());
  std::vector<PartInfo> info(r.parts.size());
  for (std::size_t i = 0; i < r.parts.size(); ++i) {
    const std::optional<std::string> bytes = read_file(r.parts[i]);
    if (!bytes) return refuse("cannot read '" + r.parts[i] + "': " + std::strerror(errno));
    if (Status s = read_gltf_part({bytes->begin(), bytes->end()}, parts[i]); !s.ok()) return bad_parts(r.parts[i] + ": " + s.message);
    std::string why;
    info[i] = info_of(r.parts[i], parts[i], why);
    if (!why.empty()) return bad_parts(why);
  }
  if (const std::string why = check_shards(r.parts, parts, info); !why.empty()) return bad_parts(why);
  std::vector<GltfPick> picks;
  if (const std::string why = pick_items(r.parts, parts, info[0].items, picks); !why.empty()) return bad_parts(why);
  std::map<std::string, std::string> extras = parts[0].extras;
  extras.erase(kShard);
  extras.erase(kShardItems);
  const bool binary = w->extension == ".glb";
  const fs::path bin = fs::path(r.output).replace_extension(".bin");
  GltfBytes bytes;
  try {
    bytes = assemble_gltf(parts, picks, parts[0].generator, extras, binary, bin.filename().string());
  } catch (const std::out_of_range&) {
    return bad_parts("a part's meshes point past its buffers: not as compile --shard wrote it");
  }
  std::vector<FileBytes> files;
  if (!binary) files.push_back({bin.string(), std::move(bytes.bin)});
  files.push_back({r.output, std::move(bytes.main)});
  if (const Status s = write_files(files, to_stdout); !s.ok()) return refuse(s.message);
  return ExitCode::ok;
}

}  // namespace reef::compiler
