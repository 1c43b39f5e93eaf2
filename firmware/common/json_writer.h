// A small streaming JSON writer for the tools' reports (numbers round-trip exactly).
#pragma once

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

namespace biped::json {

inline std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

inline std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

// Writes "[a, b, ...]" from anything indexable with size().
template <typename Vec>
std::string array(const Vec& v) {
  std::string out = "[";
  for (long i = 0; i < static_cast<long>(v.size()); ++i) {
    if (i) out += ", ";
    out += number(static_cast<double>(v[i]));
  }
  return out + "]";
}

}  // namespace biped::json

namespace biped::json {

// Writes one JSON document to a stream, for reports that are not a flat list of fields: objects
// and arrays nest, each either one member a line (kBlock, indented two spaces a level) or all on
// one line (kInline); the commas and the indentation are the writer's. Numbers are written with
// `digits` significant digits (17 round-trips a double), non-finite ones as null.
class Writer {
 public:
  enum class Layout { kBlock, kInline };

  explicit Writer(std::ostream& out, int digits = 17) : out_(out), digits_(digits) {}

  Writer& beginObject(Layout layout = Layout::kInline) { return open('{', layout); }
  Writer& endObject() { return close('}'); }
  Writer& beginArray(Layout layout = Layout::kInline) { return open('[', layout); }
  Writer& endArray() { return close(']'); }

  // The next member's name (inside an object); its value follows.
  Writer& key(const char* name) {
    separate();
    out_ << quoted(name) << ": ";
    after_key_ = true;
    return *this;
  }

  Writer& value(double v) {
    char buf[40];
    if (std::isfinite(v))
      std::snprintf(buf, sizeof buf, "%.*g", digits_, v);
    else
      std::snprintf(buf, sizeof buf, "null");
    return raw(buf);
  }
  Writer& value(long long v) { return raw(std::to_string(v)); }
  Writer& value(unsigned long long v) { return raw(std::to_string(v)); }
  Writer& value(long v) { return value(static_cast<long long>(v)); }
  Writer& value(unsigned long v) { return value(static_cast<unsigned long long>(v)); }
  Writer& value(int v) { return value(static_cast<long long>(v)); }
  Writer& value(unsigned v) { return value(static_cast<unsigned long long>(v)); }
  Writer& value(bool v) { return raw(v ? "true" : "false"); }
  Writer& value(const char* s) { return raw(quoted(s)); }
  Writer& value(const std::string& s) { return raw(quoted(s)); }

  template <typename T>
  Writer& field(const char* name, const T& v) {
    key(name);
    return value(v);
  }

 private:
  static constexpr int kMaxDepth = 16;
  struct Level {
    Layout layout;
    int members;
  };

  Writer& raw(const std::string& text) {
    separate();
    out_ << text;
    return *this;
  }
  Writer& open(char bracket, Layout layout) {
    separate();
    out_ << bracket;
    if (depth_ < kMaxDepth) levels_[depth_] = {layout, 0};
    ++depth_;
    return *this;
  }
  Writer& close(char bracket) {
    --depth_;
    if (depth_ >= 0 && depth_ < kMaxDepth && levels_[depth_].layout == Layout::kBlock && levels_[depth_].members > 0)
      newline(depth_);
    out_ << bracket;
    if (depth_ == 0) out_ << "\n";
    return *this;
  }
  // Before a member: the comma after the one before it, and its line in a block.
  void separate() {
    if (after_key_) {
      after_key_ = false;
      return;
    }
    if (depth_ <= 0 || depth_ > kMaxDepth) return;
    Level& level = levels_[depth_ - 1];
    if (level.members++ > 0) out_ << (level.layout == Layout::kBlock ? "," : ", ");
    if (level.layout == Layout::kBlock) newline(depth_);
  }
  void newline(int indent_levels) {
    out_ << "\n";
    for (int i = 0; i < indent_levels; ++i) out_ << "  ";
  }

  std::ostream& out_;
  int digits_;
  Level levels_[kMaxDepth] = {};
  int depth_ = 0;
  bool after_key_ = false;
};

}  // namespace biped::json
