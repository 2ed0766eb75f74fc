#include <gtest/gtest.h>

#include <map>

#include "reef/compiler/compile.hpp"
#include "reef/compiler/dump/tree_dump.hpp"
#include "reef/eval/evaluate.hpp"
#include "support/helpers.hpp"

namespace reef::compiler {
namespace {

CompiledSpec compile_text(const std::string& text) {
  LoadedSpec s = load_spec_text(text, "t.yaml");
  for (const auto& d : s.diagnostics.list()) ADD_FAILURE() << format_diagnostic(d, DiagnosticFormat::text);
  EXPECT_TRUE(s.spec);
  return s.spec ? std::move(*s.spec) : CompiledSpec{};
}

const char* kDefault = "version: 1\nscene:\n  - kind: stomphia_coccinea\n";

std::vector<Feature> of_kind(const CompiledSpec& c, const std::string& kind) {
  std::vector<Feature> out;
  for (const Feature& f : c.features)
    if (f.kind == kind) out.push_back(f);
  return out;
}

NodeId find_origin(const Tree& t, const std::string& origin) {
  for (NodeId i = 0; i < t.size(); ++i)
    if (t.node(i).origin == origin) return i;
  ADD_FAILURE() << "no node from " << origin;
  return 0;
}

TEST(Stomphia, TentaclesPerCycleEqualTheSpec) {
  const std::vector<std::pair<std::string, std::vector<int>>> cases{
      {"[6, 12, 18, 36]", {6, 12, 18, 36}}, {"[6, 10, 16, 32]", {6, 10, 16, 32}}, {"[6, 12, 18, 24, 26]", {6, 12, 18, 24, 26}}};
  for (const auto& [text, want] : cases) {
    const CompiledSpec c = compile_text("version: 1\nscene:\n  - kind: stomphia_coccinea\n    tentacles: {cycles: " + text +
                                        ", base_radius: 0.085}\n");
    std::map<int, int> counts;
    for (const Feature& f : of_kind(c, "tentacle_base")) ++counts[f.group];
    std::vector<int> got;
    for (auto [cycle, n] : counts) got.push_back(n);
    EXPECT_EQ(got, want) << text;
    EXPECT_EQ(of_kind(c, "tentacle_tip").size(), of_kind(c, "tentacle_base").size());
  }
}

TEST(Stomphia, BasesSitOnTheBodySurfaceAndDoNotOverlap) {
  const CompiledSpec c = compile_text(kDefault);
  const NodeId body = find_origin(c.tree, "/scene/0/mouth");
  const auto bases = of_kind(c, "tentacle_base");
  ASSERT_EQ(bases.size(), 72u);
  for (const Feature& b : bases) EXPECT_LT(std::abs(evaluate(c.tree, body, b.position).value - kIso), 1e-6);
  for (std::size_t i = 0; i < bases.size(); ++i)
    for (std::size_t j = i + 1; j < bases.size(); ++j)
      EXPECT_GE(glm::length(bases[i].position - bases[j].position), bases[i].radius + bases[j].radius) << i << "," << j;
}

TEST(Stomphia, InnerTentaclesAreLongerAndBendOverTheDisk) {
  const CompiledSpec c = compile_text(kDefault);
  const auto bases = of_kind(c, "tentacle_base"), tips = of_kind(c, "tentacle_tip");
  std::map<int, std::pair<double, int>> length;
  for (const Feature& t : tips) {
    length[t.group].first += t.length;
    ++length[t.group].second;
  }
  EXPECT_GT(length[0].first / length[0].second, length[3].first / length[3].second);
  for (std::size_t i = 0; i < bases.size(); ++i) {
    const Feature &b = bases[i], &t = tips[i];
    ASSERT_EQ(b.group, t.group);
    if (b.group == 3) {
      EXPECT_LT(t.position.y, b.position.y) << "outer tentacle " << i << " should bend down over the margin";
    }
    if (b.group == 0) {
      EXPECT_LT(std::hypot(t.position.x, t.position.z), std::hypot(b.position.x, b.position.z)) << "inner tentacle " << i;
      EXPECT_GT(t.position.y, b.position.y - 0.2);
    }
  }
}

TEST(Stomphia, SameSeedSameTreeNewSeedNewTree) {
  const std::string a = dump_tree(compile_text(kDefault));
  EXPECT_EQ(a, dump_tree(compile_text(kDefault)));
  const std::string b = dump_tree(compile_text("version: 1\nseed: 2\nscene:\n  - kind: stomphia_coccinea\n"));
  EXPECT_NE(a, b);
}

TEST(Stomphia, TooBigABendIsASemanticError) {
  LoadedSpec s = load_spec_text("version: 1\nscene:\n  - kind: stomphia_coccinea\n    bend: {angle: 270}\n", "t.yaml");
  EXPECT_FALSE(s.spec);
  ASSERT_FALSE(s.diagnostics.list().empty());
  EXPECT_EQ(s.diagnostics.list()[0].pointer, "/scene/0/bend/angle");
}

}  // namespace
}  // namespace reef::compiler
