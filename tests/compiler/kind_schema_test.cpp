#include <gtest/gtest.h>

#include <fstream>

#include "reef/compiler/schema/kind_schema.hpp"

namespace reef::compiler {
namespace {

nlohmann::ordered_json committed_schema() {
  std::ifstream in(REEF_SOURCE_DIR "/schema/reef.schema.json");
  return nlohmann::ordered_json::parse(in);
}

// The keys every node shares, which the generator adds around a kind's own.
bool shared_key(const std::string& key) {
  for (const char* k : {"kind", "name", "transform", "colour", "material", "pieces"})
    if (key == k) return true;
  return false;
}

// Each spec kind's description, parameters and required keys, made from its descriptors,
// are the committed schema's, key for key and in order.
TEST(KindSchema, EachKindsFragmentIsTheCommittedSchemas) {
  const nlohmann::ordered_json schema = committed_schema();
  const auto kinds = spec_kind_schemas();
  ASSERT_EQ(kinds.size(), 16u);  // every kind in the tree's list but affine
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

TEST(KindSchema, KindsComeInTheTreesOrderWithoutAffine) {
  std::vector<std::string> names;
  for (const auto& [name, kind] : spec_kind_schemas()) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"point", "segment", "cone", "circle", "disk", "cylinder", "sum", "ricci_blend",
                                             "union", "intersection", "difference", "controlled_blend", "precise_contact",
                                             "bend", "twist", "taper"}));
}

}  // namespace
}  // namespace reef::compiler
