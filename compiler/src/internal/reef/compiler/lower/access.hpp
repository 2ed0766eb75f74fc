#pragma once
// Reading a schema-checked document: every key the schema defaults is present.
#include <string>
#include <string_view>
#include <vector>

#include "reef/compiler/source/document.hpp"
#include "reef/math.hpp"

namespace reef::compiler {

const Value& member(const Value& v, std::string_view key);  // an empty null when absent
bool has(const Value& v, std::string_view key);
double number(const Value& v, std::string_view key, double fallback = 0.0);
std::string text(const Value& v, std::string_view key, std::string fallback = {});
vec3 vector3(const Value& v, std::string_view key, vec3 fallback = vec3(0.0));
std::vector<double> numbers(const Value& v, std::string_view key);
// The validator fills every default the schema gives before a spec is lowered, so a
// generator reads its values from the schema alone: a key missing here is a bug (a
// logic_error), never a place for a second default that could drift from the schema's.
const Value& filled(const Value& v, std::string_view key);

}  // namespace reef::compiler

namespace reef {
class Pcg32;
}

namespace reef::compiler {

// A shape parameter given as a number, or as {min, max}: a seeded draw from the range,
// so one spec and a list of seeds give a family of distinct creatures.
double varying(const Value& v, std::string_view key, Pcg32& rng, double fallback);

}  // namespace reef::compiler
