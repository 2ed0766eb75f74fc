#include "reef/mesh/mesh_tree.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <atomic>
#include <future>
#include <optional>
#include <stdexcept>
#include <thread>

#include <tbb/enumerable_thread_specific.h>

#include "reef/eval/evaluate.hpp"
#include "reef/eval/flat_field.hpp"
#include "reef/mesh/parts.hpp"
#include "reef/mesh/sizing.hpp"
#include "reef/mesh/value_cache.hpp"

namespace reef {

MeshQuality quality_for(QualityPreset preset) {
  switch (preset) {
    // Preview keeps every thin tip and bump at the fewest triangles; final keeps the
    // largest distance from the 72 anemone's mesh to its surface within 0.1% of its size.
    // Deferring manifold mode: 72 anemone final 1.27x faster (no second pass); draft and
    // preview 1.34x slower (a second pass), so they keep manifold mode from the start.
    case QualityPreset::draft:
      return {.surface_error = 0.003, .facet_size = 0.06, .facet_angle = 25.0, .radius_factor = 1.5,
              .crease_factor = 1.0, .thick_factor = 2.0, .sizing = true, .defer_manifold = false};
    case QualityPreset::preview:
      return {.surface_error = 0.002, .facet_size = 0.05, .facet_angle = 25.0, .radius_factor = 1.5,
              .crease_factor = 1.0, .thick_factor = 2.0, .sizing = true, .defer_manifold = false};
    case QualityPreset::final:
      return {.surface_error = 0.00045, .facet_size = 0.03, .facet_angle = 30.0, .radius_factor = 1.5,
              .crease_factor = 0.08, .thick_factor = 1.0, .sizing = true, .defer_manifold = true};
  }
  return {};
}

std::optional<QualityPreset> preset_from_name(std::string_view name) {
  if (name == "draft") return QualityPreset::draft;
  if (name == "preview") return QualityPreset::preview;
  if (name == "final") return QualityPreset::final;
  return std::nullopt;
}

std::string_view preset_name(QualityPreset preset) {
  switch (preset) {
    case QualityPreset::draft: return "draft";
    case QualityPreset::preview: return "preview";
    case QualityPreset::final: return "final";
  }
  return "preview";
}

namespace {

struct Abort : std::runtime_error {
  StatusCode code;
  Abort(StatusCode c, const std::string& m) : std::runtime_error(m), code(c) {}
};

std::string short_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

vec3 face_normal(const Mesh& m, const std::array<std::uint32_t, 3>& t) {
  return glm::cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]);
}

void shade(const Tree& tree, NodeId node, const FlatField& field, Mesh& mesh) {
  std::vector<vec3> face_sum(mesh.positions.size(), vec3(0.0));
  for (const auto& t : mesh.triangles)
    for (std::uint32_t v : t) face_sum[v] += face_normal(mesh, t);
  mesh.normals.resize(mesh.positions.size());
  mesh.colours.resize(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const FieldSample s = field.sample(mesh.positions[i]);
    const double g = glm::length(s.gradient);
    // The field gradient is the true normal; a flat spot (g = 0) falls back to the faces.
    if (g > 1e-12) mesh.normals[i] = -s.gradient / g;
    else if (glm::length(face_sum[i]) > 0) mesh.normals[i] = glm::normalize(face_sum[i]);
    else mesh.normals[i] = vec3(0, 1, 0);
  }
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) mesh.colours[i] = colour_at(tree, node, mesh.positions[i]);
}

}  // namespace

double surface_distance_bound(const std::function<FieldSample(vec3)>& field, const std::function<double(vec3)>& value,
                              vec3 p, double cap) {
  const FieldSample s = field(p);
  const double f0 = s.value - kIso;
  if (f0 == 0.0) return 0.0;
  const auto same = [&](double v) { return (v > 0) == (f0 > 0); };  // on p's side of the surface
  // The first crossing along dir from p, searched from `guess` on: (lo, hi] brackets it.
  auto crossing_along = [&](vec3 dir, double guess) -> std::optional<double> {
    const auto at = [&](double t) { return value(p + t * dir) - kIso; };
    guess = std::min(guess, cap);
    double lo = 0.0, hi = 0.0, f_lo = f0, f_hi = 0.0;
    // Where the first-order guess is good, a step either side of it brackets the crossing;
    // otherwise march out from near p, so that a guess past the whole surface finds it too.
    const double a = 0.9 * guess, b = std::min(cap, 1.1 * guess);
    const double f_a = at(a);
    if (same(f_a) && !same(f_hi = at(b))) {
      lo = a;
      f_lo = f_a;
      hi = b;
    } else {
      hi = guess / 64.0;
      while (same(f_hi = at(hi))) {
        if (hi >= cap) return std::nullopt;
        lo = hi;
        f_lo = f_hi;
        hi = std::min(cap, hi * 1.5);
      }
    }
    // Narrow it until the bound is tight to 1% of itself: a regula falsi step (with the
    // Illinois halving) lands near the crossing, and a probe just past it closes the
    // bracket, about two values where halving took five.
    int kept = -1;  // which end the last step kept
    while (hi - lo > 0.01 * hi) {
      const double w = hi - lo;
      const double t = std::clamp(lo + w * f_lo / (f_lo - f_hi), lo + 0.001 * w, hi - 0.001 * w);
      const double f_t = at(t);
      const bool near_side = same(f_t);
      if (near_side) {
        lo = t, f_lo = f_t;
        if (kept == 0) f_hi *= 0.5;
        kept = 0;
      } else {
        hi = t, f_hi = f_t;
        if (kept == 1) f_lo *= 0.5;
        kept = 1;
      }
      if (hi - lo <= 0.01 * hi) break;
      const double probe = near_side ? lo + 0.009 * hi : hi - 0.009 * hi;
      if (probe <= lo || probe >= hi) continue;
      const double f_p = at(probe);
      if (same(f_p)) lo = probe, f_lo = f_p;
      else hi = probe, f_hi = f_p;
    }
    return hi;
  };
  const double g = glm::length(s.gradient);
  double best = cap;
  // Towards the surface: F falls outwards, so down the gradient from inside, up it from
  // outside. A crossing near the first-order guess is the answer.
  if (g > 1e-12) {
    const vec3 dir = (f0 > 0 ? -s.gradient : s.gradient) / g;
    const double guess = std::max(std::abs(f0) / g, 1e-9 * cap);
    if (auto t = crossing_along(dir, guess)) {
      if (*t <= 2 * guess) return *t;
      best = *t;
    }
  }
  // A flat spot, or a crease that turns the gradient away from the surface: the nearest
  // crossing along the 26 directions to a cube's faces, edges and corners too. At the
  // crown's creases the gradient met the surface only 0.13 to 0.32 cm away, a diagonal
  // within 0.0004.
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (x != 0 || y != 0 || z != 0)
          if (auto t = crossing_along(glm::normalize(vec3(x, y, z)), 1e-3 * cap)) best = std::min(best, *t);
  return best;
}

namespace {

struct ErrorSums {
  double max = 0.0, total = 0.0;
};

// Centroids [begin, end) of the mesh's faces.
ErrorSums centroid_errors(const Mesh& mesh, std::size_t begin, std::size_t end, const std::function<double(vec3)>& error_at) {
  ErrorSums e;
  for (std::size_t i = begin; i < end; ++i) {
    const auto& t = mesh.triangles[i];
    const double d = error_at((mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0);
    e.max = std::max(e.max, d);
    e.total += d;
  }
  return e;
}

}  // namespace

Fidelity measure_fidelity(const Mesh& mesh, const TopologyCheck& topology, const std::function<FieldSample(vec3)>& field,
                          const std::function<double(vec3)>& value, bool concurrent) {
  Fidelity f;
  const double cap = 0.05 * mesh.bounds().diagonal();
  const std::function<double(vec3)> error_at = [&](vec3 p) { return surface_distance_bound(field, value, p, cap); };
  // The centroids in two halves, on a second thread when allowed: the sums are added in
  // the same order either way, so the report is the same at any thread count.
  const std::size_t half = mesh.triangles.size() / 2;
  std::future<ErrorSums> second;
  if (concurrent)
    second = std::async(std::launch::async, [&] { return centroid_errors(mesh, half, mesh.triangles.size(), error_at); });
  for (const vec3& p : mesh.positions) {
    const double e = error_at(p);
    f.max_vertex_error = std::max(f.max_vertex_error, e);
    f.mean_vertex_error += e;
  }
  const ErrorSums a = centroid_errors(mesh, 0, half, error_at);
  const ErrorSums b = second.valid() ? second.get() : centroid_errors(mesh, half, mesh.triangles.size(), error_at);
  f.max_centroid_error = std::max(a.max, b.max);
  f.mean_centroid_error = a.total + b.total;
  if (!mesh.positions.empty()) f.mean_vertex_error /= double(mesh.positions.size());
  if (!mesh.triangles.empty()) f.mean_centroid_error /= double(mesh.triangles.size());
  f.diagonal = mesh.bounds().diagonal();
  f.components = topology.components;
  f.genus = (2 * static_cast<long>(topology.components) - topology.euler_characteristic) / 2;
  return f;
}

Status check_pieces(std::size_t found, std::size_t expected) {
  if (expected == 0 || found == expected) return Status::success();
  const auto pieces = [](std::size_t n) { return std::to_string(n) + (n == 1 ? " piece" : " separate pieces"); };
  // Too many: parts that were meant to join do not touch; too few: parts meant to stay apart merged.
  return Status::error(StatusCode::mesh_components,
                       "the mesh has " + pieces(found) + " where " + std::to_string(expected) +
                           (expected == 1 ? " was" : " were") + " expected: " +
                           (found > expected ? "parts of the model do not touch" : "parts of the model meant to stay apart touch"));
}

MeshResult mesh_tree(const Tree& tree, NodeId node, const MeshOptions& options) {
  MeshResult result;
  const auto start = std::chrono::steady_clock::now();
  const Box box = tree.node(node).bounds;
  if (box.empty()) {
    result.status = Status::error(StatusCode::nothing_to_mesh, "nothing to mesh: the model's field is zero everywhere");
    return result;
  }
  const double diag = box.diagonal();
  const FlatField field(tree, node);
  MesherSettings& s = result.report.settings;
  s.facet_angle = options.quality.facet_angle;
  s.facet_distance = options.quality.surface_error * diag;
  s.facet_size = options.quality.facet_size * diag;
  s.seed = options.seed;
  s.oracle = options.oracle;
  s.defer_manifold = options.quality.defer_manifold;
  s.centre = box.centre();
  s.radius = 0.5 * diag * 1.05;

  // One sizing field: it estimates the work below and then guides the mesher.
  std::optional<SizingField> sizing;
  if (options.quality.sizing) {
    SizingSettings ss;
    ss.radius_factor = options.quality.radius_factor;
    ss.max_size = s.facet_size;
    ss.min_size = 0.02 * s.facet_size;
    ss.crease_factor = options.quality.crease_factor;
    ss.thick_factor = options.quality.thick_factor;
    sizing.emplace(tree, node, ss);
  }
  std::size_t expected_evaluations = 0;
  // A grid over the bounds: it tells whether there is anything to mesh at all, and its
  // inside-outside edges seed Mesh_3 on every piece larger than a grid cell.
  {
    const int n = 24;
    auto at = [&](int i, int j, int k) { return box.lo + box.size() * vec3(i, j, k) / double(n); };
    std::vector<char> inside(std::size_t(n + 1) * (n + 1) * (n + 1));
    auto idx = [&](int i, int j, int k) { return (std::size_t(i) * (n + 1) + std::size_t(j)) * (n + 1) + std::size_t(k); };
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j)
        for (int k = 0; k <= n; ++k) inside[idx(i, j, k)] = field.value(at(i, j, k)) > kIso;
    std::vector<std::pair<vec3, vec3>> crossings;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          const bool a = inside[idx(i, j, k)];
          const int nb[3][3] = {{i + 1, j, k}, {i, j + 1, k}, {i, j, k + 1}};
          for (const auto& q : nb) {
            if (a == bool(inside[idx(q[0], q[1], q[2])])) continue;
            const vec3 pa = at(i, j, k), pb = at(q[0], q[1], q[2]);
            crossings.push_back(a ? std::pair{pa, pb} : std::pair{pb, pa});
          }
        }
    if (crossings.empty()) {
      result.status = Status::error(StatusCode::nothing_to_mesh,
                                    "nothing to mesh: the field never reaches the iso value 0.5 (are the radii too small?)");
      return result;
    }
    // Each crossing edge stands for about a cell's area of surface; meshed at the local
    // size that gives the triangles to expect, at about 40 evaluations each (the
    // benchmark measures 39 to 43 with the cache and the Illinois search).
    const vec3 cell = box.size() / double(n);
    const double cell_area = (cell.x * cell.y + cell.y * cell.z + cell.x * cell.z) / 3.0;
    double triangles = 0;
    for (const auto& [a, b] : crossings) {
      const double size = sizing ? (*sizing)(0.5 * (a + b)) : s.facet_size;
      triangles += 0.9 * cell_area / (size * size);
    }
    if (sizing) triangles += 0.9 * sizing->thin_triangles(0.5 * glm::length(cell));
    // Finer surface error refines curved parts further, about as its square root.
    triangles *= std::sqrt(0.002 / options.quality.surface_error);
    expected_evaluations = static_cast<std::size_t>(40.0 * std::max(200.0, triangles));
    const std::size_t want = 64, stride = std::max<std::size_t>(1, crossings.size() / want);
    for (std::size_t i = 0; i < crossings.size(); i += stride) s.seeds.push_back(crossings[i]);
  }

  const auto deadline = start + std::chrono::duration<double>(options.time_limit_seconds);
  // Progress, the time limit and the cancel flag, every 2^16 values.
  std::size_t last_tick = 0;
  const auto tick = [&](std::size_t evaluations) {
    if (evaluations - last_tick < 0x10000) return;
    last_tick = evaluations;
    if (options.progress) options.progress(evaluations, expected_evaluations);
    if (options.time_limit_seconds > 0 && std::chrono::steady_clock::now() > deadline)
      throw Abort(StatusCode::time_limit, "time limit of " + std::to_string(options.time_limit_seconds) + " s reached while meshing");
    if (options.cancel && options.cancel->load(std::memory_order_relaxed))
      throw Abort(StatusCode::cancelled, "cancelled while meshing");
  };
  const auto value_at = [&](vec3 p) { return kIso - (options.value_only ? field.value(p) : field.sample(p).value); };
  std::size_t evaluations = 0;
  // 2^12 slots (128 kB), or 2^16 (2 MB) when manifold mode is deferred: a second pass
  // scans every facet again, and a table that size still holds most of the first pass's
  // values (23% fewer evaluations than 2^12 slots; 2^18 misses the CPU's cache too often).
  ValueCache cache(!options.cache_values || options.parallel_mesher ? 0 : s.defer_manifold ? 16 : 12);
  // The parallel mesher calls from several threads: the count is shared, each thread has
  // its own cache, and only the calling thread reports progress or stops at the time limit.
  std::atomic<std::size_t> shared_evaluations{0};
  tbb::enumerable_thread_specific<ValueCache> thread_caches(options.cache_values ? 16 : 0);
  const auto caller = std::this_thread::get_id();
  ImplicitFunction fn;
  if (options.parallel_mesher) {
    s.parallel = true;
    s.threads = options.mesher_threads;
    fn = [&](vec3 p) {
      return thread_caches.local().get(p, [&](vec3 q) {
        const std::size_t n = shared_evaluations.fetch_add(1, std::memory_order_relaxed) + 1;
        if (std::this_thread::get_id() == caller) tick(n);
        return value_at(q);
      });
    };
  } else {
    fn = [&](vec3 p) {
      return cache.get(p, [&](vec3 q) {
        tick(++evaluations);
        return value_at(q);
      });
    };
  }
  MesherOutput out;
  try {
    SizingFunction size_fn;
    if (sizing) size_fn = [&sizing](vec3 p) { return (*sizing)(p); };
    out = mesh_implicit_surface(fn, size_fn, s);
  } catch (const Abort& a) {
    result.status = Status::error(a.code, a.what());
    return result;
  }
  result.report.field_evaluations = options.parallel_mesher ? shared_evaluations.load() : evaluations;
  result.report.expected_evaluations = expected_evaluations;
  result.report.mesher_seconds = out.mesh_seconds;
  result.report.check_seconds = out.check_seconds;
  result.report.raw = out.raw;
  result.report.manifold_pass = out.manifold_pass;
  result.mesh = std::move(out.mesh);
  // The self-intersection test is the slowest check: it runs beside the other checks and
  // the shading (which only writes normals and colours), with the same answer either way.
  const auto timed_check = [&result] {
    const auto t0 = std::chrono::steady_clock::now();
    const bool crossed = self_intersects(result.mesh.positions, result.mesh.triangles);
    return std::pair{crossed, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
  };
  std::future<std::pair<bool, double>> check;
  if (options.concurrent_checks) check = std::async(std::launch::async, timed_check);
  // The written mesh is the complex's facets as they are, so the check of them is its check.
  result.report.final_check = out.raw;
  const TopologyCheck& fin = result.report.final_check;

  auto fail = [&](StatusCode c, const std::string& m) {
    result.status = Status::error(c, m);
    return result;
  };
  if (result.mesh.triangles.empty()) return fail(StatusCode::nothing_to_mesh, "nothing to mesh: the mesher found no surface");
  if (!out.raw.manifold() || out.raw.components == 0)
    return fail(StatusCode::mesh_not_manifold, "the mesher's raw facets are not a 2-manifold: " + out.raw.describe());
  if (!fin.oriented() || signed_volume(result.mesh) <= 0)
    return fail(StatusCode::mesh_not_oriented, "the mesh is not consistently outward-oriented: " + fin.describe());
  if (Status pieces = check_pieces(fin.components, options.pieces); !pieces.ok()) {
    if (check.valid()) check.wait();  // the check still reads the mesh this return moves
    result.status = std::move(pieces);
    return result;
  }
  if (options.must_fit) {
    const Box got = result.mesh.bounds(), want = *options.must_fit;
    static const char* axes = "xyz";
    for (int k = 0; k < 3; ++k) {
      auto describe = [&](double reach, const char* side, double limit) {
        return fail(StatusCode::outside_bounds, std::string("the surface reaches ") + axes[k] + " = " + short_number(reach) +
                                                    ", beyond the declared bounds (/mesh/bounds/" + side + " " + axes[k] +
                                                    " = " + short_number(limit) + ")");
      };
      if (got.lo[k] < want.lo[k]) return describe(got.lo[k], "min", want.lo[k]);
      if (got.hi[k] > want.hi[k]) return describe(got.hi[k], "max", want.hi[k]);
    }
  }
  if (result.mesh.triangles.size() > options.max_triangles)
    return fail(StatusCode::triangle_budget, "the mesh has " + std::to_string(result.mesh.triangles.size()) +
                                                 " triangles, over the budget of " + std::to_string(options.max_triangles));
  shade(tree, node, field, result.mesh);
  // Labels only: the parts share the checked mesh's vertices and triangles.
  assign_parts(tree, node, result.mesh);
  result.report.fidelity = measure_fidelity(
      result.mesh, fin, [&field](vec3 p) { return field.sample(p); }, [&field](vec3 p) { return field.value(p); },
      options.concurrent_checks);
  const auto [crossed, check_seconds] = check.valid() ? check.get() : timed_check();
  result.report.check_seconds += check_seconds;
  if (crossed) return fail(StatusCode::mesh_self_intersecting, "the mesh intersects itself");
  result.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace reef
