#pragma once
// The words the schema is written in: each fragment, beside the code it describes, builds
// its keys with these so that every number, reference and name is spelled one way. Values
// are json, not doubles, so that an integer bound prints as an integer (1000, not 1000.0).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace reef::compiler::schema {

using Json = nlohmann::ordered_json;

// A number's optional default and bounds; null leaves a key out. Written in this order
// with designated initializers: num("...", {.def = 0, .exmin = 0, .max = 1}).
struct NumberLimits {
  Json def = nullptr, min = nullptr, exmin = nullptr, max = nullptr, exmax = nullptr;
  bool integer = false;
};

Json num(const std::string& desc, const NumberLimits& limits = {});
// A seed: an integer from 0 to 2^32 - 1.
Json seed(const std::string& desc, const Json& def);
Json vec3(const std::string& desc, const Json& def = nullptr);
Json colour(const std::string& desc, const Json& def = nullptr);
Json enumeration(const std::string& desc, const std::vector<std::string>& values, const Json& def = nullptr);
Json boolean(const std::string& desc, bool def);
// A reference to one of the shared definitions, described.
Json ref(const std::string& definition, const std::string& desc);
// A name as glTF and the tree dump write it.
Json name(const std::string& desc, const Json& def = nullptr);
// An object of `props` that may be left out (its default is {}).
Json obj(const std::string& desc, const Json& props);
// An object that takes only the keys of `props` and needs those of `required` (none: the
// key is left out).
Json record(const std::string& desc, const std::vector<std::string>& required, const Json& props);
// An array of up to `max_items` `items`, and at least `min_items` unless that is 0 (no bound).
Json array(const Json& items, int min_items, int max_items);
// `base` with the keys of `more` added after its own.
Json with(Json base, const Json& more);
// A number, or {min, max} for a seeded random draw, within [minimum, maximum].
Json varnum(const std::string& desc, const Json& def, const Json& minimum, const Json& maximum);
// An angle between successive copies placed by phyllotaxis, in degrees or golden.
Json divergence_angle(const std::string& desc);

}  // namespace reef::compiler::schema
