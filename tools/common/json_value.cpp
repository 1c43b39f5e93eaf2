#include "common/json_value.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace biped::json {

class Parser {
 public:
  explicit Parser(const std::string& t) : text_(t) {}

  bool parseDocument(Value& out, std::string& error) {
    skip();
    if (!parseValue(out, 0)) {
      error = error_ + " at offset " + std::to_string(pos_);
      return false;
    }
    skip();
    if (pos_ != text_.size()) {
      error = "trailing characters at offset " + std::to_string(pos_);
      return false;
    }
    return true;
  }

 private:
  void skip() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\n' || text_[pos_] == '\t' || text_[pos_] == '\r')) ++pos_;
  }
  bool fail(const char* m) {
    error_ = m;
    return false;
  }
  bool literal(const char* word) {
    const std::string w(word);
    if (text_.compare(pos_, w.size(), w) != 0) return false;
    pos_ += w.size();
    return true;
  }
  bool parseString(std::string& out) {
    if (text_[pos_] != '"') return fail("expected a string");
    ++pos_;
    while (pos_ < text_.size() && text_[pos_] != '"') {
      char c = text_[pos_++];
      if (c == '\\') {
        if (pos_ >= text_.size()) return fail("unterminated escape");
        const char e = text_[pos_++];
        switch (e) {
          case 'n': c = '\n'; break;
          case 't': c = '\t'; break;
          case 'u':
            if (pos_ + 4 > text_.size()) return fail("bad unicode escape");
            c = static_cast<char>(std::strtol(text_.substr(pos_, 4).c_str(), nullptr, 16));
            pos_ += 4;
            break;
          default: c = e;
        }
      }
      out += c;
    }
    if (pos_ >= text_.size()) return fail("unterminated string");
    ++pos_;
    return true;
  }
  bool parseValue(Value& v, int depth) {
    if (depth > 64) return fail("nesting too deep");
    skip();
    if (pos_ >= text_.size()) return fail("unexpected end");
    const char c = text_[pos_];
    if (c == '{') {
      v.type_ = Value::Type::kObject;
      ++pos_;
      skip();
      if (pos_ < text_.size() && text_[pos_] == '}') {
        ++pos_;
        return true;
      }
      while (true) {
        skip();
        std::string key;
        if (pos_ >= text_.size() || !parseString(key)) return fail("expected a key");
        skip();
        if (pos_ >= text_.size() || text_[pos_] != ':') return fail("expected ':'");
        ++pos_;
        if (!parseValue(v.object_[key], depth + 1)) return false;
        skip();
        if (pos_ < text_.size() && text_[pos_] == ',') { ++pos_; continue; }
        if (pos_ < text_.size() && text_[pos_] == '}') { ++pos_; return true; }
        return fail("expected ',' or '}'");
      }
    }
    if (c == '[') {
      v.type_ = Value::Type::kArray;
      ++pos_;
      skip();
      if (pos_ < text_.size() && text_[pos_] == ']') {
        ++pos_;
        return true;
      }
      while (true) {
        v.array_.emplace_back();
        if (!parseValue(v.array_.back(), depth + 1)) return false;
        skip();
        if (pos_ < text_.size() && text_[pos_] == ',') { ++pos_; continue; }
        if (pos_ < text_.size() && text_[pos_] == ']') { ++pos_; return true; }
        return fail("expected ',' or ']'");
      }
    }
    if (c == '"') {
      v.type_ = Value::Type::kString;
      return parseString(v.string_);
    }
    if (literal("true")) { v.type_ = Value::Type::kBool; v.boolean_ = true; return true; }
    if (literal("false")) { v.type_ = Value::Type::kBool; v.boolean_ = false; return true; }
    if (literal("null")) { v.type_ = Value::Type::kNull; return true; }
    const char* start = text_.c_str() + pos_;
    char* end = nullptr;
    v.number_ = std::strtod(start, &end);
    if (end == start) return fail("unexpected character");
    v.type_ = Value::Type::kNumber;
    pos_ += static_cast<std::size_t>(end - start);
    return true;
  }

  const std::string& text_;
  std::size_t pos_ = 0;
  std::string error_;
};

const Value& Value::operator[](const std::string& key) const {
  static const Value null_value;
  const auto it = object_.find(key);
  return it == object_.end() ? null_value : it->second;
}

std::vector<double> Value::numbers() const {
  std::vector<double> out;
  for (const Value& v : array_) out.push_back(v.number());
  return out;
}

bool Value::parse(const std::string& text, Value& out, std::string& error) {
  out = Value();
  return Parser(text).parseDocument(out, error);
}

bool readFile(const std::string& path, Value& out, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot read " + path;
    return false;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  if (!Value::parse(ss.str(), out, error)) {
    error = path + ": " + error;
    return false;
  }
  return true;
}

}  // namespace biped::json
