#include "reef/compiler/schema/vocabulary.hpp"

namespace reef::compiler::schema {

namespace {

// Adds `key` unless `value` is null (a helper's argument left out).
void put(Json& j, const char* key, const Json& value) {
  if (!value.is_null()) j[key] = value;
}

Json described_ref(const std::string& definition, const std::string& desc, const Json& def) {
  Json j = ref(definition, desc);
  put(j, "default", def);
  return j;
}

Json bounded_number(const Json& minimum, const Json& maximum) {
  return {{"type", "number"}, {"minimum", minimum}, {"maximum", maximum}};
}

}  // namespace

Json num(const std::string& desc, const NumberLimits& limits) {
  Json j = {{"type", limits.integer ? "integer" : "number"}, {"description", desc}};
  put(j, "minimum", limits.min);
  put(j, "maximum", limits.max);
  put(j, "exclusiveMinimum", limits.exmin);
  put(j, "exclusiveMaximum", limits.exmax);
  put(j, "default", limits.def);
  return j;
}

Json seed(const std::string& desc, const Json& def) {
  return num(desc, {.def = def, .min = 0, .max = 4294967295LL, .integer = true});
}

Json vec3(const std::string& desc, const Json& def) { return described_ref("vec3", desc, def); }

Json colour(const std::string& desc, const Json& def) { return described_ref("colour", desc, def); }

Json enumeration(const std::string& desc, const std::vector<std::string>& values, const Json& def) {
  Json j = {{"type", "string"}, {"enum", values}, {"description", desc}};
  put(j, "default", def);
  return j;
}

Json boolean(const std::string& desc, bool def) {
  return {{"type", "boolean"}, {"default", def}, {"description", desc}};
}

Json ref(const std::string& definition, const std::string& desc) {
  return {{"$ref", "#/definitions/" + definition}, {"description", desc}};
}

Json name(const std::string& desc, const Json& def) {
  Json j = {{"type", "string"}, {"minLength", 1}, {"maxLength", 64}, {"pattern", "^[A-Za-z_][A-Za-z0-9_.-]*$"}};
  put(j, "default", def);
  j["description"] = desc;
  return j;
}

Json obj(const std::string& desc, const Json& props) {
  return {{"type", "object"},
          {"additionalProperties", false},
          {"description", desc},
          {"default", Json::object()},
          {"properties", props}};
}

Json record(const std::string& desc, const std::vector<std::string>& required, const Json& props) {
  Json j = {{"type", "object"}, {"additionalProperties", false}};
  if (!required.empty()) j["required"] = required;
  j["description"] = desc;
  j["properties"] = props;
  return j;
}

Json array(const Json& items, int min_items, int max_items) {
  Json j = {{"type", "array"}, {"items", items}};
  if (min_items > 0) j["minItems"] = min_items;
  j["maxItems"] = max_items;
  return j;
}

Json with(Json base, const Json& more) {
  for (const auto& [key, value] : more.items()) base[key] = value;
  return base;
}

Json varnum(const std::string& desc, const Json& def, const Json& minimum, const Json& maximum) {
  const auto end = [&](const char* what) { return with(bounded_number(minimum, maximum), {{"description", what}}); };
  const Json range = {{"type", "object"},
                      {"additionalProperties", false},
                      {"required", {"min", "max"}},
                      {"properties", {{"min", end("Low end of the range.")}, {"max", end("High end of the range.")}}}};
  return {{"oneOf", Json::array({bounded_number(minimum, maximum), range})},
          {"default", def},
          {"description", desc + " A number, or {min, max} for a seeded random draw."}};
}

Json divergence_angle(const std::string& desc) {
  const Json open = {{"type", "number"}, {"exclusiveMinimum", 0}, {"exclusiveMaximum", 360}};
  return {{"oneOf", Json::array({open, {{"const", "golden"}}})}, {"default", 137.5}, {"description", desc}};
}

}  // namespace reef::compiler::schema
