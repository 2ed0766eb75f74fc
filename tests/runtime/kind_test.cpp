#include <gtest/gtest.h>

#include <set>

#include "reef/tree.hpp"

namespace reef {

// A primitive with its field and bounds but no sizing hint and no dump.
struct Lacking {
  static constexpr KindInfo info{"lacking", 31, KindRole::primitive};
};
FieldSample sample(const Lacking&, vec3) { return {}; }
double value(const Lacking&, vec3) { return 0.0; }
Box bounds(const Lacking&) { return {}; }

// The same with every piece.
struct Complete : Lacking {};
void sizing_hint(const Complete&, std::vector<SizingPiece>&) {}
void write_params(const Complete&, ParamWriter&) {}

namespace {

static_assert(!NodeKindType<Lacking>, "a kind without its sizing hint and dump must not count as a kind");
static_assert(NodeKindType<Complete>);
static_assert(CombinerKind<Sum> && !PrimitiveKind<Sum>);
static_assert(StreamingCombinerKind<Union> && !StreamingCombinerKind<PreciseContact>);

template <typename... T>
void each_kind(std::type_identity<std::variant<T...>>, auto&& f) {
  (f(T{}), ...);
}

TEST(Kinds, EachKindsNameIdAndRoleComeFromItsOwnInfo) {
  std::set<int> ids;
  std::set<std::string_view> names;
  each_kind(std::type_identity<NodeData>{}, [&](const auto& x) {
    using T = std::decay_t<decltype(x)>;
    const NodeKind kind = kind_of(NodeData{x});
    EXPECT_EQ(static_cast<int>(kind), T::info.id);
    EXPECT_EQ(kind_name(kind), T::info.name);
    EXPECT_EQ(role_of(kind), T::info.role);
    EXPECT_TRUE(ids.insert(T::info.id).second) << T::info.name;
    EXPECT_TRUE(names.insert(T::info.name).second) << T::info.name;
  });
  EXPECT_EQ(ids.size(), std::variant_size_v<NodeData>);
  EXPECT_EQ(kind_of(NodeData{Bend{}}), NodeKind::k_bend);
  EXPECT_EQ(static_cast<int>(NodeKind::k_taper), 67);  // saved trees keep their ids
}

// A writer that keeps the keys it is given, nested ones as "outer.inner".
class Keys final : public ParamWriter {
 public:
  std::vector<std::string> keys;
  void number(std::string_view k, double) override { add(k); }
  void flag(std::string_view k, bool) override { add(k); }
  void vector(std::string_view k, vec3) override { add(k); }
  void numbers(std::string_view k, std::span<const double>) override { add(k); }
  void name(std::string_view k, std::string_view) override { add(k); }
  void matrix_rows(std::string_view k, const mat4&) override { add(k); }
  void index_pairs(std::string_view k, std::span<const std::pair<std::uint32_t, std::uint32_t>>) override { add(k); }
  void index_lists(std::string_view k, std::span<const std::vector<std::uint32_t>>) override { add(k); }
  void begin_object(std::string_view k) override { prefix_ = std::string(k) + "."; }
  void end_object() override { prefix_.clear(); }

 private:
  void add(std::string_view k) { keys.push_back(prefix_ + std::string(k)); }
  std::string prefix_;
};

TEST(Kinds, EachKindWritesItsOwnDumpParameters) {
  Keys point, contact, pressed;
  write_params(Point{}, point);
  EXPECT_EQ(point.keys, (std::vector<std::string>{"centre", "shape.kernel", "shape.radius", "shape.support"}));
  write_params(PreciseContact{0.2, false}, contact);
  write_params(PreciseContact{0.2, true}, pressed);
  EXPECT_EQ(contact.keys, (std::vector<std::string>{"band"}));
  EXPECT_EQ(pressed.keys, (std::vector<std::string>{"band", "deform_first"}));
}

TEST(Kinds, ACombinersBoundsAndSizingAreItsOwn) {
  const Box a{vec3(0), vec3(2)}, b{vec3(1), vec3(3)};
  const std::vector<Box> both{a, b};
  EXPECT_EQ(combined_bounds(Union{}, both).hi, vec3(3));
  EXPECT_EQ(combined_bounds(Intersection{}, both).lo, vec3(1));
  EXPECT_EQ(combined_bounds(Difference{}, both).hi, vec3(2));
  EXPECT_EQ(combined_bounds(RicciBlend{-4.0}, both).lo, vec3(1));  // a smooth intersection
  EXPECT_EQ(child_sizing(Difference{}, 1), ChildSizing::cut);
  EXPECT_EQ(child_sizing(Difference{}, 0), ChildSizing::whole);
  EXPECT_EQ(child_sizing(PreciseContact{0.2, true}, 1), ChildSizing::pressing);
  EXPECT_EQ(child_sizing(PreciseContact{0.2, false}, 1), ChildSizing::whole);
}

}  // namespace
}  // namespace reef
