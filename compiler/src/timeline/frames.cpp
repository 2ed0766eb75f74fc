#include "reef/compiler/timeline/frames.hpp"

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <thread>

#include "reef/compiler/dump/tree_dump.hpp"
#include "reef/warp/affine.hpp"

namespace reef::compiler {

std::vector<AnimationClip> timeline_clips(const Timeline& tl) {
  std::vector<AnimationClip> out;
  for (const Phase& p : tl.phases)
    out.push_back({p.name, tl.frame_at(p.start), tl.frame_at(p.start + p.duration)});
  out.push_back({tl.name, 0, tl.frame_count() - 1});
  return out;
}

namespace {

mat4 matrix_of(const ItemTransform& t) { return Affine::compose(t.translate, t.rotate, t.scale).forward; }

std::string settings_key(const MeshQuality& q) {
  return std::to_string(q.surface_error) + "/" + std::to_string(q.facet_size) + "/" + std::to_string(q.facet_angle);
}

// fn(0) ... fn(n - 1) on `threads` threads; each call writes only its own results.
void for_each_index(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& fn) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t k = next++; k < n; k = next++) fn(k);
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < std::min<std::size_t>(threads, n); ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
}

}  // namespace

TimelineResult mesh_timeline(const LoadedSpec& loaded, const TimelineOptions& options) {
  TimelineResult out;
  const Timeline& tl = *loaded.timeline;
  const Value& doc = *loaded.document;
  const std::size_t n = tl.frame_count();
  out.frames = n;
  auto clock = std::chrono::steady_clock::now();
  auto since = [](auto t0) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };

  // Every frame lowered, rigid tracks left to the nodes: by the load's check when it ran.
  std::shared_ptr<const std::vector<CompiledSpec>> lowered = loaded.frames;
  if (!lowered) {
    Diagnostics d;
    auto frames = lower_frames(doc, tl, options.threads, d);
    if (!frames) {
      out.status = Status::error(StatusCode::invalid_argument, "a frame does not lower: " +
                                                                   (d.list().empty() ? std::string() : d.list().back().message));
      return out;
    }
    lowered = std::make_shared<const std::vector<CompiledSpec>>(std::move(*frames));
  }
  const std::vector<CompiledSpec>& specs = *lowered;
  out.lower_seconds = loaded.frames ? loaded.frames_seconds : since(clock);
  const std::size_t items = specs.front().items.size();
  out.item_frames = n * items;
  unsigned threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());

  // Each item-frame's key: its mesh settings and canonical tree (the dumps cost as much as
  // a few lowerings, so they are made side by side too).
  std::vector<std::string> keys(n * items);
  for_each_index(n * items, threads, [&](std::size_t k) {
    const std::size_t f = k / items, i = k % items;
    keys[k] = settings_key(options.quality ? quality_for(*options.quality) : specs[f].quality) + dump_item(specs[f], i);
  });

  // Distinct meshes: an item's frame reuses the mesh of the first frame with the same tree.
  struct Job {
    std::size_t frame, item;
  };
  std::vector<Job> jobs;
  out.book.items.resize(items);
  std::vector<std::vector<std::size_t>> job_of(items);  // per item: local mesh index -> job
  // Frame by frame, so that frames finish in order.
  std::vector<std::map<std::string, std::size_t>> seen(items);
  for (std::size_t i = 0; i < items; ++i) out.book.items[i].name = specs.front().items[i].name;
  for (std::size_t f = 0; f < n; ++f) {
    for (std::size_t i = 0; i < items; ++i) {
      FlipbookItem& fi = out.book.items[i];
      auto [it, fresh] = seen[i].emplace(std::move(keys[f * items + i]), job_of[i].size());
      if (fresh) {
        job_of[i].push_back(jobs.size());
        jobs.push_back({f, i});
      }
      fi.frame_mesh.push_back(it->second);
    }
  }
  out.meshed = jobs.size();

  // Rigid motion: the frame's transform after the inverse of the one the mesh was made with.
  for (std::size_t i = 0; i < items; ++i) {
    bool rigid = false;
    for (const Track& t : tl.tracks) rigid = rigid || (t.rigid && t.item == static_cast<int>(i));
    if (!rigid) continue;
    const mat4 made = matrix_of(item_transform(doc, Timeline{}, i, 0));
    const mat4 undo = glm::inverse(made);
    for (std::size_t f = 0; f < n; ++f) {
      const mat4 m = matrix_of(item_transform(doc, tl, i, tl.frame_time(f))) * undo;
      out.book.items[i].translation.push_back(vec3(m[3]));
      glm::dmat3 r(m);
      for (int c = 0; c < 3; ++c) r[c] = glm::normalize(r[c]);
      out.book.items[i].rotation.push_back(glm::quat_cast(r));
    }
  }
  for (std::size_t f = 0; f < n; ++f) out.book.times.push_back(tl.frame_time(f));
  out.book.clips = timeline_clips(tl);

  // The meshes, side by side; each is a pure function of its tree and settings.
  clock = std::chrono::steady_clock::now();
  std::vector<MeshResult> results(jobs.size());
  threads = std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(1, jobs.size())));
  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  std::vector<char> done(jobs.size(), 0);
  std::size_t done_count = 0;
  auto worker = [&] {
    for (std::size_t j = next++; j < jobs.size(); j = next++) {
      const CompiledSpec& s = specs[jobs[j].frame];
      MeshOptions mo;
      mo.quality = options.quality ? quality_for(*options.quality) : s.quality;
      mo.max_triangles = s.max_triangles;
      mo.time_limit_seconds = options.time_limit_seconds;
      mo.cancel = options.cancel;
      mo.must_fit = s.bounds;
      mo.concurrent_checks = false;  // the frames keep the cores busy
      results[j] = mesh_tree(s.tree, s.items[jobs[j].item].root, mo);
      if (options.progress) {
        std::lock_guard lock(progress_mutex);
        done[j] = 1;
        ++done_count;
        std::size_t frames_done = 0;
        for (std::size_t f = 0; f < n; ++f) {
          bool all = true;
          for (std::size_t i = 0; i < items && all; ++i) all = done[job_of[i][out.book.items[i].frame_mesh[f]]] != 0;
          frames_done += all ? 1 : 0;
        }
        options.progress(done_count, jobs.size(), frames_done, n);
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  out.mesh_seconds = since(clock);

  for (std::size_t j = 0; j < jobs.size(); ++j) {
    if (!results[j].status.ok() && out.status.ok()) {
      out.status = Status::error(results[j].status.code, "scene item '" + out.book.items[jobs[j].item].name + "' at frame " +
                                                              std::to_string(jobs[j].frame) + ": " + results[j].status.message);
    }
    out.reports.push_back(results[j].report);
    out.book.items[jobs[j].item].meshes.push_back(std::move(results[j].mesh));
  }
  return out;
}

std::vector<Mesh> frame_meshes(const Flipbook& book, std::size_t f) {
  std::vector<Mesh> out;
  for (const FlipbookItem& item : book.items) {
    Mesh m = item.meshes.at(item.frame_mesh.at(f));
    if (f < item.translation.size()) {
      const glm::dmat3 r = glm::mat3_cast(item.rotation[f]);
      for (vec3& p : m.positions) p = r * p + item.translation[f];
      for (vec3& nv : m.normals) nv = r * nv;
    }
    out.push_back(std::move(m));
  }
  return out;
}

std::string dump_frame(const LoadedSpec& loaded, double t, Diagnostics& diagnostics) {
  std::optional<CompiledSpec> s = lower_frame(*loaded.document, *loaded.timeline, t, diagnostics);
  return s ? dump_tree(*s) : std::string();
}

}  // namespace reef::compiler
