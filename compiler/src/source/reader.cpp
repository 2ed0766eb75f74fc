#include "reef/compiler/source/reader.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/parser.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

namespace reef::compiler {

namespace {

Position position_of(const YAML::Mark& m) { return {m.line + 1, m.column + 1}; }

// yaml-cpp parses nested collections recursively: a deep document would overflow the
// stack before any check could run. This estimate of the nesting (exact for flow
// collections, at most two levels per indentation step for block ones) runs first.
struct DepthEstimate {
  int depth = 0;
  Position where;
};

DepthEstimate estimate_depth(std::string_view text) {
  DepthEstimate out;
  int flow = 0;
  std::vector<int> indents;
  int line = 1;
  std::size_t i = 0;
  while (i < text.size()) {
    // At a line start: measure indentation and compact "- " items.
    std::size_t j = i;
    while (j < text.size() && text[j] == ' ') ++j;
    const int indent = static_cast<int>(j - i);
    int dashes = 0;
    std::size_t k = j;
    while (k + 1 < text.size() && text[k] == '-' && (text[k + 1] == ' ' || text[k + 1] == '\n')) {
      ++dashes;
      k += 2;
      while (k < text.size() && text[k] == ' ') ++k;
    }
    const bool blank = j >= text.size() || text[j] == '\n' || text[j] == '#';
    if (!blank && flow == 0) {
      while (!indents.empty() && indents.back() > indent) indents.pop_back();
      if (indents.empty() || indents.back() < indent) indents.push_back(indent);
    }
    char quote = 0;
    for (; j < text.size() && text[j] != '\n'; ++j) {
      const char c = text[j];
      if (quote) {
        if (c == '\\' && quote == '"') ++j;
        else if (c == quote) quote = 0;
        continue;
      }
      if (c == '"' || c == '\'') quote = c;
      else if (c == '#' && (j == 0 || text[j - 1] == ' ')) {
        while (j < text.size() && text[j] != '\n') ++j;
        break;
      } else if (c == '[' || c == '{') ++flow;
      else if (c == ']' || c == '}') flow = std::max(0, flow - 1);
      const int depth = static_cast<int>(indents.size()) + dashes + flow;
      if (depth > out.depth) out = {depth, {line, static_cast<int>(j - i) + 1}};
    }
    i = j + 1;
    ++line;
  }
  return out;
}

const std::regex kInteger("[-+]?[0-9]+");
const std::regex kFloat("[-+]?(\\.[0-9]+|[0-9]+(\\.[0-9]*)?)([eE][-+]?[0-9]+)?");
const std::regex kNotFinite("[-+]?\\.(inf|Inf|INF)|\\.(nan|NaN|NAN)");
bool plain_matches(const std::string& s, const std::regex& pattern) { return std::regex_match(s, pattern); }

class Builder : public YAML::EventHandler {
 public:
  Builder(Diagnostics& d, const ReaderLimits& limits) : diag_(d), limits_(limits) {}

  std::optional<Value> result;

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    Value v;
    v.position = position_of(mark);
    finish(std::move(v), anchor);
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    auto it = anchors_.find(anchor);
    if (it == anchors_.end()) {
      diag_.error(DiagnosticCode::unknown_alias, position_of(mark), pointer(), "an alias refers to no anchor defined before it");
      failed_ = true;
      Value v;
      v.position = position_of(mark);
      finish(std::move(v), 0);
      return;
    }
    alias_nodes_ += count_nodes(it->second);
    if (alias_nodes_ > limits_.max_alias_nodes) {
      if (!alias_reported_)
        diag_.error(DiagnosticCode::alias_limit, position_of(mark), pointer(),
                    "aliases expand to more than " + std::to_string(limits_.max_alias_nodes) + " values",
                    "write the values out, or use fewer nested aliases");
      alias_reported_ = true;
      failed_ = true;
      Value v;
      v.position = position_of(mark);
      finish(std::move(v), 0);
      return;
    }
    Value copy = it->second;
    copy.position = position_of(mark);
    finish(std::move(copy), 0);
  }

  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor, const std::string& text) override {
    Value v;
    v.position = position_of(mark);
    v.text = text;
    if (tag == "!" || tag == "tag:yaml.org,2002:str") {
      v.type = Value::Type::string;
    } else if (tag == "?" || tag.empty()) {
      resolve_plain(v);
    } else if (tag == "tag:yaml.org,2002:int" || tag == "tag:yaml.org,2002:float" || tag == "tag:yaml.org,2002:bool" ||
               tag == "tag:yaml.org,2002:null") {
      resolve_plain(v);
    } else {
      diag_.error(DiagnosticCode::unsupported_tag, v.position, pointer(), "the YAML tag '" + tag + "' is not supported",
                  "remove the tag; Reef reads plain YAML values");
      v.type = Value::Type::string;
    }
    finish(std::move(v), anchor);
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(Value::Type::sequence, mark, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(Value::Type::mapping, mark, anchor);
  }
  void OnMapEnd() override { close(); }

  bool failed() const { return failed_; }

 private:
  struct Frame {
    Value value;
    YAML::anchor_t anchor = 0;
    bool have_key = false;
    std::string key;
    Position key_position;
  };

  static std::size_t count_nodes(const Value& v) {
    std::size_t n = 1;
    for (const Value& i : v.items) n += count_nodes(i);
    for (const Member& m : v.members) n += count_nodes(m.value);
    return n;
  }

  std::string pointer() const {
    std::string p;
    for (const Frame& f : stack_) {
      if (f.value.type == Value::Type::sequence) p = pointer_append(p, f.value.items.size());
      else if (f.have_key) p = pointer_append(p, f.key);
    }
    return p;
  }

  void resolve_plain(Value& v) {
    const std::string& s = v.text;
    if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") {
      v.type = Value::Type::null;
    } else if (s == "true" || s == "True" || s == "TRUE" || s == "false" || s == "False" || s == "FALSE") {
      v.type = Value::Type::boolean;
      v.boolean = s[0] == 't' || s[0] == 'T';
    } else if (plain_matches(s, kInteger)) {
      std::int64_t i = 0;
      const char* begin = s.data() + (s[0] == '+' ? 1 : 0);
      const auto [ptr, ec] = std::from_chars(begin, s.data() + s.size(), i);
      if (ec == std::errc() && ptr == s.data() + s.size()) {
        v.type = Value::Type::integer;
        v.integer = i;
        v.number = static_cast<double>(i);
      } else {
        v.type = Value::Type::number;
        v.number = std::strtod(s.c_str(), nullptr);
      }
    } else if (plain_matches(s, kFloat)) {
      v.type = Value::Type::number;
      v.number = std::strtod(s.c_str(), nullptr);
      if (!std::isfinite(v.number)) {
        diag_.error(DiagnosticCode::not_finite, v.position, pointer(), "the number " + s + " is too large to represent",
                    "use a finite number");
        v.number = 0.0;
      }
    } else if (plain_matches(s, kNotFinite)) {
      v.type = Value::Type::number;
      diag_.error(DiagnosticCode::not_finite, v.position, pointer(), "found " + s + " where a finite number is expected",
                  "NaN and infinities have no meaning in a model");
    } else {
      v.type = Value::Type::string;
    }
  }

  void open(Value::Type type, const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (static_cast<int>(stack_.size()) >= limits_.max_depth) {
      if (!depth_reported_)
        diag_.error(DiagnosticCode::too_deep, position_of(mark), pointer(),
                    "nesting deeper than " + std::to_string(limits_.max_depth) + " levels");
      depth_reported_ = true;
      failed_ = true;
    }
    Frame f;
    f.value.type = type;
    f.value.position = position_of(mark);
    f.anchor = anchor;
    stack_.push_back(std::move(f));
  }

  void close() {
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    finish(std::move(f.value), f.anchor);
  }

  void finish(Value v, YAML::anchor_t anchor) {
    if (anchor != 0) anchors_[anchor] = v;
    if (stack_.empty()) {
      result = std::move(v);
      return;
    }
    Frame& top = stack_.back();
    if (top.value.type == Value::Type::sequence) {
      top.value.items.push_back(std::move(v));
      return;
    }
    if (!top.have_key) {
      if (v.type == Value::Type::sequence || v.type == Value::Type::mapping) {
        diag_.error(DiagnosticCode::type_mismatch, v.position, pointer(), "a mapping key must be a string, found " +
                                                                              std::string(type_name(v.type)));
        failed_ = true;
      }
      top.have_key = true;
      top.key = v.text;
      top.key_position = v.position;
      return;
    }
    top.have_key = false;
    if (top.value.find(top.key) != nullptr) {
      diag_.error(DiagnosticCode::duplicate_key, top.key_position, pointer_append(pointer(), top.key),
                  "the key '" + top.key + "' appears twice in this mapping", "keep one of them");
      return;
    }
    top.value.members.push_back({top.key, top.key_position, std::move(v)});
  }

  Diagnostics& diag_;
  ReaderLimits limits_;
  std::vector<Frame> stack_;
  std::map<YAML::anchor_t, Value> anchors_;
  std::size_t alias_nodes_ = 0;
  bool alias_reported_ = false;
  bool depth_reported_ = false;
  bool failed_ = false;
};

}  // namespace

std::optional<Value> read_document(std::string_view text, const std::string& file, Diagnostics& diagnostics,
                                   const ReaderLimits& limits) {
  Diagnostics local;
  std::optional<Value> out;
  if (text.size() > limits.max_bytes) {
    local.error(DiagnosticCode::file_too_large, {}, "",
                "the file has " + std::to_string(text.size()) + " bytes, over the limit of " + std::to_string(limits.max_bytes));
  } else if (const DepthEstimate depth = estimate_depth(text); depth.depth > limits.max_depth) {
    local.error(DiagnosticCode::too_deep, depth.where, "",
                "nesting deeper than " + std::to_string(limits.max_depth) + " levels");
  } else {
    Builder builder(local, limits);
    try {
      std::istringstream in{std::string(text)};
      YAML::Parser parser(in);
      if (!parser.HandleNextDocument(builder)) {
        local.error(DiagnosticCode::empty_document, {1, 1}, "", "the file holds no document",
                    "a spec starts with 'version: 1'");
      } else {
        Builder rest(local, limits);
        if (parser.HandleNextDocument(rest))
          local.error(DiagnosticCode::syntax_error, {}, "", "the file holds more than one YAML document",
                      "a spec is one document: remove the '---' separators");
        if (!builder.failed()) out = std::move(builder.result);
      }
    } catch (const YAML::Exception& e) {
      local.error(DiagnosticCode::syntax_error, position_of(e.mark), "", e.msg);
      out.reset();
    }
  }
  local.set_file(file);
  for (const Diagnostic& d : local.list()) diagnostics.add(d);
  if (local.has_errors() && out) {
    // Scalar errors (NaN, tags) leave a usable document; structural ones do not.
    return out;
  }
  return out;
}

std::optional<Value> read_file(const std::string& path, Diagnostics& diagnostics, const ReaderLimits& limits) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    Diagnostics local;
    local.error(DiagnosticCode::io_error, {}, "", "cannot open the file");
    local.set_file(path);
    for (const Diagnostic& d : local.list()) diagnostics.add(d);
    return std::nullopt;
  }
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::size_t>(in.tellg());
  if (size > limits.max_bytes) {
    Diagnostics local;
    local.error(DiagnosticCode::file_too_large, {}, "",
                "the file has " + std::to_string(size) + " bytes, over the limit of " + std::to_string(limits.max_bytes));
    local.set_file(path);
    for (const Diagnostic& d : local.list()) diagnostics.add(d);
    return std::nullopt;
  }
  in.seekg(0);
  std::string text(size, '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  return read_document(text, path, diagnostics, limits);
}

}  // namespace reef::compiler
