#include "reef/compiler/source/sarif.hpp"

#include <nlohmann/json.hpp>

#include "reef/compiler/source/excerpt.hpp"
#include "reef/compiler/version.hpp"

namespace reef::compiler {

namespace {

using nlohmann::ordered_json;

ordered_json rules() {
  ordered_json out = ordered_json::array();
  for (const DiagnosticCode code : all_codes()) {
    const std::string id(code_text(code)), summary(code_description(code)), explanation(code_explanation(code));
    out.push_back({{"id", id},
                   {"shortDescription", {{"text", summary}}},
                   {"fullDescription", {{"text", explanation}}},
                   {"help", {{"text", explanation + " (reefc explain " + id + ")"},
                             {"markdown", "**" + summary + "**\n\n" + explanation + "\n\n`reefc explain " + id + "` prints this text."}}},
                   {"defaultConfiguration", {{"level", code == DiagnosticCode::has_no_effect || code == DiagnosticCode::outside_bounds ? "warning" : "error"}}}});
  }
  return out;
}

}  // namespace

std::string sarif_uri(std::string_view path) {
  // RFC 3986: unreserved characters and '/' as they are, every other byte percent-encoded.
  std::string out = !path.empty() && path.front() == '/' ? "file://" : "";
  static constexpr char hex[] = "0123456789ABCDEF";
  for (const char ch : path) {
    const auto c = static_cast<unsigned char>(ch);
    if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '.' || c == '_' ||
        c == '~' || c == '/') {
      out += ch;
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

std::string format_sarif(const std::vector<Diagnostic>& diagnostics, const SourceTexts& sources,
                         std::string_view tool_version) {
  std::map<std::string_view, std::size_t> rule_index;
  {
    std::size_t i = 0;
#define REEF_X(name, text) rule_index[text] = i++;
    REEF_DIAGNOSTIC_CODES(REEF_X)
#undef REEF_X
  }
  std::map<std::string, SourceLines, std::less<>> lines;
  for (const auto& [file, text] : sources) lines.emplace(file, SourceLines(text));

  ordered_json results = ordered_json::array();
  for (const Diagnostic& d : diagnostics) {
    const std::string_view rule = code_text(d.code);
    std::string text = d.message;
    if (!d.hint.empty()) text += " (" + d.hint + ")";
    ordered_json location{{"physicalLocation", {{"artifactLocation", {{"uri", sarif_uri(d.file)}}}}}};
    if (d.position.line > 0) {
      ordered_json region{{"startLine", d.position.line}, {"startColumn", std::max(d.position.column, 1)}};
      const auto it = lines.find(d.file);
      if (const auto line = it == lines.end() ? std::nullopt : it->second.line(d.position.line)) {
        region["startColumn"] = code_point_column(*line, std::max(d.position.column, 1));
        const int end = d.token ? token_end_column(*line, d.position.column) : d.position.column;
        if (end > d.position.column) region["endColumn"] = code_point_column(*line, end);  // exclusive, as SARIF's is
      }
      location["physicalLocation"]["region"] = std::move(region);
    }
    ordered_json result{{"ruleId", std::string(rule)},
                        {"ruleIndex", rule_index.at(rule)},
                        {"level", d.severity == Severity::error ? "error" : "warning"},
                        {"message", {{"text", text}}},
                        {"locations", ordered_json::array({std::move(location)})}};
    result["properties"] = {{"pointer", d.pointer}};
    results.push_back(std::move(result));
  }

  ordered_json log{
      {"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
      {"version", "2.1.0"},
      {"runs", ordered_json::array({ordered_json{
                   {"tool", {{"driver", {{"name", "reefc"},
                                         {"version", std::string(tool_version)},
                                         {"semanticVersion", std::string(tool_version)},
                                         {"informationUri", std::string(kReefHomepage)},
                                         {"rules", rules()}}}}},
                   {"columnKind", "unicodeCodePoints"},
                   {"results", std::move(results)}}})}};
  return log.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace reef::compiler
