#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

namespace reef::compiler {

// What a schema node expects, in words: the validator's messages ("found 5, expected an array
// of 3 numbers from -1000000 to 1000000 (vec3)") and the reference's Type column come from
// here, so the two never word a type or a range differently. A subclass adds only markup.
// Json is nlohmann::json (the validator's) or nlohmann::ordered_json (the reference's, in the
// schema's file order).
template <class Json>
class SchemaDescriber {
 public:
  // `root` is the schema whose "definitions" the $refs name.
  explicit SchemaDescriber(const Json& root) : root_(root) {}
  virtual ~SchemaDescriber() = default;

  // "a number more than 0 and at most 1000", or with `plural` "numbers more than 0 ...".
  // `path` names the node for the markup hooks (the reference's sub-object headings).
  std::string describe(const Json& s, bool plural = false, const std::string& path = "") const;
  // "3 numbers", "2 items": n items of an array schema, named by their type.
  std::string item_count(const Json& array, std::size_t n) const;
  // One bound of a number: "at least 0", "more than 0", "at most 1", "less than 360".
  static std::string bound(const std::string& keyword, const Json& limit);

 protected:
  // A value the spec writes as is (an enum word, a const, a pattern): 'golden' by default.
  virtual std::string literal(const Json& v) const;
  // A definition's name as the text shows it ("vec3", "nodes").
  virtual std::string name(const std::string& text, const std::string& definition) const;
  // An object with its own fields at `path`, given its words so far ("an object", "{a, b}").
  virtual std::string object(const Json& s, const std::string& path, const std::string& words) const;

 private:
  std::string describe_ref(const Json& s, bool plural, const std::string& path) const;
  std::string describe_typed(const Json& s, const std::string& type, bool plural, const std::string& path) const;
  std::string describe_array(const Json& s, bool plural, const std::string& path) const;
  std::string describe_alternatives(const Json& alternatives, bool plural, const std::string& path) const;

  const Json& root_;
};

// A schema number as its author wrote it: shortest round-trip digits, never in exponent form.
template <class Json>
std::string schema_number(const Json& v);

extern template class SchemaDescriber<nlohmann::json>;
extern template class SchemaDescriber<nlohmann::ordered_json>;

}  // namespace reef::compiler
