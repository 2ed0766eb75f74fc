#include "reef/compiler/timeline/timeline.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <set>
#include <thread>

#include "reef/compiler/check/schema.hpp"
#include "reef/compiler/lower/access.hpp"

namespace reef::compiler {

using nlohmann::json;

// ---------------------------------------------------------------------------------------
// Interpolation and frames

double Track::at(double t) const {
  if (keys.empty()) return 0;
  if (t <= keys.front().time) return keys.front().value;
  if (t >= keys.back().time) return keys.back().value;
  // The segment [k_j, k_j+1) that holds t: a value lands exactly at its key's time.
  std::size_t j = 0;
  while (j + 1 < keys.size() && keys[j + 1].time <= t) ++j;
  const Key& a = keys[j];
  if (j + 1 >= keys.size() || t == a.time) return a.value;
  const Key& b = keys[j + 1];
  double u = (t - a.time) / (b.time - a.time);
  switch (interpolation) {
    case Interpolation::step: return a.value;
    case Interpolation::linear: break;
    case Interpolation::smooth: u = u * u * (3 - 2 * u); break;
  }
  return a.value + (b.value - a.value) * u;
}

double Timeline::duration() const {
  double d = 0;
  for (const Phase& p : phases) d += p.duration;
  return d;
}

std::size_t Timeline::frame_count() const {
  return static_cast<std::size_t>(std::floor(duration() * fps + 1e-9)) + 1;
}

double Timeline::frame_time(std::size_t i) const { return static_cast<double>(i) / fps; }

std::size_t Timeline::frame_at(double t) const {
  const double f = std::round(std::max(0.0, t) * fps);
  return std::min(frame_count() - 1, static_cast<std::size_t>(f));
}

namespace {

// ---------------------------------------------------------------------------------------
// JSON pointers resolved through the document and the schema together

std::vector<std::string> split_pointer(const std::string& p) {
  std::vector<std::string> out;
  if (p.empty()) return out;
  std::size_t i = 1;
  while (true) {
    const std::size_t j = p.find('/', i);
    std::string seg = p.substr(i, j == std::string::npos ? std::string::npos : j - i);
    std::string un;
    for (std::size_t k = 0; k < seg.size(); ++k) {
      if (seg[k] == '~' && k + 1 < seg.size()) {
        un += seg[k + 1] == '1' ? '/' : '~';
        ++k;
      } else un += seg[k];
    }
    out.push_back(un);
    if (j == std::string::npos) break;
    i = j + 1;
  }
  return out;
}

// The schemas that apply to `v`: `s` itself and the `then` of every `if` on its kind that
// holds, with `oneOf` narrowed to the branch whose type fits.
std::vector<const json*> applicable(const json& raw, const Value& v) {
  std::vector<const json*> out;
  const json& s = resolve_ref(raw);
  out.push_back(&s);
  if (s.contains("allOf"))
    for (const json& sub : s["allOf"]) {
      if (!sub.contains("if") || !sub.contains("then")) continue;
      const json& cond = sub["if"];
      if (!cond.contains("properties") || !cond["properties"].contains("kind")) continue;
      const Value* kind = v.find("kind");
      if (!kind || kind->type != Value::Type::string) continue;
      // A node's case names its kind; a scene item's, the kinds that are nodes.
      const json& want = cond["properties"]["kind"];
      const bool holds = want.contains("const") ? kind->text == want["const"].get<std::string>()
                                                : want.contains("enum") && std::find(want["enum"].begin(), want["enum"].end(),
                                                                                     kind->text) != want["enum"].end();
      if (holds)
        for (const json* x : applicable(sub["then"], v)) out.push_back(x);
    }
  if (s.contains("oneOf"))
    for (const json& branch : s["oneOf"]) {
      const json& b = resolve_ref(branch);
      if (!b.contains("type") || type_matches(v, b["type"].get<std::string>())) {
        for (const json* x : applicable(b, v)) out.push_back(x);
        break;
      }
    }
  return out;
}

struct Target {
  Value* value = nullptr;       // the number at the pointer
  json range = json::object();  // minimum, maximum, exclusiveMinimum, exclusiveMaximum
  bool integer = false;
  std::string error;            // why the pointer names no numeric parameter
  std::string hint;
};

bool is_index(const std::string& s) {
  return !s.empty() && s.size() < 10 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
         (s.size() == 1 || s[0] != '0');
}

// Walks `pointer` through `doc` and the schema, creating on the way the members that the
// schema defaults (or objects it describes) but the document leaves out.
Target resolve(Value& doc, const std::string& pointer) {
  Target out;
  if (pointer.empty() || pointer[0] != '/') {
    out.error = "a JSON pointer starts with '/'";
    return out;
  }
  const std::vector<std::string> segs = split_pointer(pointer);
  if (!segs.empty() && segs[0] == "timeline") {
    out.error = "a track cannot drive the timeline itself";
    return out;
  }
  Value* v = &doc;
  const json* s = &schema_json();
  std::string at;  // the pointer so far
  for (const std::string& seg : segs) {
    const std::vector<const json*> schemas = applicable(*s, *v);
    const std::string here = at.empty() ? "the document" : at;
    if (v->type == Value::Type::mapping) {
      const json* child = nullptr;
      std::vector<std::string> names;
      for (const json* x : schemas)
        if (x->contains("properties")) {
          for (auto it = (*x)["properties"].begin(); it != (*x)["properties"].end(); ++it) names.push_back(it.key());
          if ((*x)["properties"].contains(seg)) child = &(*x)["properties"][seg];
        }
      if (!child) {
        out.error = here + " has no key '" + seg + "'";
        const std::string guess = closest_match(seg, names);
        if (!guess.empty()) out.hint = "did you mean '" + guess + "'?";
        return out;
      }
      Value* next = v->find(seg);
      if (!next) {
        const json& c = resolve_ref(*child);
        if (child->contains("default")) v->members.push_back({seg, v->position, default_value((*child)["default"], v->position)});
        else if (c.contains("default")) v->members.push_back({seg, v->position, default_value(c["default"], v->position)});
        else if (c.contains("type") && c["type"] == "object") {
          Value m;
          m.type = Value::Type::mapping;
          m.position = v->position;
          m.is_default = true;
          v->members.push_back({seg, v->position, m});
        } else {
          out.error = pointer_append(at, seg) + " is not set and has no default";
          return out;
        }
        next = &v->members.back().value;
      }
      v = next;
      s = child;
    } else if (v->type == Value::Type::sequence) {
      const json* items = nullptr;
      for (const json* x : schemas)
        if (x->contains("items")) items = &(*x)["items"];
      if (!is_index(seg) || !items || std::stoul(seg) >= v->items.size()) {
        out.error = here + " is a list of " + count_of(v->items.size(), "item", "items") + ", with no item '" + seg + "'";
        return out;
      }
      v = &v->items[std::stoul(seg)];
      s = items;
    } else {
      out.error = here + " is " + std::string(v->is_number() ? "a number" : type_name(v->type)) + ", with nothing inside";
      return out;
    }
    at = pointer_append(at, seg);
  }
  const std::vector<const json*> schemas = applicable(*s, *v);
  bool numeric = false;
  for (const json* x : schemas) {
    if (!x->contains("type")) continue;
    const std::string t = (*x)["type"].get<std::string>();
    if (t == "number" || t == "integer") {
      numeric = true;
      out.integer = out.integer || t == "integer";
      for (const char* k : {"minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum"})
        if (x->contains(k)) out.range[k] = (*x)[k];
    }
  }
  if (!numeric || !v->is_number()) {
    out.error = (at.empty() ? std::string("the document") : at) + " is not a numeric parameter";
    return out;
  }
  out.value = v;
  return out;
}

std::string range_text(const json& r) {
  std::string lo, hi;
  if (r.contains("exclusiveMinimum")) lo = "above " + format_number(r["exclusiveMinimum"].get<double>());
  else if (r.contains("minimum")) lo = "from " + format_number(r["minimum"].get<double>());
  if (r.contains("exclusiveMaximum")) hi = "below " + format_number(r["exclusiveMaximum"].get<double>());
  else if (r.contains("maximum")) hi = "up to " + format_number(r["maximum"].get<double>());
  return lo + (lo.empty() || hi.empty() ? "" : " ") + hi;
}

bool in_range(const json& r, double x) {
  if (r.contains("minimum") && x < r["minimum"].get<double>()) return false;
  if (r.contains("maximum") && x > r["maximum"].get<double>()) return false;
  if (r.contains("exclusiveMinimum") && x <= r["exclusiveMinimum"].get<double>()) return false;
  if (r.contains("exclusiveMaximum") && x >= r["exclusiveMaximum"].get<double>()) return false;
  return true;
}

std::optional<std::size_t> item_of(const std::vector<std::string>& segs) {
  if (segs.size() >= 2 && segs[0] == "scene" && is_index(segs[1])) return std::stoul(segs[1]);
  return std::nullopt;
}

bool rigid_pointer(const std::vector<std::string>& segs) {
  return segs.size() == 5 && segs[0] == "scene" && segs[2] == "transform" && (segs[3] == "translate" || segs[3] == "rotate");
}

void set_number(Value& v, double x, bool integer, Position pos) {
  v.type = integer ? Value::Type::integer : Value::Type::number;
  v.number = integer ? std::round(x) : x;
  v.integer = static_cast<std::int64_t>(std::llround(x));
  v.text = format_number(v.number);
  v.is_default = false;
  v.position = pos;
}

}  // namespace

constexpr std::size_t kMaxFrames = 2000;

std::optional<Timeline> read_timeline(const Value& doc, Diagnostics& d) {
  const Value* tv = doc.find("timeline");
  if (!tv || tv->type != Value::Type::mapping) return std::nullopt;
  const std::size_t errors_before = d.list().size();
  Timeline tl;
  tl.fps = number(*tv, "fps", 4);
  tl.name = text(*tv, "name", "whole");
  std::set<std::string> names{tl.name};
  const Value& phases = member(*tv, "phases");
  double start = 0;
  for (std::size_t i = 0; i < phases.items.size(); ++i) {
    const Value& p = phases.items[i];
    const std::string ptr = pointer_append("/timeline/phases", i);
    Phase ph{text(p, "name"), start, number(p, "duration")};
    if (!names.insert(ph.name).second)
      d.error(DiagnosticCode::duplicate_name, member(p, "name").position, pointer_append(ptr, "name"),
              "two animations are named '" + ph.name + "'", "each phase, and the whole timeline, names one glTF animation");
    const double frames = ph.duration * tl.fps;
    if (std::abs(frames - std::round(frames)) > 1e-6)
      d.error(DiagnosticCode::semantic, member(p, "duration").position, pointer_append(ptr, "duration"),
              "found a duration of " + format_number(ph.duration) + " s, which is " + format_number(frames) + " frames at " +
                  format_number(tl.fps) + " fps; expected a whole number of frames",
              "make the duration a multiple of " + format_number(1 / tl.fps) + " s, or change fps");
    start += ph.duration;
    tl.phases.push_back(ph);
  }
  if (tl.phases.empty()) return std::nullopt;  // the schema said so already
  const double end = tl.duration();
  if (tl.frame_count() > kMaxFrames)
    d.error(DiagnosticCode::limit, member(*tv, "fps").position, "/timeline/fps",
            "the timeline has " + std::to_string(tl.frame_count()) + " frames, more than " + std::to_string(kMaxFrames));

  Value scratch = doc;
  std::map<std::string, std::string> driven;  // target -> the track that drives it
  const Value& tracks = member(*tv, "tracks");
  for (std::size_t i = 0; i < tracks.items.size(); ++i) {
    const Value& tr = tracks.items[i];
    Track track;
    track.pointer = pointer_append("/timeline/tracks", i);
    track.target = text(tr, "pointer");
    const std::string interp = text(tr, "interpolation", "linear");
    track.interpolation = interp == "step" ? Interpolation::step : interp == "smooth" ? Interpolation::smooth : Interpolation::linear;
    const Value& pv = member(tr, "pointer");
    const Target target = resolve(scratch, track.target);
    bool ok = true;
    if (!target.value) {
      d.error(DiagnosticCode::unknown_name, pv.position, pointer_append(track.pointer, "pointer"),
              "the pointer '" + track.target + "' names no numeric parameter: " + target.error, target.hint);
      ok = false;
    } else if (auto [it, fresh] = driven.emplace(track.target, track.pointer); !fresh) {
      d.error(DiagnosticCode::duplicate_name, pv.position, pointer_append(track.pointer, "pointer"),
              "'" + track.target + "' is driven by " + it->second + " already", "give each parameter one track");
      ok = false;
    }
    track.integer = target.integer;
    if (ok && track.integer && track.interpolation != Interpolation::step)
      d.error(DiagnosticCode::semantic, member(tr, "interpolation").position, pointer_append(track.pointer, "interpolation"),
              "'" + track.target + "' is an integer parameter, found " + interp + " interpolation, expected step");
    const Value& keys = member(tr, "keys");
    for (std::size_t j = 0; j < keys.items.size(); ++j) {
      const Value& k = keys.items[j];
      Key key{number(k, "time"), number(k, "value"), member(k, "value").position, pointer_append(pointer_append(track.pointer, "keys"), j)};
      const Value& tvv = member(k, "time");
      if (!track.keys.empty() && key.time <= track.keys.back().time)
        d.error(DiagnosticCode::semantic, tvv.position, pointer_append(key.pointer, "time"),
                "found a key at " + format_number(key.time) + " s, not after the key before it at " +
                    format_number(track.keys.back().time) + " s; expected key times that rise",
                "keys overlap: sort them by time, one key per time");
      else if (key.time > end + 1e-9)
        d.error(DiagnosticCode::out_of_range, tvv.position, pointer_append(key.pointer, "time"),
                "found a key at " + format_number(key.time) + " s, expected a time within the timeline's " +
                    format_number(end) + " s");
      if (ok && track.integer && key.value != std::floor(key.value))
        d.error(DiagnosticCode::type_mismatch, key.position, pointer_append(key.pointer, "value"),
                "found " + format_number(key.value) + ", expected an integer for '" + track.target + "'");
      track.keys.push_back(key);
    }
    if (ok) {
      // Every frame's value in the parameter's range (the keys' own values first, whose
      // error is the clearest; between keys in range the interpolation cannot leave it).
      bool reported = false;
      for (const Key& key : track.keys)
        if (!reported && !in_range(target.range, key.value)) {
          d.error(DiagnosticCode::out_of_range, key.position, pointer_append(key.pointer, "value"),
                  "found " + format_number(key.value) + " for '" + track.target + "', expected " + range_text(target.range));
          reported = true;
        }
      for (std::size_t f = 0; !reported && f < std::min(tl.frame_count(), kMaxFrames); ++f) {
        const double t = tl.frame_time(f);
        const double x = track.at(t);
        if (in_range(target.range, x)) continue;
        const Key* near = &track.keys.front();
        for (const Key& key : track.keys)
          if (key.time <= t) near = &key;
        d.error(DiagnosticCode::out_of_range, near->position, pointer_append(near->pointer, "value"),
                "at frame " + std::to_string(f) + " (" + format_number(t) + " s) '" + track.target + "' is " +
                    format_number(x) + ", expected " + range_text(target.range));
        reported = true;
      }
    }
    const std::vector<std::string> segs = split_pointer(track.target);
    if (auto item = item_of(segs)) track.item = static_cast<int>(*item);
    track.rigid = rigid_pointer(segs);
    tl.tracks.push_back(std::move(track));
  }
  // An item moves rigidly only when all its tracks drive its translate or rotate.
  std::map<int, bool> all_rigid;
  for (const Track& t : tl.tracks)
    if (t.item >= 0) all_rigid[t.item] = all_rigid.count(t.item) ? all_rigid[t.item] && t.rigid : t.rigid;
  // An item in a contact presses its partner where it stands: moving it changes the
  // partner's tree, so it is lowered at every frame like any other.
  std::set<std::string> in_contact;
  for (const Value& c : member(doc, "contact").items)
    for (const Value& name : member(c, "between").items) in_contact.insert(name.text);
  const Value& scene = member(doc, "scene");
  for (auto& [item, rigid] : all_rigid)
    if (item < static_cast<int>(scene.items.size()) && in_contact.count(text(scene.items[std::size_t(item)], "name")))
      rigid = false;
  for (Track& t : tl.tracks) t.rigid = t.item >= 0 && all_rigid[t.item];

  for (std::size_t i = errors_before; i < d.list().size(); ++i)
    if (d.list()[i].severity == Severity::error) return std::nullopt;
  return tl;
}

Value frame_document(const Value& doc, const Timeline& timeline, double t, bool skip_rigid) {
  Value out = doc;
  std::erase_if(out.members, [](const Member& m) { return m.key == "timeline"; });
  for (const Track& track : timeline.tracks) {
    if (skip_rigid && track.rigid) continue;
    const Target target = resolve(out, track.target);
    if (!target.value) continue;  // read_timeline reported it
    const Key* near = &track.keys.front();
    for (const Key& key : track.keys)
      if (key.time <= t) near = &key;
    set_number(*target.value, track.at(t), track.integer, near->position);
  }
  return out;
}

std::optional<CompiledSpec> lower_frame(const Value& doc, const Timeline& timeline, double t, Diagnostics& diagnostics,
                                        bool skip_rigid) {
  Value frame = frame_document(doc, timeline, t, skip_rigid);
  Diagnostics local;
  std::optional<CompiledSpec> out;
  if (validate_against_schema(frame, local)) out = lower_spec(frame, local);
  for (Diagnostic dg : local.list()) {
    dg.message = "at " + format_number(t) + " s: " + dg.message;
    diagnostics.add(std::move(dg));
  }
  if (local.has_errors()) out.reset();
  return out;
}

std::optional<std::vector<CompiledSpec>> lower_frames(const Value& doc, const Timeline& timeline, unsigned threads,
                                                     Diagnostics& diagnostics) {
  const std::size_t n = timeline.frame_count();
  std::vector<std::optional<CompiledSpec>> specs(n);
  std::vector<Diagnostics> found(n);
  std::atomic<std::size_t> next{0}, first_failed{n};
  auto worker = [&] {
    for (std::size_t f = next++; f < n; f = next++) {
      if (f > first_failed) continue;  // a frame after one that failed is never reported
      specs[f] = lower_frame(doc, timeline, timeline.frame_time(f), found[f], true);
      if (!specs[f]) {
        std::size_t seen = first_failed;
        while (f < seen && !first_failed.compare_exchange_weak(seen, f)) {
        }
      }
    }
  };
  threads = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < std::min<std::size_t>(threads, n); ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  // The diagnostics in frame order, up to the first frame that fails: as one thread finds them.
  for (std::size_t f = 0; f < std::min(n, first_failed.load() + 1); ++f)
    for (const Diagnostic& d : found[f].list()) diagnostics.add(d);
  if (first_failed < n) return std::nullopt;
  std::vector<CompiledSpec> out;
  out.reserve(n);
  for (std::optional<CompiledSpec>& s : specs) out.push_back(std::move(*s));
  return out;
}

ItemTransform item_transform(const Value& doc, const Timeline& timeline, std::size_t item, double t) {
  ItemTransform out;
  const Value& scene = member(doc, "scene");
  if (item >= scene.items.size()) return out;
  const Value& tr = member(scene.items[item], "transform");
  out.translate = vector3(tr, "translate");
  out.rotate = vector3(tr, "rotate");
  const Value& scale = member(tr, "scale");
  if (scale.is_number()) out.scale = vec3(scale.number);
  else if (scale.type == Value::Type::sequence && scale.items.size() == 3)
    out.scale = {scale.items[0].number, scale.items[1].number, scale.items[2].number};
  for (const Track& track : timeline.tracks) {
    if (!track.rigid || track.item != static_cast<int>(item)) continue;
    const std::vector<std::string> segs = split_pointer(track.target);
    vec3& v = segs[3] == "translate" ? out.translate : out.rotate;
    v[std::stoi(segs[4])] = track.at(t);
  }
  return out;
}

}  // namespace reef::compiler
