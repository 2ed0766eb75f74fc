#pragma once
// A spec parameter declared once, bound to the struct member that holds it: the one
// declaration gives the reading (from the schema-filled spec), the schema fragment and so
// the reference. A creature's, a pattern's or the top level's typed settings are a table of
// these; no other code names a parameter's key.
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <typeindex>
#include <utility>
#include <vector>

#include "reef/attr/colour.hpp"
#include "reef/compiler/lower/access.hpp"
#include "reef/compiler/schema/vocabulary.hpp"
#include "reef/compiler/source/document.hpp"

namespace reef::compiler {

// Where each parameter of a typed spec was written, by the member's place in the struct
// (an offset, so it survives a copy): a check reports at a member without naming its key.
class Origins {
 public:
  struct Written {
    const Value* value;
    std::string pointer;
  };
  template <class S, class T>
  const Written& of(const S& spec, const T& member) const {
    return at(offset(spec, member), typeid(T));
  }
  template <class T>
  void record(const void* spec, const T& member, const Value& v, std::string pointer) {
    entries_.push_back({offset(spec, member), typeid(T), {&v, std::move(pointer)}});
  }

 private:
  struct Entry {
    std::ptrdiff_t offset;
    std::type_index type;  // a group and its first member share an offset
    Written written;
  };
  template <class S, class T>
  static std::ptrdiff_t offset(const S& spec, const T& member) {
    return offset(static_cast<const void*>(&spec), member);
  }
  template <class T>
  static std::ptrdiff_t offset(const void* spec, const T& member) {
    return reinterpret_cast<const char*>(&member) - static_cast<const char*>(spec);
  }
  const Written& at(std::ptrdiff_t offset, std::type_index type) const {
    for (const Entry& e : entries_)
      if (e.offset == offset && e.type == type) return e.written;
    throw std::logic_error("a check reported at a member that no parameter declares");
  }
  std::vector<Entry> entries_;
};

// The reading of one typed spec: `root` is the struct the origins are measured from.
struct Reading {
  const void* root;
  Origins& origins;
};

// One parameter of the struct S (or of a group within it): its key, its schema fragment
// and how its value (present: the validator filled its default) lands in S.
template <class S>
struct SpecParam {
  std::string_view key;
  schema::Json schema;
  std::function<void(S& out, const Value& v, const std::string& ptr, Reading& r)> read;
  bool optional = false;  // no default: a spec that leaves it out leaves the member as it is
  bool required = false;  // no default, and a spec must give it (the schema's required list)
};

// A parameter without a default (its member an std::optional, or left at its own value).
template <class S>
SpecParam<S> optional(SpecParam<S> p) {
  p.optional = true;
  return p;
}

// A parameter without a default that every spec must give.
template <class S>
SpecParam<S> required(SpecParam<S> p) {
  p.required = true;
  return p;
}

// A parameter (or a group) with the paper's section that it models, "5.1, The Tentacles
// (figure 7)": an annotation of its schema fragment ("x-paper"), which editors show over
// the key (reefc lsp's hover); a key inside a group takes the group's unless it has its own.
template <class S>
SpecParam<S> paper(std::string_view section, SpecParam<S> p) {
  p.schema["x-paper"] = std::string(section);
  return p;
}

template <class S>
using SpecParams = std::vector<SpecParam<S>>;

// The keys a spec must give, in declaration order.
template <class S>
std::vector<std::string> required_of(const SpecParams<S>& params) {
  std::vector<std::string> out;
  for (const auto& p : params)
    if (p.required) out.emplace_back(p.key);
  return out;
}

// The parameters' schema properties, in declaration order; a key declared twice is a bug.
template <class S>
schema::Json properties_of(const SpecParams<S>& params) {
  schema::Json out = schema::Json::object();
  for (const auto& p : params) {
    if (out.contains(p.key)) throw std::logic_error("parameter '" + std::string(p.key) + "' is declared twice");
    out[std::string(p.key)] = p.schema;
  }
  return out;
}

// Reads every parameter of `v` (the object at `ptr`) into `out`.
template <class S>
void read_params(const SpecParams<S>& params, S& out, const Value& v, const std::string& ptr, Reading& r) {
  for (const auto& p : params) {
    if (p.optional && !has(v, p.key)) continue;
    p.read(out, filled(v, p.key), pointer_append(ptr, p.key), r);
  }
}

// A member read by `convert(value, pointer)`, with a schema fragment of its own.
template <class S, class T, class F>
SpecParam<S> bound(T S::*m, std::string_view key, schema::Json schema, F convert) {
  return {key, std::move(schema), [m, convert](S& out, const Value& v, const std::string& ptr, Reading& r) {
            out.*m = convert(v, ptr);
            r.origins.record(r.root, out.*m, v, ptr);
          }};
}

// A number (double, an optional one, or an integer member from the schema's integer).
template <class S, class T>
SpecParam<S> number(T S::*m, std::string_view key, const std::string& desc, const schema::NumberLimits& limits) {
  // .number, not .integer: the schema's integers include 6.0, whose .integer is 0.
  return bound(m, key, schema::num(desc, limits),
               [](const Value& v, const std::string&) { return static_cast<T>(v.number); });
}

template <class S>
SpecParam<S> flag(bool S::*m, std::string_view key, const std::string& desc, bool def) {
  return bound(m, key, schema::boolean(desc, def), [](const Value& v, const std::string&) { return v.boolean; });
}

// A name as glTF and the tree dump write it.
template <class S>
SpecParam<S> name(std::string S::*m, std::string_view key, const std::string& desc) {
  return bound(m, key, schema::name(desc), [](const Value& v, const std::string&) { return v.text; });
}

template <class S, class T>
SpecParam<S> seed(T S::*m, std::string_view key, const std::string& desc, const schema::Json& def) {
  return bound(m, key, schema::seed(desc, def),
               [](const Value& v, const std::string&) { return static_cast<T>(v.number); });
}

inline Colour colour_value(const Value& v, const std::string& ptr) {
  const auto c = colour_from_hex(v.text);
  if (!c) throw std::logic_error("'" + ptr + "' is not a colour");
  return *c;
}

template <class S, class T>
SpecParam<S> colour(T S::*m, std::string_view key, const std::string& desc, const schema::Json& def) {
  return bound(m, key, schema::colour(desc, def), colour_value);
}

// One of a few names, each standing for a value of the member's type.
template <class S, class T>
SpecParam<S> choice(T S::*m, std::string_view key, const std::string& desc,
                    std::vector<std::pair<std::string, T>> names, const std::string& def) {
  std::vector<std::string> words;
  for (const auto& n : names) words.push_back(n.first);
  return bound(m, key, schema::enumeration(desc, words, def), [names](const Value& v, const std::string& ptr) {
    for (const auto& [word, value] : names)
      if (word == v.text) return value;
    throw std::logic_error("'" + ptr + "' is not one of its names");
  });
}

// A nested object of parameters, read into the member that groups them.
template <class S, class T>
SpecParam<S> group(T S::*m, std::string_view key, const std::string& desc, SpecParams<T> params) {
  schema::Json props = properties_of(params);
  return {key, schema::obj(desc, props),
          [m, params = std::move(params)](S& out, const Value& v, const std::string& ptr, Reading& r) {
            read_params(params, out.*m, v, ptr, r);
            r.origins.record(r.root, out.*m, v, ptr);
          }};
}

// Reads a whole typed spec, recording where each parameter was written into `origins`.
template <class S>
void read_spec_params(const SpecParams<S>& params, S& out, Origins& origins, const Value& v, const std::string& ptr) {
  Reading r{&out, origins};
  read_params(params, out, v, ptr, r);
}

}  // namespace reef::compiler
