#pragma once
// Shared helpers of the compiler's tests: a spec's text or an example compiled (its
// diagnostics failing the test), its features or nodes of one kind, and the node built
// from a spec path.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "reef/compiler/compile.hpp"
#include "support/helpers.hpp"

namespace reef::test {

inline compiler::CompiledSpec compile_text(const std::string& text) {
  compiler::LoadedSpec s = compiler::load_spec_text(text, "t.yaml");
  for (const auto& d : s.diagnostics.list()) ADD_FAILURE() << compiler::format_diagnostic(d, compiler::DiagnosticFormat::text);
  EXPECT_TRUE(s.spec);
  return s.spec ? std::move(*s.spec) : compiler::CompiledSpec{};
}

inline compiler::CompiledSpec load_example(const std::string& name) {
  compiler::LoadedSpec s = compiler::load_spec(source_dir() + "/examples/" + name);
  for (const auto& d : s.diagnostics.list()) ADD_FAILURE() << compiler::format_diagnostic(d, compiler::DiagnosticFormat::text);
  EXPECT_TRUE(s.spec);
  return s.spec ? std::move(*s.spec) : compiler::CompiledSpec{};
}

// The features of one kind ("tentacle_tip", "arm", "bump", ...).
inline std::vector<compiler::Feature> of_kind(const compiler::CompiledSpec& c, const std::string& kind) {
  std::vector<compiler::Feature> out;
  for (const compiler::Feature& f : c.features)
    if (f.kind == kind) out.push_back(f);
  return out;
}

// The tree's nodes of one kind.
inline std::vector<NodeId> of_kind(const compiler::CompiledSpec& c, NodeKind kind) {
  std::vector<NodeId> out;
  for (NodeId i = 0; i < c.tree.size(); ++i)
    if (kind_of(c.tree.node(i).data) == kind) out.push_back(i);
  return out;
}

// The first node built from `origin`; a test failure when there is none.
inline NodeId find_origin(const Tree& t, const std::string& origin) {
  for (NodeId i = 0; i < t.size(); ++i)
    if (t.node(i).origin == origin) return i;
  ADD_FAILURE() << "no node from " << origin;
  return 0;
}

}  // namespace reef::test
