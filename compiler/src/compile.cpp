#include "reef/compiler/compile.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <cstdio>
#include <map>
#include <mutex>
#include <span>
#include <thread>

#include "reef/compiler/dump/tree_dump.hpp"
#include "reef/compiler/mesh_in_order.hpp"
#include "reef/compiler/population.hpp"

#include "reef/compiler/check/schema.hpp"
#include "reef/compiler/check/warnings.hpp"
#include "reef/compiler/source/input.hpp"
#include "reef/compiler/lower/creatures.hpp"

namespace reef::compiler {

namespace {
std::string fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}
// Every frame of a timeline must lower like any spec.
void check_timeline(const Value& doc, LoadedSpec& out, Diagnostics& local, unsigned threads) {
  out.timeline = read_timeline(doc, local);
  if (!out.timeline) return;
  const auto start = std::chrono::steady_clock::now();
  if (auto frames = lower_frames(doc, *out.timeline, threads, local))
    out.frames = std::make_shared<const std::vector<CompiledSpec>>(std::move(*frames));
  out.frames_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.document = std::make_shared<const Value>(doc);
}

void load_into(LoadedSpec& out, const std::string& name, const ReaderLimits& limits, unsigned threads) {
  std::optional<Value> doc = read_document(out.source, name, out.diagnostics, limits);
  if (!doc || out.diagnostics.has_errors()) return;
  Diagnostics local;
  if (validate_against_schema(*doc, local)) {
    out.spec = lower_spec(*doc, local);
    if (out.spec) warn_about(*doc, *out.spec, local);
    if (out.spec && doc->find("timeline")) {
      // A track names its item by its place in the scene list, which a bed's instances shift.
      const auto bed = std::find_if(out.spec->items.begin(), out.spec->items.end(),
                                    [](const SceneItem& i) { return !i.bed.empty(); });
      if (bed != out.spec->items.end())
        local.error(DiagnosticCode::semantic, doc->find("timeline")->position, "/timeline",
                    "a timeline does not go with a bed yet (its tracks name items by their place in the scene, "
                    "which a bed's instances shift): expected a spec with one or the other");
      else
        check_timeline(*doc, out, local, threads);
    }
  }
  local.set_file(name);
  for (const Diagnostic& d : local.list()) out.diagnostics.add(d);
  if (out.diagnostics.has_errors()) out.spec.reset();
}
}  // namespace

LoadedSpec load_spec_text(const std::string& text, const std::string& name, const ReaderLimits& limits, unsigned threads) {
  LoadedSpec out;
  out.hash = fnv1a(text);
  out.source = text;
  load_into(out, name, limits, threads);
  out.diagnostics.sort();
  out.diagnostics.cap(limits.max_diagnostics);
  return out;
}

LoadedSpec load_spec(const std::string& path, const ReaderLimits& limits, unsigned threads) {
  return load_spec_read(read_source(path, limits.max_bytes), path, limits, threads);
}

LoadedSpec load_spec_read(const SourceRead& read, const std::string& path, const ReaderLimits& limits, unsigned threads) {
  if (read.text) return load_spec_text(*read.text, source_name(path), limits, threads);
  LoadedSpec out;
  if (read.too_large) {
    const std::string size = read.size > limits.max_bytes + 1 ? std::to_string(read.size) : "more than " + std::to_string(limits.max_bytes);
    out.diagnostics.error(DiagnosticCode::file_too_large, {}, "",
                          "the file has " + size + " bytes, over the limit of " + std::to_string(limits.max_bytes),
                          "a spec is a few kilobytes; split a large scene, or check that this is the file meant");
  } else {
    out.io_failed = true;
    out.diagnostics.error(DiagnosticCode::io_error, {}, "", "cannot read the file: " + read.error);
  }
  out.diagnostics.set_file(source_name(path));
  return out;
}

Status check_item_pieces(const SceneItem& item, std::size_t found) {
  Status s = check_pieces(found, item.pieces);
  if (s.ok()) return s;
  if (item.creature) s.message += " (a " + item.kind + " is always one piece)";
  else
    s.message += " (" + item.pointer + "/pieces says " + std::to_string(item.pieces) + "; pieces: any accepts any number)";
  return s;
}

namespace {

// An item's shape (below the affine map at its root: its own transform, or a placement
// such as a bed's) and where that map puts it.
struct ItemShape {
  NodeId node = 0;
  std::optional<mat4> placement;
};

ItemShape shape_of(const CompiledSpec& spec, const SceneItem& item) {
  const Node& root = spec.tree.node(item.root);
  const auto* a = std::get_if<Affine>(&root.data);
  if (a && root.children.size() == 1) return {root.children[0], a->forward};
  return {item.root, std::nullopt};
}

// The jobs of one meshing: each a slot of `out` whose mesh is made (the first of its
// alike items among those meshed), each other slot naming its job's.
std::vector<std::size_t> plan_jobs(const CompiledSpec& spec, const std::vector<std::size_t>& first,
                                   const std::vector<std::size_t>& chosen, std::vector<ItemMesh>& out) {
  std::map<std::size_t, std::size_t> slot_of_group;
  std::vector<std::size_t> jobs;
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    out[k].item = chosen[k];
    out[k].name = spec.items[chosen[k]].name;
    const auto [it, fresh] = slot_of_group.try_emplace(first[chosen[k]], k);
    if (fresh) jobs.push_back(k);
    else out[k].mesh_of = it->second;
  }
  return jobs;
}

}  // namespace

std::vector<std::size_t> alike_items(const CompiledSpec& spec) {
  std::vector<std::size_t> first(spec.items.size());
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < spec.items.size(); ++i) {
    first[i] = i;
    if (spec.bounds) continue;
    // Hashed: a bed's hundreds of creatures would otherwise keep every form in memory at once.
    const std::string form = shape_form(spec.tree, shape_of(spec, spec.items[i]).node) + "\npieces " + std::to_string(spec.items[i].pieces);
    const std::string key = sha256_hex(std::span(reinterpret_cast<const unsigned char*>(form.data()), form.size()));
    first[i] = seen.try_emplace(key, i).first->second;
  }
  return first;
}

Mesh item_world_mesh(const std::vector<ItemMesh>& results, std::size_t k) {
  const ItemMesh& m = results.at(k);
  const Mesh& mesh = m.mesh_of ? results.at(*m.mesh_of).result.mesh : m.result.mesh;
  return m.placement ? moved_mesh(mesh, *m.placement) : mesh;
}

double item_cost(const CompiledSpec& spec, std::size_t item) {
  double nodes = 0, primitives = 0;
  std::vector<NodeId> stack{spec.items.at(item).root};
  while (!stack.empty()) {
    const Node& n = spec.tree.node(stack.back());
    stack.pop_back();
    ++nodes;
    if (is_primitive(kind_of(n.data))) ++primitives;
    stack.insert(stack.end(), n.children.begin(), n.children.end());
  }
  return nodes * std::max(1.0, primitives);
}

std::vector<std::size_t> shard_items(const CompiledSpec& spec, std::uint32_t k, std::uint32_t n) {
  const std::vector<std::size_t> first = alike_items(spec);
  std::vector<std::pair<double, std::size_t>> groups;  // cost, first item
  for (std::size_t i = 0; i < first.size(); ++i)
    if (first[i] == i) groups.emplace_back(item_cost(spec, i), i);
  std::stable_sort(groups.begin(), groups.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<double> load(n, 0.0);
  std::vector<std::uint32_t> owner(first.size(), 0);
  for (const auto& [cost, leader] : groups) {
    const auto least = static_cast<std::uint32_t>(std::min_element(load.begin(), load.end()) - load.begin());
    owner[leader] = least;
    load[least] += cost;
  }
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < first.size(); ++i)
    if (owner[first[i]] + 1 == k) out.push_back(i);
  return out;
}

std::size_t distinct_meshes(const CompiledSpec& spec) {
  const std::vector<std::size_t> first = alike_items(spec);
  std::size_t n = 0;
  for (std::size_t i = 0; i < first.size(); ++i) n += first[i] == i;
  return n;
}

namespace {

// The hand-out of one meshing: slots go to `done` in order as they finish; a mesh is begun
// only while fewer than `window` are made and not handed out.
class HandOut {
 public:
  HandOut(std::vector<ItemMesh>& out, const std::vector<std::size_t>& jobs, const InOrder& in_order, std::size_t window)
      : out_(out), jobs_(jobs), in_order_(in_order), window_(window), finished_(out.size(), 0) {}
  // Waits until job j may begin; false once a worker has failed.
  bool wait_for_room(std::size_t j) {
    std::unique_lock lock(mutex_);
    room_.wait(lock, [&] { return failure_ || j < jobs_handed_ + window_; });
    return !failure_;
  }
  void finished(std::size_t slot) {
    std::lock_guard lock(mutex_);
    finished_[slot] = 1;
    most_held_ = std::max(most_held_, ++held_);
    // After a failure nothing more goes out: the writer that threw is not called again.
    while (!failure_ && handed_ < out_.size() && (out_[handed_].mesh_of || finished_[handed_])) {
      try {
        hand(handed_++);
      } catch (...) {
        failure_ = std::current_exception();
      }
    }
    room_.notify_all();
  }
  // A worker's exception (a hand-out's writer out of memory or disk, say): the others take
  // no more jobs and the caller gets it once they have stopped.
  void fail(std::exception_ptr e) {
    std::lock_guard lock(mutex_);
    if (!failure_) failure_ = e;
    room_.notify_all();
  }
  void rethrow() const {
    if (failure_) std::rethrow_exception(failure_);
  }
  std::size_t most_held() const { return most_held_; }

 private:
  void hand(std::size_t k) {
    ItemMesh& m = out_[k];
    if (m.mesh_of) {
      const ItemMesh& shown = out_[*m.mesh_of];
      m.result.status = shown.result.status;
      m.result.report = shown.result.report;
    }
    if (in_order_.done) in_order_.done(out_, k);
    if (m.mesh_of) return;
    ++jobs_handed_;
    if (!in_order_.ahead_per_thread) return;
    m.result.mesh = Mesh{};
    --held_;
  }
  std::vector<ItemMesh>& out_;
  const std::vector<std::size_t>& jobs_;
  const InOrder& in_order_;
  const std::size_t window_;
  std::mutex mutex_;
  std::condition_variable room_;
  std::vector<char> finished_;
  std::size_t handed_ = 0, jobs_handed_ = 0, held_ = 0, most_held_ = 0;
  std::exception_ptr failure_;
};

}  // namespace

std::vector<ItemMesh> mesh_spec(const CompiledSpec& spec, const CompileOptions& options) {
  return mesh_spec_in_order(spec, options, {});
}

std::vector<ItemMesh> mesh_spec_in_order(const CompiledSpec& spec, const CompileOptions& options, const InOrder& in_order,
                                         MeshingStats* stats) {
  const std::vector<std::size_t> first = alike_items(spec);
  std::vector<std::size_t> group_size(spec.items.size(), 0);
  for (std::size_t f : first) ++group_size[f];
  std::vector<std::size_t> chosen = options.only;
  if (chosen.empty())
    for (std::size_t i = 0; i < spec.items.size(); ++i) chosen.push_back(i);
  std::vector<ItemMesh> out(chosen.size());
  const std::vector<std::size_t> jobs = plan_jobs(spec, first, chosen, out);
  // Alike items share one mesh, made in their own frame, each put in place by its placement
  // (known before meshing, so that a hand-out may read any slot's).
  for (ItemMesh& m : out)
    if (group_size[first[m.item]] > 1) m.placement = shape_of(spec, spec.items[m.item]).placement;
  MeshOptions base;
  base.quality = options.quality ? quality_for(*options.quality) : spec.quality;
  base.max_triangles = spec.max_triangles;
  base.time_limit_seconds = options.time_limit_seconds;
  base.must_fit = spec.bounds;
  base.parallel_mesher = options.parallel_mesher;
  base.cancel = options.cancel;
  unsigned threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  const bool concurrent_checks = threads > 1;  // the same answer either way
  threads = std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(1, jobs.size())));
  const std::size_t window = in_order.ahead_per_thread ? in_order.ahead_per_thread * threads : jobs.size() + 1;
  HandOut hand_out(out, jobs, in_order, window);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t j = next++; j < jobs.size(); j = next++) {
      if (!hand_out.wait_for_room(j)) return;
      ItemMesh& m = out[jobs[j]];
      const SceneItem& item = spec.items[m.item];
      MeshOptions mo = base;
      mo.concurrent_checks = concurrent_checks;
      mo.pieces = item.pieces;
      if (std::getenv("REEF_DEV_PIECES")) mo.pieces = 0;
      const std::string name = item.name;
      if (options.progress)
        mo.progress = [&options, name](std::size_t e, std::size_t expected) { options.progress(name, e, expected); };
      const bool shared = group_size[first[m.item]] > 1;
      MeshResult result = mesh_tree(spec.tree, shared ? shape_of(spec, item).node : item.root, mo);
      if (result.status.code == StatusCode::mesh_components)
        result.status = check_item_pieces(item, result.report.final_check.components);
      m.result = std::move(result);
      hand_out.finished(jobs[j]);
    }
  };
  auto worker = [&] {
    try {
      work();
    } catch (...) {
      hand_out.fail(std::current_exception());
    }
  };
  std::vector<std::thread> pool;
  try {
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  } catch (...) {  // no thread to be had: those started stop after their job
    hand_out.fail(std::current_exception());
  }
  worker();
  for (std::thread& t : pool) t.join();
  hand_out.rethrow();
  if (stats) *stats = {hand_out.most_held(), jobs.size()};
  return out;
}

Coverage feature_coverage(const Mesh& mesh, const std::vector<Feature>& features, const std::string& item,
                          const std::string& kind, double slack) {
  Coverage c;
  for (const Feature& f : features) {
    if (f.item != item || f.kind != kind) continue;
    // An apex feature (a bump) shows when the mesh rises above its centre to nearly its
    // radius (the bare body lies at most half a radius above it). Deeper ones may rightly vanish.
    const ReportedFeature* declared = find_reported_feature(kind);
    const bool apex = declared && declared->check == FeatureCheck::apex;
    if (apex && f.depth >= 0.5 * f.radius) continue;
    ++c.total;
    for (const vec3& v : mesh.positions) {
      const vec3 d = v - f.position;
      bool hit = false;
      if (apex) {
        const double along = glm::dot(d, f.direction);
        hit = along >= 0.8 * f.radius && along <= 3.0 * f.radius && glm::length(d - along * f.direction) <= 0.6 * f.radius;
      } else {
        hit = glm::dot(d, d) <= slack * slack * f.radius * f.radius;
      }
      if (hit) {
        ++c.present;
        break;
      }
    }
  }
  return c;
}

GltfOptions gltf_options_for(const CompiledSpec& spec, const std::string& hash, QualityPreset preset, bool reproducible) {
  GltfOptions o;
  o.metres_per_unit = spec.tree.metres_per_unit;
  o.generator = std::string("Reef ") + kReefVersion;
  o.extras = {{"spec_hash", hash}, {"seed", std::to_string(spec.seed)}, {"quality", std::string(preset_name(preset))}};
  // Said only when it is so, so that reproducible files keep their bytes.
  if (!reproducible) o.extras["reproducible"] = "false";
  o.roughness = spec.roughness;
  o.transmission = spec.transmission;
  return o;
}

}  // namespace reef::compiler
