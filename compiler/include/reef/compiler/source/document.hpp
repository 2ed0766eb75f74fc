#pragma once
// A spec document as read from YAML or JSON, every value with its line and column.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace reef::compiler {

struct Position {
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based
};

struct Member;

struct Value {
  enum class Type : std::uint8_t { null, boolean, integer, number, string, sequence, mapping };
  Type type = Type::null;
  Position position;
  bool boolean = false;
  std::int64_t integer = 0;
  double number = 0.0;  // also set for integers
  std::string text;     // strings, and the source spelling of scalars
  std::vector<Value> items;
  std::vector<Member> members;
  bool is_default = false;  // filled in from the schema's default, not written by the user

  bool is_number() const { return type == Type::integer || type == Type::number; }
  // A key's or item's own scalar in the file: its position starts a token a caret can underline.
  bool is_written_scalar() const { return type != Type::sequence && type != Type::mapping && !is_default; }
  const Value* find(std::string_view key) const;
  Value* find(std::string_view key);
};

struct Member {
  std::string key;
  Position key_position;
  Value value;
};

std::string_view type_name(Value::Type t);

// JSON pointer segment escaping (RFC 6901).
std::string pointer_append(std::string_view pointer, std::string_view key);
std::string pointer_append(std::string_view pointer, std::size_t index);

}  // namespace reef::compiler
