#include "stomphia_coccinea.hpp"

#include "anemone.hpp"
#include "reef/attr/random.hpp"
#include "reef/compiler/lower/builder.hpp"

namespace reef::compiler {

namespace {

// How far the item's features reach from the top of the axis (no less than the disk).
double crown_reach(const LowerContext& cx, const stomphia::Spec& s, const std::vector<Feature>& planned) {
  double reach = s.body.disk_radius;
  const vec3 top(0, s.body.height, 0);
  for (const Feature& f : cx.features)
    if (f.item == cx.item_name) reach = std::max(reach, glm::length(f.position - top));
  for (const Feature& f : planned) reach = std::max(reach, glm::length(f.position - top));
  return reach;
}

}  // namespace

// Read and check first, then plan every part on a scratch body (the crown's surface
// search and posing read its field), and only then build: an invalid spec adds nothing.
NodeId lower_stomphia(LowerContext& cx, const Value& v, const std::string& ptr) {
  using namespace stomphia;
  const Spec s = read_spec(v);
  const Source src{v, ptr};
  auto nothing = [&] { return add_node(cx.tree, Sum{}, {}, ptr); };
  if (!check_spec(cx, s, src)) return nothing();
  const std::uint64_t seed = mix_seed(cx.seed, static_cast<std::uint64_t>(s.seed) + 0x57a0);
  const BodyShape shape = body_shape(s.body);

  Tree scratch;
  const Body measured = build_body(scratch, s, shape, seed, ptr);
  const auto crown = plan_crown(cx, s, src, scratch, shape, measured, seed);
  if (!crown) return nothing();
  const Feature mouth{cx.item_name, "mouth", 0, {0, measured.disk_top, 0}, {0, 1, 0}, 0.5 * s.mouth.width, s.mouth.length,
                      s.mouth.depth};
  std::vector<Feature> features{mouth};
  for (Feature& f : crown_features(cx.item_name, *crown)) features.push_back(std::move(f));
  const auto bend = plan_bend(cx, s, src, shape, crown_reach(cx, s, features));
  if (!bend) return nothing();

  const Body body = build_body(cx.tree, s, shape, seed, ptr);
  cx.primitives += body.primitives;
  const NodeId creature = build_crown(cx, s, ptr, body.with_mouth, *crown);
  cx.features.insert(cx.features.end(), features.begin(), features.end());
  return build_bend(cx, *bend, ptr, creature);
}

}  // namespace reef::compiler
