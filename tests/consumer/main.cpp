// Reef as a library, through its front door alone: a spec's text compiled, meshed and
// written as a .glb to memory and as a page to a file, printing the triangle count.
#include <cstdio>
#include <sstream>
#include <string>

#include <reef/reef.hpp>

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
  // A misspelt key is a value to look at, not an exception.
  const reef::Compiled bad = reef::compile_text("version: 1\nscene:\n  - kind: point\n    radus: 1\n", "bad.yaml");
  bool at_the_key = false;
  for (const reef::Message& m : bad.messages) at_the_key |= m.line == 4 && m.column == 5 && m.pointer == "/scene/0/radus";
  if (bad.scene || !at_the_key) {
    std::fprintf(stderr, "the misspelt spec was not reported at its line\n");
    return 1;
  }
  const reef::Compiled compiled = reef::compile_text(spec, "consumer.yaml");
  if (!compiled.scene) {
    for (const reef::Message& m : compiled.messages) std::fprintf(stderr, "%s\n", m.text.c_str());
    return 1;
  }
  reef::MeshSettings options;
  options.threads = 1;
  const reef::Meshed meshed = reef::mesh(*compiled.scene, options);
  if (!meshed.meshes) {
    std::fprintf(stderr, "%s\n", meshed.status.message.c_str());
    return 1;
  }
  std::ostringstream glb;
  if (const reef::Status s = reef::write(*meshed.meshes, glb); !s.ok() || glb.str().rfind("glTF", 0) != 0) {
    std::fprintf(stderr, "no .glb written: %s\n", s.message.c_str());
    return 1;
  }
  if (reef::write(*meshed.meshes, "consumer.obj").ok()) {
    std::fprintf(stderr, "a .obj was written, which no writer makes\n");
    return 1;
  }
  std::printf("triangles: %zu\n", meshed.meshes->triangles());
  return meshed.meshes->triangles() > 0 ? 0 : 1;
}
