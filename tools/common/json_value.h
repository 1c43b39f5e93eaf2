// A small JSON reader for the tools (gain tables, warm starts). Not for the firmware.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace biped::json {

class Value {
 public:
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };

  Type type() const { return type_; }
  bool isNull() const { return type_ == Type::kNull; }
  double number() const { return number_; }
  bool boolean() const { return boolean_; }
  const std::string& string() const { return string_; }
  const std::vector<Value>& array() const { return array_; }
  const std::map<std::string, Value>& object() const { return object_; }

  bool has(const std::string& key) const { return object_.count(key) != 0; }
  // Missing keys give a null value.
  const Value& operator[](const std::string& key) const;
  const Value& operator[](std::size_t i) const { return array_.at(i); }
  std::vector<double> numbers() const;

  // Parses text; on error returns false and sets error with the offset.
  static bool parse(const std::string& text, Value& out, std::string& error);

 private:
  friend class Parser;
  Type type_ = Type::kNull;
  double number_ = 0.0;
  bool boolean_ = false;
  std::string string_;
  std::vector<Value> array_;
  std::map<std::string, Value> object_;
};

// Reads a whole file; false with a message if it cannot be read or parsed.
bool readFile(const std::string& path, Value& out, std::string& error);

}  // namespace biped::json
