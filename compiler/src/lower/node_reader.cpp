#include "reef/compiler/lower/node_reader.hpp"

#include <algorithm>
#include <stdexcept>

#include "reef/compiler/lower/access.hpp"

namespace reef::compiler {

namespace {

DiagnosticCode code_of(ParamError e) {
  switch (e) {
    case ParamError::semantic: return DiagnosticCode::semantic;
    case ParamError::unknown_name: return DiagnosticCode::unknown_name;
    case ParamError::limit: return DiagnosticCode::limit;
  }
  return DiagnosticCode::semantic;
}

}  // namespace

const Param& SpecNodeReader::param(std::string_view key) const {
  for (const Param& p : params_)
    if (p.key == key) return p;
  throw std::logic_error("a builder read '" + std::string(key) + "', which its kind does not declare");
}

double SpecNodeReader::number(std::string_view key) {
  const ParamDefault& d = param(key).fallback;
  return compiler::number(v_, key, d.form == ParamDefault::Form::number ? d.number : 0.0);
}

vec3 SpecNodeReader::vector(std::string_view key) {
  const ParamDefault& d = param(key).fallback;
  const vec3 fallback = d.form == ParamDefault::Form::vector ? vec3(d.vector[0], d.vector[1], d.vector[2]) : vec3(0.0);
  return vector3(v_, key, fallback);
}

std::vector<double> SpecNodeReader::numbers(std::string_view key) {
  param(key);
  return compiler::numbers(v_, key);
}

std::string SpecNodeReader::name(std::string_view key) {
  const ParamDefault& d = param(key).fallback;
  return text(v_, key, d.form == ParamDefault::Form::name ? std::string(d.name) : std::string());
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> SpecNodeReader::index_pairs(std::string_view key) {
  param(key);
  // From .number (6.0 is an integer too), held below 2^32 so that a huge index stays out of range.
  const auto index = [](const Value& x) { return static_cast<std::uint32_t>(std::min(x.number, 4294967295.0)); };
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (const Value& e : member(v_, key).items) out.emplace_back(index(e.items[0]), index(e.items[1]));
  return out;
}

std::size_t SpecNodeReader::child_count() { return member(v_, "children").items.size(); }

void SpecNodeReader::error(std::string_view key, ParamError code, const std::string& message) {
  const Value& at = member(v_, key);
  diagnostics_.error(code_of(code), at.position, pointer_append(ptr_, key), message).token = at.is_written_scalar();
}

void SpecNodeReader::error(std::string_view key, std::size_t index, ParamError code, const std::string& message) {
  const Value& at = member(v_, key).items.at(index);
  diagnostics_.error(code_of(code), at.position, pointer_append(pointer_append(ptr_, key), index), message).token =
      at.is_written_scalar();
}

}  // namespace reef::compiler
