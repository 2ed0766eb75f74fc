#include "reef/compiler/lower/access.hpp"

#include <stdexcept>

namespace reef::compiler {

const Value& filled(const Value& v, std::string_view key) {
  const Value& m = member(v, key);
  if (m.type == Value::Type::null) throw std::logic_error("'" + std::string(key) + "' has no schema default");
  return m;
}

const Value& member(const Value& v, std::string_view key) {
  static const Value null_value;
  const Value* m = v.find(key);
  return m ? *m : null_value;
}

bool has(const Value& v, std::string_view key) { return v.find(key) != nullptr; }

double number(const Value& v, std::string_view key, double fallback) {
  const Value& m = member(v, key);
  return m.is_number() ? m.number : fallback;
}

std::string text(const Value& v, std::string_view key, std::string fallback) {
  const Value& m = member(v, key);
  return m.type == Value::Type::string ? m.text : fallback;
}

vec3 vector3(const Value& v, std::string_view key, vec3 fallback) {
  const Value& m = member(v, key);
  if (m.type != Value::Type::sequence || m.items.size() != 3) return fallback;
  return {m.items[0].number, m.items[1].number, m.items[2].number};
}

std::vector<double> numbers(const Value& v, std::string_view key) {
  std::vector<double> out;
  for (const Value& i : member(v, key).items) out.push_back(i.number);
  return out;
}

}  // namespace reef::compiler

#include "reef/attr/random.hpp"

namespace reef::compiler {

double varying(const Value& v, std::string_view key, Pcg32& rng, double fallback) {
  const Value& m = member(v, key);
  // Draw even for plain numbers, so adding a range to one parameter leaves the others alone.
  const double u = rng.uniform();
  if (m.is_number()) return m.number;
  if (m.type == Value::Type::mapping) {
    const double lo = number(m, "min", fallback), hi = number(m, "max", fallback);
    return lo + (hi - lo) * u;
  }
  return fallback;
}

}  // namespace reef::compiler
