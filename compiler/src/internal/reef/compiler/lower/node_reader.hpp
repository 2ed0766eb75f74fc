#pragma once
// Reads a raw node of the spec for its kind's builder (reef/kind.hpp's ParamReader).
#include <span>
#include <string>

#include "reef/compiler/source/diagnostic.hpp"
#include "reef/compiler/source/document.hpp"
#include "reef/kind.hpp"

namespace reef::compiler {

class SpecNodeReader final : public ParamReader {
 public:
  // `params` are the kind's: a key it leaves out reads as their default.
  SpecNodeReader(Diagnostics& diagnostics, const Value& v, const std::string& ptr, std::span<const Param> params)
      : diagnostics_(diagnostics), v_(v), ptr_(ptr), params_(params) {}

  double number(std::string_view key) override;
  vec3 vector(std::string_view key) override;
  std::vector<double> numbers(std::string_view key) override;
  std::string name(std::string_view key) override;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> index_pairs(std::string_view key) override;
  std::size_t child_count() override;
  void error(std::string_view key, ParamError code, const std::string& message) override;
  void error(std::string_view key, std::size_t index, ParamError code, const std::string& message) override;

 private:
  // The kind's description of `key`: reading a key the kind does not declare is a bug.
  const Param& param(std::string_view key) const;

  Diagnostics& diagnostics_;
  const Value& v_;
  const std::string& ptr_;
  std::span<const Param> params_;
};

}  // namespace reef::compiler
