#pragma once
// A spec's timeline: named phases with durations, and keyframed tracks that drive any
// numeric spec parameter, addressed by its JSON pointer. A frame is the spec with its
// keyed values applied, validated and lowered like any other spec.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "reef/compiler/lower/lower.hpp"
#include "reef/compiler/source/diagnostic.hpp"
#include "reef/compiler/source/document.hpp"

namespace reef::compiler {

enum class Interpolation : std::uint8_t { linear, step, smooth };

struct Key {
  double time = 0;
  double value = 0;
  Position position;    // of the key's value, for diagnostics
  std::string pointer;  // /timeline/tracks/i/keys/j
};

struct Track {
  std::string target;   // the JSON pointer into the spec it drives
  Interpolation interpolation = Interpolation::linear;
  bool integer = false; // the target is an integer parameter
  std::vector<Key> keys;
  std::string pointer;  // /timeline/tracks/i
  int item = -1;        // the scene item it lies under, -1 for spec-wide settings
  bool rigid = false;   // drives the item's transform translate or rotate: animated by the node
  // The value at time t: the first key's before it, the last's after.
  double at(double t) const;
};

struct Phase {
  std::string name;
  double start = 0, duration = 0;
};

struct Timeline {
  std::string name = "whole";  // the animation that plays every phase
  double fps = 4;
  std::vector<Phase> phases;
  std::vector<Track> tracks;
  double duration() const;
  std::size_t frame_count() const;        // frames at 0, 1/fps, ... up to the end, both ends included
  double frame_time(std::size_t i) const;  // i / fps, the last frame exactly at the end
  std::size_t frame_at(double t) const;    // the frame nearest t
};

// Reads and checks the `timeline` of a schema-checked document (defaults filled): every
// pointer names a numeric parameter, key times rise strictly within the timeline, and every
// keyed value lies in its parameter's range at every frame. Errors go to `diagnostics`;
// nullopt when the document has no timeline or any error was found.
std::optional<Timeline> read_timeline(const Value& doc, Diagnostics& diagnostics);

// The document with the timeline's values at time t applied (rigid tracks too unless
// `skip_rigid`), its `timeline` removed, ready to validate and lower.
Value frame_document(const Value& doc, const Timeline& timeline, double t, bool skip_rigid = false);

// Validates and lowers the frame at time t; nullopt with diagnostics on error.
std::optional<CompiledSpec> lower_frame(const Value& doc, const Timeline& timeline, double t, Diagnostics& diagnostics,
                                        bool skip_rigid = false);

// Every frame validated and lowered with its rigid tracks left to the nodes (a rigid
// track's values are range-checked by read_timeline, and a rigid item presses no partner),
// `threads` at once (0: hardware). Diagnostics come in frame order up to the first frame
// that fails, as one thread would find them; nullopt when one fails.
std::optional<std::vector<CompiledSpec>> lower_frames(const Value& doc, const Timeline& timeline, unsigned threads,
                                                     Diagnostics& diagnostics);

// The rigid motion of a scene item at time t: its transform at t (from the spec and the
// rigid tracks), as translate, rotate (degrees) and scale.
struct ItemTransform {
  vec3 translate{0.0}, rotate{0.0}, scale{1.0};
};
ItemTransform item_transform(const Value& doc, const Timeline& timeline, std::size_t item, double t);

}  // namespace reef::compiler
