// The front door (reef/reef.hpp) over the pipeline the commands use.
#include "reef/reef.hpp"

#include "reef/compiler/api/pipeline.hpp"
#include "reef/compiler/compile.hpp"
#include "reef/io/read_file.hpp"

namespace reef {

using compiler::Built;
using compiler::choose_writer;
using compiler::Diagnostic;
using compiler::DiagnosticFormat;
using compiler::FileBytes;
using compiler::LoadedSpec;
using compiler::MeshStep;
using compiler::Severity;
using compiler::Writer;

struct Scene::Impl {
  LoadedSpec loaded;
  std::string name;
};

struct Meshes::Impl {
  Built built;
  bool animated = false;
};

Scene::Scene(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;
Scene::~Scene() = default;
bool Scene::animated() const { return impl_->loaded.timeline.has_value(); }
std::vector<std::string> Scene::items() const {
  std::vector<std::string> out;
  for (const compiler::SceneItem& item : impl_->loaded.spec->items) out.push_back(item.name);
  return out;
}

Meshes::Meshes(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Meshes::Meshes(Meshes&&) noexcept = default;
Meshes& Meshes::operator=(Meshes&&) noexcept = default;
Meshes::~Meshes() = default;
std::size_t Meshes::triangles() const {
  std::size_t n = 0;
  const std::vector<NamedMesh>& items = impl_->built.items;
  for (const NamedMesh& m : items) n += (m.mesh_of ? items.at(*m.mesh_of).mesh : m.mesh).triangles.size();
  if (impl_->built.timeline)
    for (const FlipbookItem& item : impl_->built.timeline->book.items)
      for (const Mesh& m : item.meshes) n += m.triangles.size();
  return n;
}

std::string_view version() { return compiler::kReefVersion; }

namespace {

Compiled compiled(LoadedSpec loaded, const std::string& name) {
  Compiled c;
  for (const Diagnostic& d : loaded.diagnostics.list())
    c.messages.push_back({d.file, d.position.line, d.position.column, d.pointer, d.severity == Severity::error,
                          compiler::format_diagnostic(d, DiagnosticFormat::text)});
  if (loaded.spec) c.scene.emplace(std::make_unique<Scene::Impl>(Scene::Impl{std::move(loaded), name}));
  return c;
}

Status invalid(const std::string& why) { return Status::error(StatusCode::invalid_argument, why); }

}  // namespace

Compiled compile_text(std::string_view text, const std::string& name) {
  return compiled(compiler::load_spec_text(std::string(text), name), name);
}

Compiled compile_file(const std::string& path) { return compiled(compiler::load_spec(path), path); }

Meshed mesh(const Scene& scene, const MeshSettings& options) {
  MeshStep step;
  if (!options.quality.empty()) {
    std::string error;
    step.quality = compiler::parse_quality(options.quality, error);
    if (!step.quality) return {std::nullopt, invalid(error)};
  }
  step.threads = options.threads;
  step.time_limit = options.time_limit_seconds;
  auto impl = std::make_unique<Meshes::Impl>();
  impl->built = compiler::mesh_loaded(scene.impl().loaded, scene.impl().name, step);
  impl->animated = scene.animated();
  const Status status = impl->built.status;
  if (!status.ok()) return {std::nullopt, status};
  return {Meshes(std::move(impl)), status};
}

Status write(const Meshes& meshes, const std::string& path) {
  std::string error;
  const Writer* w = choose_writer(path, "", error);
  if (!w) return invalid(error);
  if (meshes.impl().animated && !w->animation) return invalid("a " + std::string(w->extension) + " cannot carry a timeline's animation");
  return compiler::write_files(w->encode(meshes.impl().built.scene(), path), false);
}

Status write(const Meshes& meshes, std::ostream& out, std::string_view format) {
  std::string error;
  const Writer* w = choose_writer("-", std::string(format), error);
  if (!w) return invalid(error);
  if (meshes.impl().animated && !w->animation) return invalid("a " + std::string(w->extension) + " cannot carry a timeline's animation");
  const std::vector<FileBytes> files = w->encode(meshes.impl().built.scene(), "-");
  out.write(reinterpret_cast<const char*>(files.back().bytes.data()), std::streamsize(files.back().bytes.size()));
  return out ? Status::success() : Status::error(StatusCode::io_error, "cannot write to the stream");
}

}  // namespace reef
