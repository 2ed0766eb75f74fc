#include "reef/compiler/schema/kind_schema.hpp"

#include <cmath>

#include "reef/tree.hpp"

namespace reef::compiler {

namespace {

using Json = nlohmann::ordered_json;

// A whole number prints as an integer, as the schema writes it (270, not 270.0).
Json number_json(double x) {
  if (std::floor(x) == x && std::abs(x) < 1e15) return static_cast<std::int64_t>(x);
  return x;
}

Json default_json(const ParamDefault& d) {
  switch (d.form) {
    case ParamDefault::Form::number: return number_json(d.number);
    case ParamDefault::Form::vector:
      return Json::array({number_json(d.vector[0]), number_json(d.vector[1]), number_json(d.vector[2])});
    case ParamDefault::Form::name: return std::string(d.name);
    case ParamDefault::Form::empty_list: return Json::array();
    case ParamDefault::Form::none: break;
  }
  return nullptr;
}

void add_default(Json& out, const Param& p) {
  if (p.fallback.form != ParamDefault::Form::none) out["default"] = default_json(p.fallback);
}

Json number_schema(const Param& p) {
  Json out;
  out["type"] = "number";
  out["description"] = p.description;
  if (p.low && !p.low->exclusive) out["minimum"] = number_json(p.low->value);
  if (p.high && !p.high->exclusive) out["maximum"] = number_json(p.high->value);
  if (p.low && p.low->exclusive) out["exclusiveMinimum"] = number_json(p.low->value);
  if (p.high && p.high->exclusive) out["exclusiveMaximum"] = number_json(p.high->value);
  add_default(out, p);
  return out;
}

Json ref_schema(const Param& p, const char* definition) {
  Json out;
  out["$ref"] = definition;
  out["description"] = p.description;
  add_default(out, p);
  return out;
}

Json name_schema(const Param& p) {
  Json out;
  out["type"] = "string";
  out["enum"] = Json::array();
  for (std::string_view n : p.names) out["enum"].push_back(std::string(n));
  out["description"] = p.description;
  add_default(out, p);
  return out;
}

Json index_pairs_schema(const Param& p) {
  Json index;
  index["type"] = "integer";
  if (p.low) index["minimum"] = number_json(p.low->value);
  Json pair;
  pair["type"] = "array";
  pair["items"] = index;
  pair["minItems"] = 2;
  pair["maxItems"] = 2;
  Json out;
  out["type"] = "array";
  out["items"] = pair;
  add_default(out, p);
  if (p.max_items) out["maxItems"] = p.max_items;
  out["description"] = p.description;
  return out;
}

Json param_schema(const Param& p) {
  switch (p.type) {
    case ParamType::number: return number_schema(p);
    case ParamType::vector: return ref_schema(p, "#/definitions/vec3");
    case ParamType::range: return ref_schema(p, "#/definitions/range");
    case ParamType::name: return name_schema(p);
    case ParamType::index_pairs: return index_pairs_schema(p);
  }
  return nullptr;
}

Json children_schema(std::size_t min_items) {
  Json out;
  out["type"] = "array";
  out["items"] = Json{{"$ref", "#/definitions/node"}};
  out["minItems"] = min_items;
  out["maxItems"] = 10000;
  out["description"] = "The nodes combined by this operator.";
  return out;
}

Json child_schema() {
  Json out;
  out["$ref"] = "#/definitions/node";
  out["description"] = "The node this warp deforms.";
  return out;
}

template <SpecKind T>
KindSchema schema_of() {
  KindSchema out{std::string(T::description), Json::object(), {}};
  for (const Param& p : T::params) {
    out.properties[std::string(p.key)] = param_schema(p);
    if (p.required) out.required.emplace_back(p.key);
  }
  if constexpr (T::info.role == KindRole::combiner) {
    out.properties["children"] = children_schema(min_children_of<T>());
    out.required.emplace_back("children");
  }
  if constexpr (T::info.role == KindRole::warp) {
    out.properties["child"] = child_schema();
    out.required.emplace_back("child");
  }
  return out;
}

template <typename... T>
std::vector<std::pair<std::string, KindSchema>> schemas_of(std::type_identity<std::variant<T...>>) {
  std::vector<std::pair<std::string, KindSchema>> out;
  const auto add = [&]<typename K>(std::type_identity<K>) {
    if constexpr (SpecKind<K>) out.emplace_back(std::string(K::info.name), schema_of<K>());
  };
  (add(std::type_identity<T>{}), ...);
  return out;
}

}  // namespace

std::vector<std::pair<std::string, KindSchema>> spec_kind_schemas() { return schemas_of(std::type_identity<NodeData>{}); }

}  // namespace reef::compiler
