#include "reef/compiler/api/report.hpp"

#include <string>
#include <string_view>
#include <vector>

#include "reef/compiler/lower/creatures.hpp"

namespace reef::compiler {

namespace {

// How many of the item's features of one kind each group has, from group 0 (the anemone's
// tentacles per cycle, innermost first: what the emergent mode reached).
std::vector<int> per_group(const std::string& item, std::string_view kind, const CompiledSpec& spec) {
  std::vector<int> counts;
  for (const Feature& f : spec.features)
    if (f.item == item && f.kind == kind && f.group >= 0) {
      if (counts.size() <= std::size_t(f.group)) counts.resize(std::size_t(f.group) + 1, 0);
      ++counts[std::size_t(f.group)];
    }
  return counts;
}

const CreatureEntry* creature_of(const std::string& item, const CompiledSpec& spec) {
  for (const SceneItem& si : spec.items)
    if (si.name == item) return find_creature(si.kind);
  return nullptr;
}

// What the item's creature declares the report counts.
void add_features(nlohmann::ordered_json& j, const ItemMesh& m, const Mesh& mesh, const CompiledSpec& spec) {
  const CreatureEntry* creature = creature_of(m.name, spec);
  if (!creature) return;
  if (const GroupCount& g = creature->per_group; !g.feature.empty())
    if (const std::vector<int> counts = per_group(m.name, g.feature, spec); !counts.empty())
      j[std::string(g.report_key)] = counts;
  for (const ReportedFeature& f : creature->features()) {
    const Coverage c = feature_coverage(mesh, spec.features, m.name, std::string(f.kind));
    if (c.total > 0) j[std::string(f.kind) + "s_present"] = {{"present", c.present}, {"total", c.total}, {"fraction", c.fraction()}};
  }
}

bool ends_with(const std::string& s, std::string_view end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

}  // namespace

nlohmann::ordered_json item_report(const ItemMesh& m, const Mesh& mesh, const CompiledSpec& spec) {
  const MeshReport& r = m.result.report;
  const Fidelity& f = r.fidelity;
  nlohmann::ordered_json j{{"name", m.name},
                           {"triangles", mesh.triangles.size()},
                           {"vertices", mesh.positions.size()},
                           {"components", f.components},
                           {"genus", f.genus},
                           {"max_vertex_error", f.max_vertex_error},
                           {"mean_vertex_error", f.mean_vertex_error},
                           {"max_centroid_error", f.max_centroid_error},
                           {"mean_centroid_error", f.mean_centroid_error},
                           {"max_error_relative", f.max_relative()},
                           {"field_evaluations", r.field_evaluations},
                           {"expected_evaluations", r.expected_evaluations},
                           // The spec's surface_error and facet_size made lengths by the item's diagonal
                           // (CGAL calls the first facet_distance): one word for each, in the spec and here.
                           {"surface_error", r.settings.facet_distance},
                           {"facet_size", r.settings.facet_size},
                           {"seconds", r.seconds},
                           {"mesher_seconds", r.mesher_seconds},
                           {"manifold_pass", r.manifold_pass},
                           {"check_seconds", r.check_seconds}};
  add_features(j, m, mesh, spec);
  return j;
}

void add_output(nlohmann::ordered_json& summary, const std::string& output, QualityPreset preset) {
  summary["output"] = output;
  summary["quality"] = std::string(preset_name(preset));
}

void print_text_report(const nlohmann::ordered_json& summary, std::ostream& err) {
  if (!summary.contains("items")) return;
  for (const auto& item : summary["items"]) {
    err << "reefc: " << printable(item["name"].get<std::string>()) << ": " << item["triangles"] << " triangles, " << item["components"]
        << " component(s), genus " << item["genus"] << ", surface error max "
        << item["max_error_relative"].get<double>() * 100 << " % of the diagonal (mean vertex "
        << item["mean_vertex_error"].get<double>() << ")";
    for (const auto& [key, value] : item.items())
      if (ends_with(key, "_present")) err << ", " << key << " " << value["present"] << "/" << value["total"];
    err << "\n";
  }
  if (summary.contains("most_meshes_held"))
    err << "reefc: at most " << summary["most_meshes_held"] << " mesh(es) held at once, of " << summary["items"].size()
        << " items\n";
}

}  // namespace reef::compiler
