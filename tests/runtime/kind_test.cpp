#include <gtest/gtest.h>

#include <map>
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

// Every runtime piece, but nothing a spec needs: no description, parameters nor builder.
struct Unwritten : Lacking {};
void sizing_hint(const Unwritten&, std::vector<SizingPiece>&) {}
void write_params(const Unwritten&, ParamWriter&) {}

// The same with every piece.
struct Complete : Unwritten {
  static constexpr std::string_view description = "A test kind.";
  static constexpr auto params = no_params;
};
Complete build(std::type_identity<Complete>, ParamReader&) { return {}; }

// A warp with every piece but the check of its child.
struct Unchecked {
  static constexpr KindInfo info{"unchecked", 90, KindRole::warp};
  static constexpr std::string_view description = "A test warp.";
  static constexpr auto params = no_params;
};
WarpedPoint to_rest(const Unchecked&, vec3 p) { return {p, mat3(1.0)}; }
vec3 to_world(const Unchecked&, vec3 p) { return p; }
vec3 direction_to_world(const Unchecked&, vec3, vec3 d) { return d; }
Box rest_region(const Unchecked&, const Box& b) { return b; }
template <FieldValue S, typename Child>
S field_through(const Unchecked&, vec3 p, Child&& child) { return child(p); }
Box world_bounds(const Unchecked&, const Box& b) { return b; }
double length_scale(const Unchecked&) { return 1.0; }
void write_params(const Unchecked&, ParamWriter&) {}
Unchecked build(std::type_identity<Unchecked>, ParamReader&) { return {}; }

namespace {

static_assert(!NodeKindType<Lacking>, "a kind without its sizing hint and dump must not count as a kind");
static_assert(!NodeKindType<Unwritten>, "a kind without its spec description and builder must not count as a kind");
static_assert(NodeKindType<Complete>);
static_assert(WarpKind<Unchecked> && !SpecKind<Unchecked>, "a warp must check that it stays invertible");
static_assert(SpecKind<Twist> && !SpecKind<Affine> && TransformKind<Affine>);
static_assert(min_children_of<Difference>() == 2 && min_children_of<Union>() == 1);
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

// A spec node as a map of numbers and vectors; the errors it is told, as "key: code: message".
class Spec final : public ParamReader {
 public:
  std::map<std::string, double, std::less<>> numbers_;
  std::map<std::string, vec3, std::less<>> vectors_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs_;
  std::size_t children_ = 0;
  std::vector<std::string> errors;

  double number(std::string_view k) override { return numbers_.at(std::string(k)); }
  vec3 vector(std::string_view k) override { return vectors_.at(std::string(k)); }
  std::vector<double> numbers(std::string_view) override { return {}; }
  std::string name(std::string_view) override { return "wyvill"; }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> index_pairs(std::string_view) override { return pairs_; }
  std::size_t child_count() override { return children_; }
  void error(std::string_view k, ParamError c, const std::string& m) override {
    errors.push_back(std::string(k) + ": " + std::to_string(static_cast<int>(c)) + ": " + m);
  }
  void error(std::string_view k, std::size_t i, ParamError c, const std::string& m) override {
    error(std::string(k) + "/" + std::to_string(i), c, m);
  }
};

TEST(Kinds, EachKindBuildsItselfFromItsParameters) {
  Spec disk;
  disk.vectors_ = {{"centre", vec3(1, 2, 3)}, {"normal", vec3(0, 0, 1)}};
  disk.numbers_ = {{"radius", 2.0}, {"thickness", 1.0}};
  const Disk d = build(std::type_identity<Disk>{}, disk);
  EXPECT_EQ(d.centre, vec3(1, 2, 3));
  EXPECT_DOUBLE_EQ(d.disk_radius, 1.5);  // the visible radius less the rounding
  EXPECT_DOUBLE_EQ(d.shape.radius, 0.5);
  EXPECT_TRUE(disk.errors.empty());
  disk.numbers_["thickness"] = 4.0;
  build(std::type_identity<Disk>{}, disk);
  EXPECT_EQ(disk.errors, (std::vector<std::string>{
                             "thickness: 0: the disk is thicker than it is wide: found thickness 4, expected below 2 x radius = 4"}));

  Spec blend;
  blend.children_ = 2;
  blend.pairs_ = {{0, 1}, {1, 1}, {0, 7}};
  EXPECT_EQ(build(std::type_identity<ControlledBlend>{}, blend).edges.size(), 3u);
  EXPECT_EQ(blend.errors, (std::vector<std::string>{
                              "edges/1: 0: an edge must join two different children",
                              "edges/2: 1: the edge names child 7 but there are only 2 children (numbered from 0)"}));
}

TEST(Kinds, AWarpChecksItStaysInvertibleOverItsChild) {
  Spec spec;
  const Box small{vec3(-1), vec3(1)}, tall{vec3(-1, 0, -1), vec3(1, 30, 1)};
  check_child(Taper{-0.1}, small, spec);
  EXPECT_TRUE(spec.errors.empty());
  check_child(Taper{-0.1}, tall, spec);  // 1 - 0.1 * 30 < 0
  ASSERT_EQ(spec.errors.size(), 1u);
  EXPECT_EQ(spec.errors[0].substr(0, 8), "rate: 0:");
}

TEST(Kinds, EverySpecKindDeclaresEachKeyOnce) {
  each_kind(std::type_identity<NodeData>{}, [&](const auto& x) {
    using T = std::decay_t<decltype(x)>;
    if constexpr (SpecKind<T>) {
      std::set<std::string_view> keys;
      for (const Param& p : T::params) {
        EXPECT_TRUE(keys.insert(p.key).second) << T::info.name << "." << p.key;
        EXPECT_FALSE(p.description.empty()) << T::info.name << "." << p.key;
        EXPECT_FALSE(p.required && p.fallback.form != ParamDefault::Form::none) << T::info.name << "." << p.key;
      }
      EXPECT_FALSE(T::description.empty()) << T::info.name;
    }
  });
}

}  // namespace
}  // namespace reef
