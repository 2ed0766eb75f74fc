// The timeline's schema: the phases and keyframe tracks that timeline.cpp reads.
#include "reef/compiler/schema/spec_schema.hpp"
#include "reef/compiler/schema/vocabulary.hpp"

namespace reef::compiler {

namespace {

using namespace schema;

Json phases() {
  const Json phase = record("A named stretch of the timeline.", {"name", "duration"},
                            {{"name", name("Name of the phase and of its glTF animation.")},
                             {"duration", num("Length of the phase, seconds: a whole number of frames.",
                                              {.exmin = 0, .max = 3600})}});
  return {{"type", "array"},
          {"minItems", 1},
          {"maxItems", 64},
          {"description", "The phases in order; each is one glTF animation named after it."},
          {"items", phase}};
}

Json keys() {
  const Json key =
      record("One keyframe.", {"time", "value"},
             {{"time", num("Time of the key from the start of the timeline, seconds.", {.min = 0, .max = 3600})},
              {"value", num("The parameter's value at that time, in its own units.")}});
  return {{"type", "array"},
          {"minItems", 1},
          {"maxItems", 10000},
          {"description", "Keys in rising time; before the first and after the last the value holds."},
          {"items", key}};
}

Json tracks() {
  const Json pointer = {
      {"type", "string"},
      {"pattern", "^(/[^/]*)+$"},
      {"description",
       "JSON pointer to the numeric parameter this track drives, e.g. /scene/0/body/height or "
       "/scene/1/transform/translate/0. Keyed values must lie in that parameter's range at every frame."}};
  const Json track = record(
      "The keyframes of one numeric parameter.", {"pointer", "keys"},
      {{"pointer", pointer},
       {"interpolation", enumeration("Between keys: linear, step (hold until the next key) or smooth (ease in and out).",
                                     {"linear", "step", "smooth"}, "linear")},
       {"keys", keys()}});
  return {{"type", "array"},
          {"maxItems", 1000},
          {"default", Json::array()},
          {"description", "Keyframed parameters; at most one track per parameter."},
          {"items", track}};
}

}  // namespace

nlohmann::ordered_json timeline_schema() {
  return record(
      "An animation: named phases one after another, and tracks of keyframes that drive numeric spec parameters. Each "
      "frame is the spec with its keyed values applied, meshed like any spec; the glTF plays the frames as a flipbook, "
      "one animation per phase and one for the whole.",
      {"phases"},
      {{"name", name("Name of the glTF animation that plays every phase.", "whole")},
       {"fps", num("Frames per second: a frame is meshed at every 1/fps seconds, from 0 to the end.",
                   {.def = 4, .exmin = 0, .max = 60})},
       {"phases", phases()},
       {"tracks", tracks()}});
}

}  // namespace reef::compiler
