#include "reef/compiler/population.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "reef/compiler/api/pipeline.hpp"
#include "reef/compiler/api/console.hpp"
#include "reef/compiler/compile.hpp"
#include "reef/compiler/source/input.hpp"
#include "reef/compiler/source/reader.hpp"
#include "reef/io/atomic_file.hpp"
#include "reef/io/read_file.hpp"

namespace reef::compiler {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace {

constexpr std::size_t kMaxSeeds = 1'000'000;  // a typo like 1-4000000000 should not allocate 16 GB

std::optional<std::uint32_t> parse_seed(std::string_view s) {
  std::uint64_t v = 0;
  if (s.empty() || s.size() > 10) return std::nullopt;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size() || v > 0xffffffffULL) return std::nullopt;
  return static_cast<std::uint32_t>(v);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// 1-based line and column (as the reader reports them) to a byte offset.
std::optional<std::size_t> offset_of(const std::string& text, int line, int column) {
  if (line < 1 || column < 1) return std::nullopt;
  std::size_t at = 0;
  for (int l = 1; l < line; ++l) {
    at = text.find('\n', at);
    if (at == std::string::npos) return std::nullopt;
    ++at;
  }
  at += static_cast<std::size_t>(column - 1);
  return at <= text.size() ? std::optional(at) : std::nullopt;
}

}  // namespace

std::optional<std::vector<std::uint32_t>> parse_seed_list(std::string_view text, std::string& error) {
  std::vector<std::uint32_t> seeds;
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    const std::string_view part = trim(text.substr(from, comma - from));
    from = comma + 1;
    const std::size_t dash = part.find('-');
    const auto lo = parse_seed(trim(part.substr(0, dash)));
    const auto hi = dash == std::string_view::npos ? lo : parse_seed(trim(part.substr(dash + 1)));
    if (!lo || !hi) {
      error = "'" + std::string(part) + "' is not a seed (0 to 4294967295) or a range of seeds like 3-7";
      return std::nullopt;
    }
    if (*hi < *lo) {
      error = "the range '" + std::string(part) + "' runs backwards";
      return std::nullopt;
    }
    if (*hi - *lo >= kMaxSeeds || seeds.size() + (*hi - *lo) >= kMaxSeeds) {
      error = "more than " + std::to_string(kMaxSeeds) + " seeds";
      return std::nullopt;
    }
    for (std::uint64_t s = *lo; s <= *hi; ++s) seeds.push_back(static_cast<std::uint32_t>(s));
  }
  std::sort(seeds.begin(), seeds.end());
  seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
  return seeds;
}

std::optional<Shard> parse_shard(std::string_view text, std::string& error) {
  const std::size_t slash = text.find('/');
  const auto k = parse_seed(trim(text.substr(0, slash)));
  const auto n = slash == std::string_view::npos ? std::nullopt : parse_seed(trim(text.substr(slash + 1)));
  if (!k || !n || *k < 1 || *k > *n || *n > 1'000'000) {
    error = "--shard must be K/N with 1 <= K <= N, found '" + std::string(text) + "'";
    return std::nullopt;
  }
  return Shard{*k, *n};
}

std::vector<std::uint32_t> shard_seeds(const std::vector<std::uint32_t>& seeds, Shard shard) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = shard.index - 1; i < seeds.size(); i += shard.count) out.push_back(seeds[i]);
  return out;
}

std::string check_output_template(const std::string& tmpl, std::size_t seed_count) {
  if (tmpl.empty()) return "the output template is empty";
  bool has_seed = false;
  for (std::size_t i = 0; i < tmpl.size(); ++i) {
    if (tmpl[i] == '}') return "a '}' without its '{' in the output template '" + tmpl + "'";
    if (tmpl[i] != '{') continue;
    const std::size_t close = tmpl.find('}', i);
    if (close == std::string::npos) return "a '{' without its '}' in the output template '" + tmpl + "'";
    const std::string key = tmpl.substr(i + 1, close - i - 1);
    if (key == "seed") has_seed = true;
    else if (key != "name")
      return "unknown placeholder '{" + key + "}' in the output template (expected {name} or {seed})";
    i = close;
  }
  if (seed_count > 1 && !has_seed)
    return "the output template '" + tmpl + "' must contain {seed}: there are " + std::to_string(seed_count) +
           " seeds and each needs its own file";
  // A '..' after {seed} takes it out of the path the manifest keys: every seed one file.
  // Seeds are digits, never '.' or '..', so seeds 0 and 1 part exactly when all seeds do.
  const auto key = [&](std::uint32_t seed) { return fs::path(expand_output_template(tmpl, "n", seed)).lexically_normal(); };
  if (seed_count > 1 && key(0) == key(1))
    return "the output template '" + tmpl + "' gives every seed the same file '" + key(0).string() +
           "': a '..' after {seed} takes it out of the path";
  return {};
}

std::string expand_output_template(const std::string& tmpl, const std::string& name, std::uint32_t seed) {
  std::string out;
  for (std::size_t i = 0; i < tmpl.size(); ++i) {
    if (tmpl.compare(i, 6, "{name}") == 0) {
      out += name;
      i += 5;
    } else if (tmpl.compare(i, 6, "{seed}") == 0) {
      out += std::to_string(seed);
      i += 5;
    } else {
      out += tmpl[i];
    }
  }
  return out;
}

std::string text_with_seed(const std::string& text, const SeedSlot& slot, std::uint32_t seed) {
  std::string out = text.substr(0, slot.offset);
  out += slot.prefix;
  out += std::to_string(seed);
  out += slot.suffix;
  out += text.substr(slot.offset + slot.length);
  return out;
}

std::optional<SeedSlot> locate_seed(const std::string& text, const std::string& file, std::string& error) {
  Diagnostics d;
  const std::optional<Value> doc = read_document(text, file, d);
  if (!doc || doc->type != Value::Type::mapping) {
    error = "the spec is not a mapping";
    return std::nullopt;
  }
  SeedSlot slot;
  if (const Value* s = doc->find("seed")) {
    const auto at = offset_of(text, s->position.line, s->position.column);
    if (!at || s->text.empty() || text.compare(*at, s->text.size(), s->text) != 0) {
      error = "cannot find where the spec's seed is written";
      return std::nullopt;
    }
    slot.offset = *at;
    slot.length = s->text.size();
  } else {
    const std::size_t first = text.find_first_not_of(" \t\r\n");
    if (first != std::string::npos && text[first] == '{') {
      slot.offset = first + 1;
      slot.prefix = "\"seed\": ";
      slot.suffix = ", ";
    } else {
      slot.offset = text.size();
      slot.prefix = text.empty() || text.back() == '\n' ? "seed: " : "\nseed: ";
      slot.suffix = "\n";
    }
  }
  // The text is edited, not re-printed, so check that the edit says what it should.
  Diagnostics check;
  const std::optional<Value> edited = read_document(text_with_seed(text, slot, 4294967295u), file, check);
  const Value* seed = edited ? edited->find("seed") : nullptr;
  if (!seed || !seed->is_number() || seed->integer != 4294967295LL ||
      edited->members.size() != doc->members.size() + (doc->find("seed") ? 0 : 1)) {
    error = "cannot write a seed into the spec: give it a top-level 'seed: 1' line";
    return std::nullopt;
  }
  return slot;
}

namespace {

// SHA-256 (FIPS 180-4) fed in pieces, so that a file is hashed without holding it.
class Sha256 {
 public:
  void update(std::span<const unsigned char> bytes) {
    total_ += bytes.size();
    for (unsigned char b : bytes) {
      buffer_[filled_++] = b;
      if (filled_ == 64) {
        block(buffer_);
        filled_ = 0;
      }
    }
  }
  std::string hex() {
    const std::uint64_t bits = total_ * 8;
    // A 1 bit, zeros, and the length in bits, to a whole number of blocks.
    buffer_[filled_++] = 0x80;
    if (filled_ > 56) {
      std::fill(buffer_ + filled_, buffer_ + 64, 0);
      block(buffer_);
      filled_ = 0;
    }
    std::fill(buffer_ + filled_, buffer_ + 56, 0);
    for (int i = 0; i < 8; ++i) buffer_[63 - i] = static_cast<unsigned char>(bits >> (8 * i));
    block(buffer_);
    char out[65];
    for (int i = 0; i < 8; ++i) std::snprintf(out + 8 * i, 9, "%08x", h_[i]);
    return std::string(out, 64);
  }

 private:
  static std::uint32_t rotr(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }
  void block(const unsigned char* p) {
    static constexpr std::uint32_t k[64] = {
        0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5, 0xd807aa98, 0x12835b01,
        0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc,
        0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147,
        0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
        0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116, 0x1e376c08,
        0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3, 0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208,
        0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};
    std::uint32_t w[64];
    for (int i = 0; i < 16; ++i)
      w[i] = std::uint32_t(p[4 * i]) << 24 | std::uint32_t(p[4 * i + 1]) << 16 | std::uint32_t(p[4 * i + 2]) << 8 |
             std::uint32_t(p[4 * i + 3]);
    for (int i = 16; i < 64; ++i) {
      const std::uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
      const std::uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    std::uint32_t a = h_[0], b = h_[1], c = h_[2], d = h_[3], e = h_[4], f = h_[5], g = h_[6], hh = h_[7];
    for (int i = 0; i < 64; ++i) {
      const std::uint32_t t1 = hh + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + k[i] + w[i];
      const std::uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
      hh = g;
      g = f;
      f = e;
      e = d + t1;
      d = c;
      c = b;
      b = a;
      a = t1 + t2;
    }
    h_[0] += a, h_[1] += b, h_[2] += c, h_[3] += d, h_[4] += e, h_[5] += f, h_[6] += g, h_[7] += hh;
  }
  std::uint32_t h_[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  unsigned char buffer_[64] = {};
  std::size_t filled_ = 0;
  std::uint64_t total_ = 0;
};

}  // namespace

std::string sha256_hex(std::span<const unsigned char> bytes) {
  Sha256 h;
  h.update(bytes);
  return h.hex();
}

namespace {
// A file's SHA-256, read a megabyte at a time; empty when it cannot be read whole.
std::string file_sha256(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  Sha256 h;
  std::vector<char> chunk(std::size_t(1) << 20);
  while (in) {
    in.read(chunk.data(), std::streamsize(chunk.size()));
    h.update(std::span(reinterpret_cast<const unsigned char*>(chunk.data()), std::size_t(in.gcount())));
  }
  if (!in.eof()) return {};
  return h.hex();
}
}  // namespace

namespace {

struct Outcome {
  std::uint32_t seed = 0;
  std::string output;
  bool ok = false;
  std::string error;  // one line, for the manifest
  LoadedSpec shown;   // the failure as diagnostics at their lines, for the terminal; none for others
  json entry;         // the manifest line
  std::optional<std::size_t> held;  // a streamed file's most meshes held at once (for stderr: it varies with timing)
};

// A manifest line as a re-run reads it.
struct Recorded {
  json line;
  std::uint64_t seed = 0;
  std::string output, status, spec_hash, quality, reefc, sha256, bin, bin_sha256;
};

// Every manifest line from `path`; lines that do not parse (a run killed mid-write, a
// hand edit) are passed over.
std::vector<Recorded> read_manifest(const fs::path& path) {
  std::vector<Recorded> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    Recorded r;
    r.line = json::parse(line, nullptr, false);
    if (!r.line.is_object() || !r.line.contains("seed") || !r.line["seed"].is_number_unsigned() ||
        !r.line.contains("output") || !r.line["output"].is_string())
      continue;
    const auto text = [&](const char* key) {
      const auto it = r.line.find(key);
      return it != r.line.end() && it->is_string() ? it->get<std::string>() : std::string();
    };
    r.seed = r.line["seed"].get<std::uint64_t>();
    r.output = fs::path(text("output")).lexically_normal().string(), r.status = text("status"), r.spec_hash = text("spec_hash");
    r.quality = text("quality"), r.reefc = text("reefc"), r.sha256 = text("sha256");
    r.bin = text("bin"), r.bin_sha256 = text("bin_sha256");
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace

namespace {

// Everything a population's seeds share, checked before any seed meshes.
struct Population {
  const CompileRequest& request;
  std::vector<std::uint32_t> seeds;  // this shard's
  Shard shard;
  std::string text, name, preset, hash;
  SeedSlot slot;
  const Writer* writer = nullptr;
  std::optional<QualityPreset> quality;
  fs::path manifest;
};

fs::path default_manifest(const std::string& tmpl, Shard shard) {
  // Beside the outputs: in the folder before the template's first placeholder.
  const fs::path dir = fs::path(tmpl.substr(0, tmpl.find('{')) + "x").parent_path();
  const std::string file = shard.count > 1
                               ? "manifest-" + std::to_string(shard.index) + "of" + std::to_string(shard.count) + ".jsonl"
                               : "manifest.jsonl";
  return ((dir.empty() ? fs::path(".") : dir) / file).lexically_normal();
}

// The request's own refusals, before the spec is read.
std::optional<ExitCode> check_arguments(const CompileRequest& r, Population& p) {
  std::string error;
  if (std::string_view(trim(*r.seeds)).empty()) return refuse("--seeds is empty: give seeds such as 1-100 or 1,5,9");
  if (r.json) return refuse("--json does not go with --seeds: the manifest is the summary");
  // The manifest's hashes are what re-runs trust, so the mesh must be the same every time.
  if (r.parallel_mesher) return refuse("--unreproducible-parallel-mesh does not go with --seeds");
  if (r.output == "-") return refuse("--seeds writes a file per seed, not stdout");
  if (r.frame || r.time) return refuse("--frame and --time do not go with --seeds");
  const auto seeds = parse_seed_list(*r.seeds, error);
  if (!seeds) return refuse("--seeds: " + error);
  if (!r.shard.empty()) {
    const auto s = parse_shard(r.shard, error);
    if (!s) return refuse(error);
    p.shard = *s;
  }
  if (std::string e = check_output_template(r.output, seeds->size()); !e.empty()) return refuse(e);
  if (!r.quality.empty()) {
    p.quality = parse_quality(r.quality, error);
    if (!p.quality) return refuse(error);
  }
  p.writer = choose_writer(r.output, r.format, error);
  if (!p.writer) return refuse(error);
  p.seeds = shard_seeds(*seeds, p.shard);
  p.manifest = r.manifest.empty() ? default_manifest(r.output, p.shard) : fs::path(r.manifest).lexically_normal();
  return std::nullopt;
}

// The spec as written must be valid (a seed cannot repair it), its writer able to carry it,
// and its seed findable; the manifest's folder made.
std::optional<ExitCode> check_spec(Population& p) {
  const CompileRequest& r = p.request;
  std::string error;
  const SourceRead read = read_source(r.spec, ReaderLimits{}.max_bytes);
  if (!read.text)
    return refuse(r.spec + (read.too_large ? ": the file is over the size limit of " + std::to_string(ReaderLimits{}.max_bytes) + " bytes"
                                           : ": cannot read the file: " + read.error));
  p.text = *read.text;
  if (const std::string why = cannot_carry_text(*p.writer, p.text, r.spec); !why.empty()) return refuse(why);
  const LoadedSpec base = load_spec_text(p.text, r.spec, {}, r.threads);
  print_diagnostics(base, DiagnosticFormat::text, colour_of(r.colour), std::cerr, STDERR_FILENO);
  if (!base.spec) return ExitCode::invalid;
  if (const std::string why = cannot_carry(*p.writer, base, false); !why.empty()) return refuse(why);
  const auto slot = locate_seed(p.text, r.spec, error);
  if (!slot) return refuse(r.spec + ": " + error);
  p.slot = *slot;
  p.name = fs::path(r.spec).stem().string();
  p.preset = std::string(preset_name(p.quality.value_or(base.spec->preset)));
  p.hash = base.hash;
  std::error_code ec;
  const fs::path dir = p.manifest.has_parent_path() ? p.manifest.parent_path() : fs::path(".");
  if (fs::create_directories(dir, ec); ec) return refuse("cannot make the folder '" + dir.string() + "': " + ec.message());
  return std::nullopt;
}

// What earlier runs recorded: this manifest and its siblings (other shards' manifests).
std::vector<Recorded> recorded_runs(const fs::path& manifest, std::map<std::string, json>& own) {
  const fs::path dir = manifest.has_parent_path() ? manifest.parent_path() : fs::path(".");
  std::vector<fs::path> sources{manifest};
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string f = e.path().filename().string();
    if (f.starts_with("manifest") && f.ends_with(".jsonl") && e.path().lexically_normal() != manifest) sources.push_back(e.path());
  }
  std::vector<Recorded> recorded;
  for (const fs::path& p : sources)
    for (Recorded& j : read_manifest(p)) {
      if (p == manifest) own[j.output] = j.line;
      recorded.push_back(std::move(j));
    }
  return recorded;
}

// Skipped only when the file is still what an ok run of this very spec, quality and reefc
// wrote (a changed spec or an edited file compiles again).
bool still_written(const Population& p, const Recorded& j, Outcome& o) {
  std::error_code ec;
  if (j.output != o.output || j.seed != o.seed || j.status != "ok" || j.spec_hash != p.hash || j.quality != p.preset ||
      j.reefc != kReefVersion || j.sha256.empty() || !fs::exists(o.output, ec))
    return false;
  if (file_sha256(o.output) != j.sha256) return false;
  if (!j.bin.empty() && file_sha256(j.bin) != j.bin_sha256) return false;
  o.ok = true;
  o.entry = j.line;
  return true;
}

Status write_seed_files(const std::vector<FileBytes>& files) {
  for (const FileBytes& f : files) {
    std::error_code ec;  // this thread's own: a failure shows when the write fails
    if (const fs::path out(f.path); out.has_parent_path()) fs::create_directories(out.parent_path(), ec);
  }
  return write_files(files, false);
}

// One seed through the same pipeline as `reefc compile`: the spec's text with the seed
// written in, loaded, meshed, encoded by the output's writer and written.
void compile_seed(const Population& p, Outcome& o, unsigned threads, std::mutex& load_mutex) {
  const CompileRequest& r = p.request;
  LoadedSpec loaded;
  {
    // Loading is not thread-safe (the schema check keeps a regex cache); it is cheap
    // beside meshing, so one seed loads at a time.
    const std::lock_guard lock(load_mutex);
    loaded = load_spec_text(text_with_seed(p.text, p.slot, o.seed), r.spec, {}, threads);
  }
  if (!loaded.spec) {
    for (const Diagnostic& d : loaded.diagnostics.list())
      if (d.severity == Severity::error) o.error += (o.error.empty() ? "" : "; ") + format_diagnostic(d, DiagnosticFormat::text);
    o.shown.source = loaded.source;
    o.shown.diagnostics = loaded.diagnostics;
    return;
  }
  if (loaded.spec->seed != o.seed) {
    o.error = "internal error: the spec read back seed " + std::to_string(loaded.spec->seed);
    return;
  }
  MeshStep step = mesh_step(r, p.quality);
  step.threads = threads;
  step.quiet = true;
  // A static scene streams to its file as `reefc compile` does, holding a few meshes.
  if (p.writer->streams && !loaded.timeline) {
    std::error_code ec;  // this thread's own: a failure shows when the stream opens
    if (const fs::path out(o.output); out.has_parent_path()) fs::create_directories(out.parent_path(), ec);
    step.stream_to = o.output;
  }
  const Built built = mesh_loaded(loaded, r.spec, step);
  if (built.stream && !built.stream->status().ok()) {
    o.error = built.stream->status().message;
    return;
  }
  if (!built.status.ok()) {
    o.error = built.status.message;
    o.shown = item_failures(r.spec, loaded, built);
    return;
  }
  std::size_t triangles = 0;
  if (built.stream) {
    if (const Status s = built.stream->finish(); !s.ok()) {
      o.error = s.message;
      return;
    }
    std::vector<std::string> written{o.output};
    if (const std::string bin = built.stream->companion(); !bin.empty()) written.push_back(bin);
    for (std::size_t i = 0; i < written.size(); ++i) {
      const std::string sum = file_sha256(written[i]);
      if (sum.empty()) {
        o.error = "cannot read back '" + written[i] + "' to hash it";
        return;
      }
      o.entry[i ? "bin_sha256" : "sha256"] = sum;
      if (i) o.entry["bin"] = written[i];
    }
    o.held = built.most_meshes_held;
    for (const std::optional<json>& report : built.reports)
      if (report) triangles += report->at("triangles").get<std::size_t>();
  } else {
    const std::vector<FileBytes> files = p.writer->encode(built.scene(), o.output);
    if (const Status s = write_seed_files(files); !s.ok()) {
      o.error = s.message;
      return;
    }
    o.entry["sha256"] = sha256_hex(files.back().bytes);
    if (files.size() > 1) {
      o.entry["bin"] = files.front().path;
      o.entry["bin_sha256"] = sha256_hex(files.front().bytes);
    }
  }
  o.ok = true;
  for (const NamedMesh& m : built.items) triangles += (m.mesh_of ? built.items.at(*m.mesh_of).mesh : m.mesh).triangles.size();
  if (built.timeline)
    for (const FlipbookItem& item : built.timeline->book.items)
      for (const Mesh& m : item.meshes) triangles += m.triangles.size();
  o.entry["triangles"] = triangles;
}

// Compiles the seeds of `todo` side by side, appending each one's manifest line as it finishes.
void run_seeds(const Population& p, std::vector<Outcome>& outcomes, const std::vector<std::size_t>& todo, std::ofstream& log) {
  const CompileRequest& r = p.request;
  const unsigned hardware = r.threads ? r.threads : std::max(1u, std::thread::hardware_concurrency());
  const unsigned workers = static_cast<unsigned>(std::clamp<std::size_t>(todo.size(), 1, hardware));
  // Spare cores go to a seed's scene items; the bytes are the same at any count.
  const unsigned item_threads = std::max(1u, hardware / workers);
  std::atomic<std::size_t> next{0};
  std::mutex load_mutex, log_mutex;
  std::size_t finished = 0;
  const auto worker = [&] {
    for (std::size_t i = next++; i < todo.size(); i = next++) {
      Outcome& o = outcomes[todo[i]];
      const Clock clock;
      o.entry = json{{"seed", o.seed}, {"output", o.output}};
      try {
        compile_seed(p, o, item_threads, load_mutex);
      } catch (const std::exception& e) {
        // One seed's trouble is not the population's: record it and go on.
        o.ok = false;
        o.error = std::string("internal error: ") + e.what();
      }
      o.entry["seconds"] = std::round(clock.seconds() * 1000) / 1000;
      o.entry["status"] = o.ok ? "ok" : "failed";
      if (!o.ok) o.entry["error"] = o.error;
      o.entry["spec"] = r.spec;
      o.entry["spec_hash"] = p.hash;
      o.entry["quality"] = p.preset;
      o.entry["reefc"] = kReefVersion;
      // Appended as each seed finishes, so a killed run still records what it wrote.
      const std::lock_guard lock(log_mutex);
      log << o.entry.dump() << "\n" << std::flush;
      ++finished;
      if (!r.quiet)
        std::fprintf(stderr, "reefc: seed %u: %s, %.2f s [%zu/%zu]\n", o.seed,
                     o.ok ? (std::to_string(o.entry.value("triangles", 0ULL)) + " triangles" +
                             (o.held ? ", at most " + std::to_string(*o.held) + " mesh(es) held at once" : std::string()))
                                .c_str()
                          : ("failed: " + o.error).c_str(),
                     o.entry.value("seconds", 0.0), finished, todo.size());
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < workers; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
}

// The final manifest: earlier entries of other seeds kept, one line per output, sorted by seed, written whole.
Status write_manifest(const fs::path& manifest, std::map<std::string, json>& own, const std::vector<Outcome>& outcomes) {
  for (const Outcome& o : outcomes) own[o.output] = o.entry;
  std::vector<const json*> lines;
  for (const auto& [output, j] : own) lines.push_back(&j);
  std::stable_sort(lines.begin(), lines.end(),
                   [](const json* a, const json* b) { return a->value("seed", 0LL) < b->value("seed", 0LL); });
  std::string all;
  for (const json* j : lines) all += j->dump() + "\n";
  return write_file_atomically(manifest.string(), std::span(reinterpret_cast<const unsigned char*>(all.data()), all.size()));
}

}  // namespace

ExitCode run_population(const CompileRequest& r) {
  Population p{r, {}, {}, {}, {}, {}, {}, {}, nullptr, {}, {}};
  if (auto code = check_arguments(r, p)) return *code;
  if (auto code = check_spec(p)) return *code;
  std::map<std::string, json> own;  // this manifest's entries by output, the last line winning
  const std::vector<Recorded> recorded = recorded_runs(p.manifest, own);
  std::vector<Outcome> outcomes(p.seeds.size());
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < p.seeds.size(); ++i) {
    Outcome& o = outcomes[i];
    o.seed = p.seeds[i];
    o.output = fs::path(expand_output_template(r.output, p.name, o.seed)).lexically_normal().string();
    if (std::none_of(recorded.begin(), recorded.end(), [&](const Recorded& j) { return still_written(p, j, o); }))
      todo.push_back(i);
  }
  const std::size_t skipped = p.seeds.size() - todo.size();
  if (!r.quiet && skipped)
    std::cerr << "reefc: skipping " << skipped << " of " << p.seeds.size()
              << " seeds: their files are as a manifest records them\n";
  std::ofstream log(p.manifest, std::ios::app);
  if (!log) return refuse(p.manifest.string() + ": cannot write the manifest: " + std::strerror(errno));
  run_seeds(p, outcomes, todo, log);
  log.close();
  if (const Status s = write_manifest(p.manifest, own, outcomes); !s.ok()) return refuse(s.message);
  std::size_t failed = 0;
  for (const Outcome& o : outcomes) failed += o.ok ? 0 : 1;
  if (!r.quiet || failed)
    std::cerr << "reefc: " << p.seeds.size() << " seeds" << (p.shard.count > 1 ? " in shard " + r.shard : "") << ": "
              << p.seeds.size() - skipped - failed << " written, " << skipped << " skipped, " << failed
              << " failed; manifest " << p.manifest.string() << "\n";
  for (const Outcome& o : outcomes) {
    if (o.ok) continue;
    if (o.shown.diagnostics.empty()) {
      std::cerr << "reefc: seed " << o.seed << " failed: " << printable(o.error) << "\n";
      continue;
    }
    std::cerr << "reefc: seed " << o.seed << " failed:\n";
    print_diagnostics(o.shown, DiagnosticFormat::text, colour_of(r.colour), std::cerr, STDERR_FILENO);
  }
  return failed ? ExitCode::invalid : ExitCode::ok;
}

}  // namespace reef::compiler
