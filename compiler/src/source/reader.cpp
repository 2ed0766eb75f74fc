#include "reef/compiler/source/reader.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/parser.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cctype>
#include <cmath>
#include <cstring>
#include <map>
#include <regex>
#include <sstream>

namespace reef::compiler {

namespace {

Position position_of(const YAML::Mark& m) { return {m.line + 1, m.column + 1}; }

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }
bool is_flow_indicator(char c) { return c == ',' || c == '[' || c == ']' || c == '{' || c == '}'; }

// The source text by lines: what lies at a position, and positions kept inside the file.
class SourceText {
 public:
  explicit SourceText(std::string_view text) : text_(text) {
    starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n' && i + 1 < text.size()) starts_.push_back(i + 1);
  }

  std::string_view text() const { return text_; }
  int lines() const { return text_.empty() ? 0 : static_cast<int>(starts_.size()); }

  // Line n (1-based), without its line break.
  std::string_view line(int n) const {
    if (n < 1 || n > lines()) return {};
    const std::size_t begin = starts_[static_cast<std::size_t>(n - 1)];
    std::size_t end = text_.find('\n', begin);
    if (end == std::string_view::npos) end = text_.size();
    if (end > begin && text_[end - 1] == '\r') --end;
    return text_.substr(begin, end - begin);
  }

  std::size_t offset(Position p) const {
    if (p.line < 1) return 0;
    if (p.line > lines()) return text_.size();
    const std::size_t at = starts_[static_cast<std::size_t>(p.line - 1)] + static_cast<std::size_t>(std::max(0, p.column - 1));
    return std::min(at, text_.size());
  }

  // The line and byte column of byte `at`.
  Position position_at(std::size_t at) const {
    if (lines() == 0) return {1, 1};
    at = std::min(at, text_.size());
    const auto it = std::upper_bound(starts_.begin(), starts_.end(), at);
    const std::size_t index = static_cast<std::size_t>(it - starts_.begin());
    return {static_cast<int>(index), static_cast<int>(at - starts_[index - 1]) + 1};
  }

  // Never past the last line: the end of the file is the end of its last line.
  Position clamp(Position p) const {
    if (p.line <= 0) return p;
    if (lines() == 0) return {1, 1};
    if (p.line > lines()) return {lines(), static_cast<int>(line(lines()).size()) + 1};
    return p;
  }

  // Only blanks and comments from `at` to the end.
  bool blank_from(std::size_t at) const {
    for (std::size_t i = at; i < text_.size(); ++i) {
      const char c = text_[i];
      if (c == '#') {
        while (i < text_.size() && text_[i] != '\n') ++i;
      } else if (!is_blank(c) && c != '\n') {
        return false;
      }
    }
    return true;
  }

  // What a message says was found at p: the token there, quoted, or the end of the line or file.
  std::string found_at(Position p) const {
    const std::size_t at = offset(p);
    if (at >= text_.size() || blank_from(at)) return "the end of the file";
    const char c = text_[at];
    if (c == '\n' || c == '\r') return "the end of the line";
    if (c == '\t') return "a tab";
    std::size_t end = at + 1;
    if (c == '"' || c == '\'') {
      while (end < text_.size() && text_[end] != '\n' && text_[end] != c) end += text_[end] == '\\' && c == '"' ? 2 : 1;
      end = std::min(end + 1, text_.size());
    } else if (!is_flow_indicator(c) && c != ':' && c != '#') {
      while (end < text_.size() && !is_blank(text_[end]) && text_[end] != '\n' && !is_flow_indicator(text_[end]) &&
             !(text_[end] == ':' && (end + 1 >= text_.size() || is_blank(text_[end + 1]) || text_[end + 1] == '\n')))
        ++end;
    }
    std::string token(text_.substr(at, end - at));
    if (token.size() > 40) {
      std::size_t cut = 37;
      while (cut > 0 && (static_cast<unsigned char>(token[cut]) & 0xc0) == 0x80) --cut;  // whole UTF-8 characters
      token = token.substr(0, cut) + "...";
    }
    if (token.find('\n') != std::string::npos) token = token.substr(0, token.find('\n'));
    return "'" + token + "'";
  }

  // Just after the last character before p that is neither blank nor comment: where a
  // value left empty would have been written (after its ':' or '-').
  Position after_previous(Position p) const {
    if (lines() == 0) return {1, 1};
    p = clamp(p);
    std::size_t limit = static_cast<std::size_t>(std::max(0, p.column - 1));
    for (int n = p.line; n >= 1; --n) {
      std::string_view s = line(n);
      s = s.substr(0, std::min(limit, s.size()));
      s = without_comment(s);
      while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
      if (!s.empty()) return {n, static_cast<int>(s.size()) + 1};
      limit = std::string_view::npos;
    }
    return {1, 1};
  }

  // The first '&name' (an anchor, followed by a blank or the end of the token) at or after p.
  std::optional<Position> find_anchor(std::string_view name, Position from) const {
    const std::string needle = "&" + std::string(name);
    for (std::size_t at = text_.find(needle, offset(from)); at != std::string_view::npos; at = text_.find(needle, at + 1)) {
      const std::size_t end = at + needle.size();
      const bool whole = end >= text_.size() || is_blank(text_[end]) || text_[end] == '\n' || is_flow_indicator(text_[end]);
      const bool starts = at == 0 || is_blank(text_[at - 1]) || text_[at - 1] == '\n' || is_flow_indicator(text_[at - 1]) ||
                          text_[at - 1] == ':' || text_[at - 1] == '-';
      if (whole && starts) {
        const auto line_it = std::upper_bound(starts_.begin(), starts_.end(), at);
        const std::size_t line_index = static_cast<std::size_t>(line_it - starts_.begin());
        return Position{static_cast<int>(line_index), static_cast<int>(at - starts_[line_index - 1]) + 1};
      }
    }
    return std::nullopt;
  }

  // The names of the anchors ('&name') written anywhere in the file, comments aside.
  std::vector<std::string> anchor_names() const {
    std::vector<std::string> out;
    for (int n = 1; n <= lines(); ++n) {
      const std::string_view s = without_comment(line(n));
      for (std::size_t j = 0; j < s.size(); ++j) {
        if (s[j] != '&' || (j > 0 && std::strchr(" \t[{,:-", s[j - 1]) == nullptr)) continue;
        std::size_t end = j + 1;
        while (end < s.size() && !is_blank(s[end]) && !is_flow_indicator(s[end])) ++end;
        if (end > j + 1) out.emplace_back(s.substr(j + 1, end - j - 1));
      }
    }
    return out;
  }

  // The name of the alias ('*name') at p.
  std::string alias_name_at(Position p) const {
    std::size_t at = offset(p);
    while (at < text_.size() && text_[at] != '*' && text_[at] != '\n') ++at;
    if (at >= text_.size() || text_[at] != '*') return {};
    std::size_t end = ++at;
    while (end < text_.size() && !is_blank(text_[end]) && text_[end] != '\n' && !is_flow_indicator(text_[end])) ++end;
    return std::string(text_.substr(at, end - at));
  }

 private:
  static std::string_view without_comment(std::string_view s) {
    char quote = 0;
    for (std::size_t j = 0; j < s.size(); ++j) {
      const char c = s[j];
      if (quote) {
        if (c == '\\' && quote == '"') ++j;
        else if (c == quote) quote = 0;
      } else if ((c == '"' || c == '\'') && (j == 0 || std::strchr(" \t[{,:", s[j - 1]) != nullptr)) {
        quote = c;
      } else if (c == '#' && (j == 0 || is_blank(s[j - 1]))) {
        return s.substr(0, j);
      }
    }
    return s;
  }

  std::string_view text_;
  std::vector<std::size_t> starts_;
};

// yaml-cpp parses nested collections recursively: a deep document would overflow the
// stack before any check could run. This estimate of the nesting (exact for flow
// collections, at most two levels per indentation step for block ones) runs first. It
// also keeps the '[' and '{' still open at the end of the file, for the syntax error that
// follows: yaml-cpp reports those at the end of the file, not where they were opened.
struct Opener {
  char bracket = '[';
  Position where;
};

struct PreScan {
  int depth = 0;
  Position where;
  std::vector<Opener> unclosed;
};

PreScan pre_scan(std::string_view text) {
  PreScan out;
  std::vector<Opener> open;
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
    if (!blank && open.empty()) {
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
      // A quote or a bracket is structure only where a token starts (or anywhere inside
      // a flow collection for brackets): 'it's' and 'a[1' are plain scalars.
      const bool token_start = j == i || std::strchr(" \t[{,:-?", text[j - 1]) != nullptr;
      if ((c == '"' || c == '\'') && token_start) quote = c;
      else if (c == '#' && (j == i || is_blank(text[j - 1]))) {
        while (j < text.size() && text[j] != '\n') ++j;
        break;
      } else if ((c == '[' || c == '{') && (token_start || !open.empty()))
        open.push_back({c, {line, static_cast<int>(j - i) + 1}});
      else if ((c == ']' || c == '}') && !open.empty())
        open.pop_back();
      const int depth = static_cast<int>(indents.size()) + dashes + static_cast<int>(open.size());
      if (depth > out.depth) {
        out.depth = depth;
        out.where = {line, static_cast<int>(j - i) + 1};
      }
    }
    i = j + 1;
    ++line;
  }
  out.unclosed = std::move(open);
  return out;
}

// The forms of a plain scalar, matched by hand: libstdc++'s std::regex recurses once per
// character, so a long scalar (a number of 60 000 digits) overflowed the stack.
enum class PlainForm : std::uint8_t { integer, hex_integer, octal_integer, floating, not_finite };
constexpr PlainForm kInteger = PlainForm::integer;              // [-+]?[0-9]+
constexpr PlainForm kHexInteger = PlainForm::hex_integer;       // 0x[0-9a-fA-F]+
constexpr PlainForm kOctalInteger = PlainForm::octal_integer;   // 0o[0-7]+
constexpr PlainForm kFloat = PlainForm::floating;               // [-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?
constexpr PlainForm kNotFinite = PlainForm::not_finite;         // [-+]?\.(inf|Inf|INF)|\.(nan|NaN|NAN)

bool plain_matches(const std::string& s, PlainForm form) {
  const auto is_digit = [](char c) { return c >= '0' && c <= '9'; };
  const auto is_hex = [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); };
  // The end of a run of characters that `accept` takes, from i.
  const auto run = [&s](std::size_t i, auto accept) {
    while (i < s.size() && accept(s[i])) ++i;
    return i;
  };
  const std::size_t signed_start = !s.empty() && (s[0] == '-' || s[0] == '+') ? 1 : 0;
  switch (form) {
    case PlainForm::integer: {
      const std::size_t end = run(signed_start, is_digit);
      return end > signed_start && end == s.size();
    }
    case PlainForm::hex_integer:
    case PlainForm::octal_integer: {
      const bool hex = form == PlainForm::hex_integer;
      if (s.size() < 3 || s[0] != '0' || s[1] != (hex ? 'x' : 'o')) return false;
      return hex ? run(2, is_hex) == s.size() : run(2, [](char c) { return c >= '0' && c <= '7'; }) == s.size();
    }
    case PlainForm::floating: {
      std::size_t i = run(signed_start, is_digit);
      if (i > signed_start) {
        if (i < s.size() && s[i] == '.') i = run(i + 1, is_digit);
      } else {
        if (i >= s.size() || s[i] != '.') return false;
        const std::size_t end = run(i + 1, is_digit);
        if (end == i + 1) return false;
        i = end;
      }
      if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        std::size_t j = i + 1;
        if (j < s.size() && (s[j] == '-' || s[j] == '+')) ++j;
        const std::size_t end = run(j, is_digit);
        if (end == j) return false;
        i = end;
      }
      return i == s.size();
    }
    case PlainForm::not_finite: {
      const std::string_view rest = std::string_view(s).substr(signed_start);
      return rest == ".inf" || rest == ".Inf" || rest == ".INF" || s == ".nan" || s == ".NaN" || s == ".NAN";
    }
  }
  return false;
}

// An unsigned integer in base 16 or 8 (YAML 1.2 core schema: 0x1f, 0o17).
void set_radix_integer(Value& v, std::string_view digits, int base) {
  std::int64_t i = 0;
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), i, base);
  if (ec == std::errc() && ptr == digits.data() + digits.size()) {
    v.type = Value::Type::integer;
    v.integer = i;
    v.number = static_cast<double>(i);
    return;
  }
  double x = 0.0;  // beyond 64 bits: a (large) number
  for (char c : digits) x = x * base + (c <= '9' ? c - '0' : (c | 0x20) - 'a' + 10);
  v.type = Value::Type::number;
  v.number = x;
}

class Builder : public YAML::EventHandler {
 public:
  Builder(Diagnostics& d, const ReaderLimits& limits, const SourceText& source)
      : diag_(d), limits_(limits), source_(source) {}

  std::optional<Value> result;

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    // yaml-cpp marks an empty value with the next token, which may be lines later or past
    // the end of the file. A mapping value takes its key's position; anything else the
    // place just after the indicator ('-', '[', ',') that introduced it.
    Value v;
    if (!stack_.empty() && stack_.back().value.type == Value::Type::mapping && stack_.back().have_key)
      v.position = stack_.back().key_position;
    else
      v.position = source_.after_previous(position_of(mark));
    finish(std::move(v), anchor);
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    auto it = anchors_.find(anchor);
    if (it == anchors_.end()) {
      const std::string name = source_.alias_name_at(position_of(mark));
      diag_.error(DiagnosticCode::unknown_alias, position_of(mark), pointer(),
                  "the alias '*" + name + "' refers to no anchor: an anchor '&" + name + "' must come before it");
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
    if (tag == "?" && text == "<<" && !stack_.empty() && stack_.back().value.type == Value::Type::mapping &&
        !stack_.back().have_key) {
      // A YAML 1.1 merge key: YAML 1.2 reads it as the plain key '<<', which would only
      // surface later as keys missing from the mapping.
      diag_.error(DiagnosticCode::unknown_key, v.position, pointer_append(pointer(), "<<"),
                  "YAML merge keys (<<) are not supported; write the keys out",
                  "Reef reads YAML 1.2, which has no merge keys: copy the keys of the anchored mapping here")
          .token = true;
      stack_.back().skip_value = true;
    }
    if (tag == "!" || tag == "tag:yaml.org,2002:str") {
      v.type = Value::Type::string;
    } else if (tag == "?" || tag.empty()) {
      resolve_plain(v);
    } else if (tag == "tag:yaml.org,2002:int" || tag == "tag:yaml.org,2002:float" || tag == "tag:yaml.org,2002:bool" ||
               tag == "tag:yaml.org,2002:null") {
      resolve_plain(v);
    } else {
      diag_.error(DiagnosticCode::unsupported_tag, v.position, pointer(), "the YAML tag '" + tag + "' is not supported",
                  "remove the tag; Reef reads plain YAML values")
          .token = true;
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

  // Where the parser was: the pointer of the value being read. Between the items of a
  // list that is the list itself (the next index may never exist).
  std::string current_pointer() const {
    std::string p;
    for (std::size_t i = 0; i < stack_.size(); ++i) {
      const Frame& f = stack_[i];
      if (f.value.type == Value::Type::sequence && i + 1 < stack_.size()) p = pointer_append(p, f.value.items.size());
      else if (f.value.type == Value::Type::mapping && f.have_key) p = pointer_append(p, f.key);
    }
    return p;
  }

  // The pointer of the value the parser is reading, a list item included.
  std::string value_pointer() const { return pointer(); }

  // The pointer of the still open collection that starts at p, or the current pointer.
  std::string pointer_of_open(Position p) const {
    std::string ptr;
    for (const Frame& f : stack_) {
      if (f.value.position.line == p.line && f.value.position.column == p.column) return ptr;
      if (f.value.type == Value::Type::sequence) ptr = pointer_append(ptr, f.value.items.size());
      else if (f.have_key) ptr = pointer_append(ptr, f.key);
    }
    return ptr;
  }

 private:
  struct Frame {
    Value value;
    YAML::anchor_t anchor = 0;
    bool have_key = false;
    bool skip_value = false;  // the value of a refused key ('<<') is dropped
    std::string key;
    Position key_position;
  };

  // The values an alias expands into. A long string, key or scalar, counts as one value
  // per 64 bytes: a 20 kB key aliased 10 000 times took 1.2 GB and 40 s to read and check.
  static std::size_t count_nodes(const Value& v) {
    std::size_t n = 1 + v.text.size() / 64;
    for (const Value& i : v.items) n += count_nodes(i);
    for (const Member& m : v.members) n += m.key.size() / 64 + count_nodes(m.value);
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
    } else if (plain_matches(s, kHexInteger)) {
      set_radix_integer(v, std::string_view(s).substr(2), 16);
    } else if (plain_matches(s, kOctalInteger)) {
      set_radix_integer(v, std::string_view(s).substr(2), 8);
    } else if (plain_matches(s, kFloat)) {
      v.type = Value::Type::number;
      v.number = std::strtod(s.c_str(), nullptr);
    } else if (plain_matches(s, kNotFinite)) {
      v.type = Value::Type::number;
      diag_.error(DiagnosticCode::not_finite, v.position, pointer(), "found " + s + " where a finite number is expected",
                  "NaN and infinities have no meaning in a model")
          .token = true;
    } else {
      v.type = Value::Type::string;
    }
    // Too many digits for a double (1e999, or an integer of 400 digits) reads as infinity.
    if (v.is_number() && !std::isfinite(v.number)) {
      const std::string shown = s.size() > 40 ? s.substr(0, 37) + "..." : s;
      diag_.error(DiagnosticCode::not_finite, v.position, pointer(), "the number " + shown + " is too large to represent",
                  "use a finite number")
          .token = true;
      v.number = 0.0;
    }
  }

  void open(Value::Type type, const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (static_cast<int>(stack_.size()) >= limits_.max_depth) {
      if (!depth_reported_)
        diag_.error(DiagnosticCode::too_deep, position_of(mark), pointer(),
                    "found values nested deeper than " + std::to_string(limits_.max_depth) + " levels, expected at most " +
                        std::to_string(limits_.max_depth));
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
        diag_.error(DiagnosticCode::type_mismatch, v.position, pointer(),
                    std::string("found ") + (v.type == Value::Type::sequence ? "an array" : "an object") +
                        " as a mapping key, expected a string");
        failed_ = true;
      }
      top.have_key = true;
      top.key = v.text;
      top.key_position = v.position;
      return;
    }
    top.have_key = false;
    if (top.skip_value) {
      top.skip_value = false;
      return;
    }
    if (top.value.find(top.key) != nullptr) {
      diag_.error(DiagnosticCode::duplicate_key, top.key_position, pointer_append(pointer(), top.key),
                  "the key '" + top.key + "' appears twice in this mapping", "keep one of them")
          .token = true;
      return;
    }
    top.value.members.push_back({top.key, top.key_position, std::move(v)});
  }

  Diagnostics& diag_;
  ReaderLimits limits_;
  const SourceText& source_;
  std::vector<Frame> stack_;
  std::map<YAML::anchor_t, Value> anchors_;
  std::size_t alias_nodes_ = 0;
  bool alias_reported_ = false;
  bool depth_reported_ = false;
  bool failed_ = false;
};

// Reads nothing: notes where the next document starts, to report a second one.
class DocumentStart : public YAML::EventHandler {
 public:
  std::optional<Position> start;
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (!start) start = position_of(mark);
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// A yaml-cpp exception, in Reef's words: what was found, what was expected, with
// yaml-cpp's own text kept in parentheses.
struct Explained {
  DiagnosticCode code = DiagnosticCode::syntax_error;
  Position position;
  std::string pointer;
  std::string message;
  std::string hint;
};

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

Explained explain(const YAML::Exception& e, const SourceText& source, const PreScan& scan, const Builder* builder) {
  namespace M = YAML::ErrorMsg;
  Explained x;
  x.position = e.mark.is_null() ? Position{} : position_of(e.mark);
  x.pointer = builder ? builder->current_pointer() : "";
  const std::string& msg = e.msg;
  const std::string found = x.position.line > 0 ? source.found_at(x.position) : "text";
  auto say = [&](const std::string& message, const std::string& hint = {}) {
    x.message = message + " (" + msg + ")";
    x.hint = hint;
  };

  // A tab in the indentation of the line yaml-cpp stopped at is the likely cause,
  // whatever yaml-cpp calls it (it reads some such lines as text, then trips on the ':').
  int tab = 0;
  if (x.position.line > 0) {
    const std::string_view line = source.line(x.position.line);
    for (std::size_t i = 0; i < line.size() && is_blank(line[i]) && tab == 0; ++i)
      if (line[i] == '\t') tab = static_cast<int>(i) + 1;
  }

  if (msg == M::TAB_IN_INDENTATION || (tab > 0 && msg != M::UNKNOWN_ANCHOR)) {
    if (tab > 0) x.position.column = tab;
    say("found a tab in the indentation: expected spaces (YAML does not allow tabs there)");
  } else if (msg == M::UNKNOWN_ANCHOR) {
    x.code = DiagnosticCode::unknown_alias;
    if (builder) x.pointer = builder->value_pointer();
    const std::string name = source.alias_name_at(x.position);
    x.message = "the alias '*" + name + "' refers to no anchor: an anchor '&" + name + "' must come before it";
    if (const auto later = source.find_anchor(name, x.position)) {
      x.message += "; '&" + name + "' comes only later, at line " + std::to_string(later->line);
      x.hint = "put '&" + name + "' where the value is first written and '*" + name + "' where it is used again";
    } else if (const std::string guess = closest_match(name, source.anchor_names()); !guess.empty()) {
      x.hint = "did you mean '*" + guess + "'?";
    } else {
      x.hint = "mark the value with '&" + name + "' where it is first written";
    }
  } else if (msg == M::END_OF_SEQ_FLOW || msg == M::END_OF_MAP_FLOW) {
    const bool list = msg == M::END_OF_SEQ_FLOW;
    const char open = list ? '[' : '{';
    const auto closer = [](char c) { return c == '[' ? std::string("]") : std::string("}"); };
    if (!scan.unclosed.empty() && (x.position.line <= 0 || source.blank_from(source.offset(x.position)))) {
      // yaml-cpp ran to the end of the file looking for the closing bracket: point at the
      // bracket that was never closed, the innermost of the kind it names.
      const Opener* o = &scan.unclosed.back();
      for (auto it = scan.unclosed.rbegin(); it != scan.unclosed.rend(); ++it)
        if (it->bracket == open) {
          o = &*it;
          break;
        }
      x.position = o->where;
      if (builder) x.pointer = builder->pointer_of_open(o->where);
      say("the '" + std::string(1, o->bracket) + "' opened here is never closed: expected '" + closer(o->bracket) +
          "' before the end of the file");
    } else {
      say("found " + found + " inside a '" + std::string(1, open) + "..." + closer(open) + "' " +
              (list ? "list" : "mapping") + ": expected ',' before the next " + (list ? "item" : "entry") + ", or '" +
              closer(open) + "' to close it");
    }
  } else if (msg == M::END_OF_SEQ) {
    say("found " + found + " at an indentation that continues no list above: expected it lined up with the keys of the "
                           "list item above, or a '- ' item at the list's own indentation",
        "indent with spaces, the same number for every key of one mapping");
  } else if (msg == M::END_OF_MAP) {
    say("found " + found + " at an indentation that matches no mapping above: expected every key of a mapping at the "
                           "same indentation",
        "indent with spaces, the same number for every key of one mapping");
  } else if (msg == M::MAP_VALUE) {
    say("a second 'key: value' on one line; expected one mapping entry per line",
        "put each key on its own line, or quote a value that holds ': '");
  } else if (msg == M::MAP_KEY) {
    say("found " + found + ", a mapping key where none may start: expected a value");
  } else if (msg == M::BLOCK_ENTRY) {
    say("found a '- ' list item where no list may start: expected a value, or the list on the lines below its key, "
        "indented",
        "start the list on a new line, or write it as [a, b]");
  } else if (msg == M::FLOW_END) {
    say("found " + found + " with no '[' or '{' open before it: expected a value", "remove it, or add the opening bracket");
  } else if (msg == M::UNKNOWN_TOKEN) {
    say("found " + found + ", which cannot start a value: expected a value", "quote a value that starts with '@' or '`'");
  } else if (msg == M::EOF_IN_SCALAR) {
    say("a quoted string runs to the end of the file: expected its closing quote");
  } else if (msg == M::DOC_IN_SCALAR) {
    say("found a document marker ('---' or '...') inside a quoted string: expected the string's closing quote before it");
  } else if (msg == M::CHAR_IN_SCALAR) {
    say("found " + found + ", a character a plain value cannot hold: expected the value in quotes");
  } else if (starts_with(msg, M::INVALID_ESCAPE)) {
    say("found an unknown escape in a double-quoted string: expected one of \\\\ \\\" \\n \\t \\uXXXX",
        "use single quotes, which take no escapes");
  } else if (msg == M::INVALID_HEX || starts_with(msg, M::INVALID_UNICODE)) {
    say("found a bad \\x, \\u or \\U escape in a double-quoted string: expected the hex digits of a code point");
  } else if (msg == M::ALIAS_NOT_FOUND || msg == M::ANCHOR_NOT_FOUND) {
    const char mark = msg == M::ALIAS_NOT_FOUND ? '*' : '&';
    say(std::string("found '") + mark + "' with no name after it: expected " +
            (mark == '*' ? "an alias '*name'" : "an anchor '&name'"),
        std::string("quote a value that starts with '") + mark + "'");
  } else if (msg == M::CHAR_IN_ALIAS || msg == M::CHAR_IN_ANCHOR) {
    say("found " + found + " in an " + (msg == M::CHAR_IN_ALIAS ? "alias" : "anchor") +
        " name: expected letters, digits, '_' or '-'");
  } else if (msg == M::MULTIPLE_TAGS || msg == M::MULTIPLE_ANCHORS || msg == M::MULTIPLE_ALIASES) {
    say("found a second tag, anchor or alias on one value: expected at most one of each");
  } else if (msg == M::ALIAS_CONTENT) {
    say("found an alias with a value or tag of its own: expected the alias alone ('*name')");
  } else if (msg == M::ZERO_INDENT_IN_BLOCK || msg == M::CHAR_IN_BLOCK) {
    say("found " + found + " after a '|' or '>' block scalar: expected an indentation digit 1-9, '+' or '-', then a "
                           "line break");
  } else if (msg == M::SINGLE_QUOTED_CHAR) {
    say("found a character a single-quoted string cannot hold: expected it written out, or in double quotes");
  } else {
    say("found " + found + " where the YAML cannot be read further");
  }
  return x;
}

// A .json spec is JSON: YAML would also take comments, single quotes, bare words and a
// trailing comma, which jq and ajv refuse. nlohmann's SAX parser (iterative, so depth is
// no danger) judges the text; yaml-cpp then reads it as before, for the positions.
class JsonPath : public nlohmann::json_sax<nlohmann::json> {
 public:
  std::optional<std::size_t> error_at;  // chars read when the parser stopped
  std::string error_text;

  std::string pointer() const {
    std::string out;
    for (const Level& l : levels_) {
      if (l.object && !l.have_key) break;
      out = l.object ? pointer_append(out, l.key) : pointer_append(out, l.index);
    }
    return out;
  }

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    levels_.push_back(Level{true, false, {}, 0});
    return true;
  }
  bool key(string_t& k) override {
    levels_.back().key = k;
    levels_.back().have_key = true;
    return true;
  }
  bool end_object() override {
    levels_.pop_back();
    return value();
  }
  bool start_array(std::size_t) override {
    levels_.push_back(Level{false, false, {}, 0});
    return true;
  }
  bool end_array() override {
    levels_.pop_back();
    return value();
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) override {
    error_at = position;  // the characters read: the offending one is the last of them
    error_text = e.what();
    in_object = !levels_.empty() && levels_.back().object;
    return false;
  }
  bool in_object = false;  // the parser stopped inside an object (else an array, or at the top)

 private:
  struct Level {
    bool object = false;
    bool have_key = false;
    std::string key;
    std::size_t index = 0;
  };
  // A value ended: the next in an array has the next index, an object's next needs its key.
  bool value() {
    if (levels_.empty()) return true;
    Level& l = levels_.back();
    if (l.object) l.have_key = false;
    else ++l.index;
    return true;
  }
  std::vector<Level> levels_;
};

bool is_json_name(const std::string& file) {
  if (file.size() < 5) return false;
  std::string ext = file.substr(file.size() - 5);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".json";
}

bool is_word_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.' || c == '-' || c == '+';
}

// Where the token the parser stopped at starts, from the characters it read: a string or
// a word is shown whole from its first character.
std::size_t offending_token(std::string_view text, std::size_t read, const std::string& why) {
  if (read == 0 || text.empty()) return 0;
  std::size_t at = std::min(read, text.size()) - 1;
  if (read > text.size()) return text.size();  // the end of the text
  // An invalid literal ('tru,'): the lexer read one past the word.
  if (!is_word_char(text[at]) && at > 0 && is_word_char(text[at - 1]) && why.find("invalid literal") != std::string::npos) --at;
  if (text[at] == '"' && why.find("string literal") != std::string::npos) {
    // A whole string the parser did not expect: back to its opening quote.
    std::size_t open = at;
    while (open > 0) {
      --open;
      if (text[open] != '"') continue;
      std::size_t slashes = 0;
      while (open >= slashes + 1 && text[open - slashes - 1] == '\\') ++slashes;
      if (slashes % 2 == 0) return open;
    }
    return at;
  }
  while (at > 0 && is_word_char(text[at]) && is_word_char(text[at - 1])) --at;
  return at;
}

// The first offence against strict JSON, in Reef's words; nothing when the text is JSON.
// at_end: the text stopped short, which the YAML reader explains better (it points at the
// bracket left open).
struct JsonOffence {
  Explained x;
  bool at_end = false;
};

std::optional<JsonOffence> check_strict_json(std::string_view text, const SourceText& source) {
  JsonPath sax;
  nlohmann::json::sax_parse(text.begin(), text.end(), &sax);
  if (!sax.error_at) return std::nullopt;
  std::string why = sax.error_text;  // "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ..."
  if (const std::size_t cut = why.find("syntax error"); cut != std::string::npos) why = why.substr(cut);
  const std::size_t at = offending_token(text, *sax.error_at, why);
  JsonOffence out;
  Explained& x = out.x;
  x.pointer = sax.pointer();
  const auto say = [&](std::size_t where, const std::string& message, const std::string& hint) {
    x.position = source.position_at(where);
    x.message = message + " (" + why + ")";
    x.hint = hint;
  };
  std::size_t before = at;
  while (before > 0 && std::isspace(static_cast<unsigned char>(text[before - 1]))) --before;
  const char previous = before > 0 ? text[before - 1] : '\0';
  if (at >= text.size() || text.find_first_not_of(" \t\r\n", at) == std::string_view::npos) {
    out.at_end = true;
    say(text.size(), "the JSON ends before its value does: expected the rest of it, and a '}' or ']' for each opened",
        "close every '{' and '[' that was opened");
    return out;
  }
  const char c = text[at];
  const std::string found = source.found_at(source.position_at(at));
  const std::string word = found.size() > 2 ? found.substr(1, found.size() - 2) : "";
  if ((c == '}' || c == ']') && previous == ',') {
    say(before - 1, std::string("found a comma after the last ") + (c == '}' ? "entry of an object" : "item of an array") +
                        ": JSON allows none before '" + std::string(1, c) + "'",
        "remove the trailing comma");
  } else if (c == '#' || (c == '/' && at + 1 < text.size() && (text[at + 1] == '/' || text[at + 1] == '*'))) {
    say(at, "found a comment: JSON has no comments", "remove it, or write the spec as YAML, which has '#' comments");
  } else if (c == '\'') {
    say(at, "found " + found + ", a single-quoted string: JSON strings take double quotes", "write it in double quotes");
  } else if (word == "NaN" || word == "Infinity" || word == "-Infinity" || word == "+Infinity") {
    x.code = DiagnosticCode::not_finite;
    say(at, "found " + word + ", which JSON does not allow: expected a finite number",
        "NaN and infinities have no meaning in a model; Python's json.dumps writes them, but they are not JSON");
  } else if (std::strchr("\"{[-0123456789", c) != nullptr && std::strchr("\"}]0123456789el", previous) != nullptr) {
    say(at, "found " + found + " right after a value: expected ',' between two " +
                (sax.in_object ? "entries of an object, or '}' to close it" : "items of an array, or ']' to close it"),
        "add the comma");
  } else if (std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_') {
    say(at, "found " + found + ", which JSON cannot read: expected a string in double quotes, a number, true, false or "
                               "null",
        "quote the text: JSON has no bare words");
  } else {
    say(at, "found " + found + " where the JSON cannot be read further", "");
  }
  return out;
}

}  // namespace

std::optional<Value> read_document(std::string_view text, const std::string& file, Diagnostics& diagnostics,
                                   const ReaderLimits& limits) {
  Diagnostics local;
  std::optional<Value> out;
  const SourceText source(text);
  const std::optional<JsonOffence> json =
      text.size() <= limits.max_bytes && is_json_name(file) && !source.blank_from(0) ? check_strict_json(text, source)
                                                                                       : std::nullopt;
  if (text.size() > limits.max_bytes) {
    local.error(DiagnosticCode::file_too_large, {}, "",
                "the file has " + std::to_string(text.size()) + " bytes, over the limit of " + std::to_string(limits.max_bytes));
  } else if (json && !json->at_end) {
    local.error(json->x.code, json->x.position, json->x.pointer, json->x.message, json->x.hint);
  } else if (const PreScan scan = pre_scan(text); scan.depth > limits.max_depth) {
    local.error(DiagnosticCode::too_deep, scan.where, "",
                "found values nested deeper than " + std::to_string(limits.max_depth) + " levels, expected at most " +
                    std::to_string(limits.max_depth));
  } else {
    Builder builder(local, limits, source);
    const Builder* reading = &builder;  // the builder the parser is filling, for the pointer of a syntax error
    DocumentStart second;
    auto report_second = [&] {
      local.error(DiagnosticCode::syntax_error, *second.start, "",
                  "found a second YAML document here: expected a single document",
                  "a spec is one document: remove this '---' and what follows, or move it to a file of its own");
    };
    try {
      std::istringstream in{std::string(text)};
      YAML::Parser parser(in);
      if (!parser.HandleNextDocument(builder)) {
        local.error(DiagnosticCode::empty_document, {1, 1}, "", "the file holds no document",
                    "a spec starts with 'version: 1'");
      } else {
        reading = nullptr;
        if (parser.HandleNextDocument(second) && second.start) report_second();
        if (!builder.failed()) out = std::move(builder.result);
      }
    } catch (const YAML::Exception& e) {
      if (second.start) report_second();
      const Explained x = explain(e, source, scan, reading);
      local.error(x.code, x.position, x.pointer, x.message, x.hint);
      out.reset();
    }
  }
  // A JSON text that stopped short, which YAML somehow read: still not JSON.
  if (json && json->at_end && !local.has_errors()) {
    local.error(json->x.code, json->x.position, json->x.pointer, json->x.message, json->x.hint);
    out.reset();
  }
  for (Diagnostic d : local.list()) {
    d.file = file;
    d.position = source.clamp(d.position);
    diagnostics.add(std::move(d));
  }
  // Scalar errors (NaN, tags, merge keys) leave a usable document; structural ones do not.
  return out;
}

}  // namespace reef::compiler
