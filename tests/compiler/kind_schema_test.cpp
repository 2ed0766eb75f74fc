#include <gtest/gtest.h>

#include <fstream>

#include "reef/compiler/schema/kind_schema.hpp"
#include "reef/tree.hpp"
#include "support/paths.hpp"

namespace reef::compiler {
namespace {

nlohmann::ordered_json committed_schema() {
  std::ifstream in(std::string(REEF_SOURCE_DIR) + "/schema/reef.schema.json");
  return nlohmann::ordered_json::parse(in);
}

// The keys every node shares, which the generator adds around a kind's own.
bool shared_key(const std::string& key) {
  for (const char* k : {"kind", "name", "transform", "colour", "material", "mottle", "bands", "pieces"})
    if (key == k) return true;
  return false;
}

// Each spec kind's description, parameters and required keys, made from its descriptors,
// are the committed schema's, key for key and in order.
TEST(KindSchema, EachKindsFragmentIsTheCommittedSchemas) {
  const nlohmann::ordered_json schema = committed_schema();
  const auto kinds = spec_kind_schemas();
  ASSERT_EQ(kinds.size(), std::variant_size_v<NodeData> - 1);  // every kind in the tree's list but affine
  for (const auto& [name, kind] : kinds) {
    SCOPED_TRACE(name);
    const nlohmann::ordered_json& committed = schema["definitions"].at(name);
    EXPECT_EQ(kind.description, committed["description"].get<std::string>());
    nlohmann::ordered_json own = nlohmann::ordered_json::object();
    for (const auto& [key, value] : committed["properties"].items())
      if (!shared_key(key)) own[key] = value;
    EXPECT_EQ(kind.properties.dump(2), own.dump(2));
    std::vector<std::string> required;
    for (const auto& r : committed["required"])
      if (r != "kind") required.push_back(r.get<std::string>());
    EXPECT_EQ(kind.required, required);
  }
}

template <typename... T>
std::vector<std::string> names_of(std::type_identity<std::variant<T...>>) {
  return {std::string(T::info.name)...};
}

TEST(KindSchema, KindsComeInTheTreesOrderWithoutAffine) {
  std::vector<std::string> names, expected = names_of(std::type_identity<NodeData>{});
  std::erase(expected, "affine");
  for (const auto& [name, kind] : spec_kind_schemas()) names.push_back(name);
  EXPECT_EQ(names, expected);
  EXPECT_EQ(names.front(), "point");
  EXPECT_EQ(names.back(), "taper");
}

}  // namespace
}  // namespace reef::compiler
