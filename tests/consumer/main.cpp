// Reef as a library: a spec's text to a checked mesh, printing its triangle count.
#include <cstdio>
#include <string>

#include <reef/compiler/compile.hpp>
#include <reef/mesh/mesh_check.hpp>

int main() {
  const std::string spec =
      "version: 1\n"
      "mesh: {quality: draft}\n"
      "scene:\n"
      "  - kind: sum\n"
      "    name: pair\n"
      "    children:\n"
      "      - {kind: point, centre: [-0.6, 0, 0], radius: 1}\n"
      "      - {kind: point, centre: [0.6, 0, 0], radius: 1}\n";
  const reef::compiler::LoadedSpec loaded = reef::compiler::load_spec_text(spec, "consumer.yaml");
  if (!loaded.spec) {
    for (const reef::compiler::Diagnostic& d : loaded.diagnostics.list())
      std::fprintf(stderr, "%s\n", reef::compiler::format_diagnostic(d, reef::compiler::DiagnosticFormat::text).c_str());
    return 1;
  }
  reef::compiler::CompileOptions options;
  options.threads = 1;
  std::size_t triangles = 0;
  for (const reef::compiler::ItemMesh& item : reef::compiler::mesh_spec(*loaded.spec, options)) {
    if (!item.result.status.ok()) {
      std::fprintf(stderr, "%s: %s\n", item.name.c_str(), item.result.status.message.c_str());
      return 1;
    }
    const reef::TopologyCheck topology =
        reef::check_topology(item.result.mesh.positions.size(), item.result.mesh.triangles, true);
    if (!topology.manifold()) {
      std::fprintf(stderr, "%s: %s\n", item.name.c_str(), topology.describe().c_str());
      return 1;
    }
    triangles += item.result.mesh.triangles.size();
  }
  std::printf("triangles: %zu\n", triangles);
  return triangles > 0 ? 0 : 1;
}
