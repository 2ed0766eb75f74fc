#include "reef/compiler/api/report.hpp"

#include <string>
#include <vector>

namespace reef::compiler {

namespace {

// The anemone's tentacles per cycle, innermost first: what the emergent mode reached.
std::vector<int> tentacles_per_cycle(const std::string& item, const CompiledSpec& spec) {
  std::vector<int> per_cycle;
  for (const Feature& base : spec.features)
    if (base.item == item && base.kind == "tentacle_base" && base.group >= 0) {
      if (per_cycle.size() <= std::size_t(base.group)) per_cycle.resize(std::size_t(base.group) + 1, 0);
      ++per_cycle[std::size_t(base.group)];
    }
  return per_cycle;
}

}  // namespace

nlohmann::ordered_json item_report(const ItemMesh& m, const CompiledSpec& spec) {
  const MeshReport& r = m.result.report;
  const Fidelity& f = r.fidelity;
  nlohmann::ordered_json j{{"name", m.name},
                           {"triangles", m.result.mesh.triangles.size()},
                           {"vertices", m.result.mesh.positions.size()},
                           {"components", f.components},
                           {"genus", f.genus},
                           {"max_vertex_error", f.max_vertex_error},
                           {"mean_vertex_error", f.mean_vertex_error},
                           {"max_centroid_error", f.max_centroid_error},
                           {"mean_centroid_error", f.mean_centroid_error},
                           {"max_error_relative", f.max_relative()},
                           {"field_evaluations", r.field_evaluations},
                           {"expected_evaluations", r.expected_evaluations},
                           {"facet_distance", r.settings.facet_distance},
                           {"facet_size", r.settings.facet_size},
                           {"seconds", r.seconds},
                           {"mesher_seconds", r.mesher_seconds},
                           {"manifold_pass", r.manifold_pass},
                           {"check_seconds", r.check_seconds}};
  if (const std::vector<int> per_cycle = tentacles_per_cycle(m.name, spec); !per_cycle.empty())
    j["tentacles_per_cycle"] = per_cycle;
  for (const char* kind : {"tentacle_tip", "arm", "bump"}) {
    const Coverage c = feature_coverage(m.result.mesh, spec.features, m.name, kind);
    if (c.total > 0) j[std::string(kind) + "s_present"] = {{"present", c.present}, {"total", c.total}, {"fraction", c.fraction()}};
  }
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
    for (const char* kind : {"tentacle_tips_present", "arms_present", "bumps_present"})
      if (item.contains(kind)) err << ", " << kind << " " << item[kind]["present"] << "/" << item[kind]["total"];
    err << "\n";
  }
}

}  // namespace reef::compiler
