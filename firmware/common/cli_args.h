// Minimal, strict command-line parsing shared by the firmware and the tools.
// Options are "--name value" or "--name=value"; flags are "--name". Unknown options, missing
// values and malformed numbers are errors (the caller prints them and exits with code 2).
#pragma once

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace biped::cli {

inline constexpr int kExitUsage = 2;

struct OptionSpec {
  std::string name;  // without the leading "--"
  bool takes_value;
  std::string help;
  std::string value_name;  // shown in --help, e.g. "KG"
};

class Args {
 public:
  explicit Args(std::vector<OptionSpec> specs) : specs_(std::move(specs)) {}

  // Returns false and fills error() on bad input.
  bool parse(int argc, const char* const* argv) {
    for (int i = 1; i < argc; ++i) {
      std::string arg = argv[i];
      if (arg.rfind("--", 0) != 0) return fail("unexpected argument '" + arg + "'");
      std::string name = arg.substr(2);
      std::optional<std::string> value;
      const auto eq = name.find('=');
      if (eq != std::string::npos) {
        value = name.substr(eq + 1);
        name.resize(eq);
      }
      const OptionSpec* spec = find(name);
      if (spec == nullptr) return fail("unknown option '--" + name + "' (see --help)");
      if (spec->takes_value && !value) {
        if (i + 1 >= argc) return fail("option '--" + name + "' needs a value");
        value = argv[++i];
      }
      if (!spec->takes_value && value) return fail("option '--" + name + "' takes no value");
      values_[name] = value.value_or("");
    }
    return true;
  }

  bool has(const std::string& name) const { return values_.count(name) != 0; }
  std::string string(const std::string& name, const std::string& fallback = "") const {
    const auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second;
  }

  // A finite number; false with error() set when it is not one.
  bool number(const std::string& name, double fallback, double& out) {
    if (!has(name)) {
      out = fallback;
      return true;
    }
    if (!parseNumber(values_.at(name), out)) return failNotFinite(name, values_.at(name));
    return true;
  }

  // Comma-separated finite numbers, exactly `count` of them.
  bool numberList(const std::string& name, std::size_t count, std::vector<double>& out) {
    out.clear();
    const std::string text = string(name);
    std::size_t start = 0;
    while (start <= text.size()) {
      const std::size_t comma = text.find(',', start);
      const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      double v = 0.0;
      if (!parseNumber(item, v)) return failNotFinite(name, item);
      out.push_back(v);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (out.size() != count) {
      return fail("option '--" + name + "' needs " + std::to_string(count) + " comma-separated values, got " +
                  std::to_string(out.size()));
    }
    return true;
  }

  std::string usage(const std::string& program, const std::string& summary) const {
    std::string u = "Usage: " + program + " [options]\n\n" + summary + "\n\nOptions:\n";
    for (const OptionSpec& s : specs_) {
      std::string left = "  --" + s.name + (s.takes_value ? " " + s.value_name : "");
      if (left.size() < 28) left.resize(28, ' ');
      u += left + " " + s.help + "\n";
    }
    return u;
  }

  const std::string& error() const { return error_; }

  static bool parseNumber(const std::string& text, double& out) {
    if (text.empty()) return false;
    errno = 0;
    char* end = nullptr;
    out = std::strtod(text.c_str(), &end);
    return errno == 0 && end == text.c_str() + text.size() && std::isfinite(out);
  }

 private:
  const OptionSpec* find(const std::string& name) const {
    for (const OptionSpec& s : specs_)
      if (s.name == name) return &s;
    return nullptr;
  }
  bool fail(const std::string& message) {
    error_ = message;
    return false;
  }
  // The message is built here, once, when parsing stops (not per item of numberList's loop).
  bool failNotFinite(const std::string& name, const std::string& text) {
    return fail("option '--" + name + "': '" + text + "' is not a finite number");
  }

  std::vector<OptionSpec> specs_;
  std::map<std::string, std::string> values_;
  std::string error_;
};

}  // namespace biped::cli
