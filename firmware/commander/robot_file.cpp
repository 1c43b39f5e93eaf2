#include "commander/robot_file.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "model/actuators.h"
#include "model/planar_kinematics.h"

namespace biped {
namespace {

constexpr const char* kFormat = "biped-robot-file/1";
constexpr const char* kStanceSection[2] = {"stance_left", "stance_right"};
// Build tolerance: an identified entry may differ from the nominal table's by this share of its
// own size plus this share of the largest entry (small entries are sums of near-cancelling terms).
constexpr double kRelativeTolerance = 0.30;
constexpr double kFloorTolerance = 0.05;
constexpr double kMaxImuOffset_rad = 0.2;
constexpr double kMinImuOffsetSigma_rad = 2e-3;
constexpr double kMaxPayloadBias_kg = 0.2;  // half the payload range: beyond it, not this robot
constexpr double kMinPayloadGain = 0.5, kMaxPayloadGain = 1.5;
constexpr int kMaxAverageWindows = 16;  // Supervisor's ring

void hashBytes(std::uint64_t& h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
}

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

template <typename It>
std::string list(It begin, It end) {
  std::string out = "[";
  for (It it = begin; it != end; ++it) out += (it == begin ? "" : ", ") + number(*it);
  return out + "]";
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) out += (ch == '"' || ch == '\\') ? '_' : (ch == '\n' ? ' ' : ch);
  return out + "\"";
}

struct Value {
  bool is_string = false;
  std::string text;
  std::vector<double> numbers;
  int line = 0;
};

bool parseNumbers(const std::string& s, std::vector<double>& out) {
  out.clear();
  std::string body = s;
  const bool bracketed = !body.empty() && body.front() == '[';
  if (bracketed) {
    if (body.back() != ']') return false;
    body = body.substr(1, body.size() - 2);
  }
  if (body.find_first_not_of(" \t") == std::string::npos) return bracketed;  // "[]"
  if (body.back() == ',') return false;                                      // "[1,]"
  std::stringstream in(body);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    if (b == std::string::npos) return false;
    item = item.substr(b, e - b + 1);
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0') return false;
    out.push_back(v);
  }
  return bracketed || out.size() == 1;
}

bool readTable(const std::string& text, std::map<std::string, Value>& table, std::string& error) {
  std::istringstream in(text);
  std::string line, section;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    bool quoted_part = false;  // a '#' inside a string is text, outside it starts a comment
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '"') quoted_part = !quoted_part;
      if (line[i] == '#' && !quoted_part) {
        line.resize(i);
        break;
      }
    }
    const auto b = line.find_first_not_of(" \t\r"), e = line.find_last_not_of(" \t\r");
    if (b == std::string::npos) continue;
    line = line.substr(b, e - b + 1);
    if (line.front() == '[' && line.find('=') == std::string::npos) {
      if (line.back() != ']') return (error = "line " + std::to_string(n) + ": a section needs ']'"), false;
      section = line.substr(1, line.size() - 2);
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos) return (error = "line " + std::to_string(n) + ": expected key = value"), false;
    std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    key.resize(key.find_last_not_of(" \t") + 1);
    value = value.substr(value.find_first_not_of(" \t") == std::string::npos ? value.size()
                                                                             : value.find_first_not_of(" \t"));
    Value v;
    v.line = n;
    if (!value.empty() && value.front() == '"') {
      if (value.size() < 2 || value.back() != '"')
        return (error = "line " + std::to_string(n) + ": unterminated string"), false;
      v.is_string = true;
      v.text = value.substr(1, value.size() - 2);
    } else if (!parseNumbers(value, v.numbers)) {
      return (error = "line " + std::to_string(n) + ": '" + key + "' is not a number or a list of numbers"), false;
    }
    std::string full = section;
    if (!full.empty()) full += '.';
    full += key;
    if (table.count(full)) return (error = "line " + std::to_string(n) + ": '" + full + "' given twice"), false;
    table[full] = v;
  }
  return true;
}

class Reader {
 public:
  explicit Reader(std::map<std::string, Value>& t) : t_(t) {}
  bool string(const std::string& key, std::string& out) {
    auto it = take(key);
    if (it == nullptr || !it->is_string) return fail(key, "a string");
    out = it->text;
    return true;
  }
  bool numbers(const std::string& key, double* out, std::size_t count) {
    auto it = take(key);
    if (it == nullptr || it->is_string || it->numbers.size() != count)
      return fail(key, count == 1 ? "a number" : "a list of " + std::to_string(count) + " numbers");
    for (std::size_t i = 0; i < count; ++i) out[i] = it->numbers[i];
    return true;
  }
  // A key the format has had from a later version on: absent keeps `out` (its default).
  bool optionalNumber(const std::string& key, double& out) {
    if (!t_.count(key)) return true;
    return numbers(key, &out, 1);
  }
  bool leftovers(std::string& error) const {
    for (const auto& [key, v] : t_)
      if (!used_.count(key)) return (error = "line " + std::to_string(v.line) + ": unknown key '" + key + "'"), false;
    return true;
  }
  const std::string& error() const { return error_; }

 private:
  const Value* take(const std::string& key) {
    used_[key] = true;
    auto it = t_.find(key);
    return it == t_.end() ? nullptr : &it->second;
  }
  bool fail(const std::string& key, const std::string& what) {
    error_ = "'" + key + "' must be " + what;
    return false;
  }
  std::map<std::string, Value>& t_;
  std::map<std::string, bool> used_;
  std::string error_;
};

bool readDistribution(Reader& r, const std::string& section, MassDistribution& d, MassDistribution& sigma) {
  return r.numbers(section + ".K", d.K.data(), 49) && r.numbers(section + ".first_moment", d.first_moment.data(), 7) &&
         r.numbers(section + ".link_inertia", d.link_inertia.data(), 7) &&
         r.numbers(section + ".mass_kg", &d.mass_kg, 1) && r.numbers(section + ".K_sigma", sigma.K.data(), 49) &&
         r.numbers(section + ".first_moment_sigma", sigma.first_moment.data(), 7) &&
         r.numbers(section + ".link_inertia_sigma", sigma.link_inertia.data(), 7) &&
         r.numbers(section + ".mass_sigma_kg", &sigma.mass_kg, 1);
}

bool withinTolerance(double value, double nominal, double scale) {
  return std::abs(value - nominal) <= kRelativeTolerance * std::abs(nominal) + kFloorTolerance * scale;
}

}  // namespace

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  hashBytes(h, bytes.data(), bytes.size());
  return h;
}

std::string hexHash(std::uint64_t h) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::uint64_t modelHash() {
  std::uint64_t h = 14695981039346656037ull;
  const MassDistribution& d = pinnedMassDistribution();
  hashBytes(h, d.K.data(), sizeof(double) * 49);
  hashBytes(h, d.first_moment.data(), sizeof(double) * 7);
  hashBytes(h, d.link_inertia.data(), sizeof(double) * 7);
  hashBytes(h, &d.mass_kg, sizeof(double));
  hashBytes(h, pinned::kHand.c.data(), sizeof(double) * kNumLinks);
  const Vec6<double> rotor = reflectedRotorInertia();
  hashBytes(h, rotor.data(), sizeof(double) * 6);
  return h;
}

std::string formatRobotFile(const RobotFileContents& c) {
  std::ostringstream o;
  o << "# Robot file: what tools/commission identified of one robot (docs/commissioning.md).\n"
    << "# Mass distributions are in link-direction form about the stance toe (firmware/model/mass_distribution.h);\n"
    << "# K's diagonal holds the identified (K_ll + I_l) less the nominal link inertia I_l (only their sum is\n"
    << "# identifiable). Sigmas are 1-sigma from the fit.\n"
    << "format = " << quoted(kFormat) << "\n"
    << "name = " << quoted(c.name) << "\n"
    << "model_hash = " << quoted(hexHash(modelHash())) << "\n"
    << "procedure = " << quoted(c.procedure) << "\n"
    << "samples = " << c.samples << "\n"
    << "residual_rms_Nm = " << number(c.residual_rms_Nm) << "\n\n"
    << "[imu]\n"
    << "offset_known = " << (c.identity.imu_offset_known ? 1 : 0) << "\n"
    << "offset_rad = " << number(c.identity.imu_offset_rad) << "\n"
    << "offset_sigma_rad = " << number(c.identity.imu_offset_sigma_rad) << "\n\n"
    << "[supervisor]\n"
    << "payload_bias_kg = " << number(c.identity.payload_bias_kg) << "\n"
    << "payload_bias_sigma_kg = " << number(c.identity.payload_bias_sigma_kg) << "\n";
  // Written only when not the defaults, so a file of one calibration load is as before.
  if (c.identity.payload_gain != 1.0 || c.identity.payload_gain_sigma != 0.0)
    o << "payload_gain = " << number(c.identity.payload_gain) << "\n"
      << "payload_gain_sigma = " << number(c.identity.payload_gain_sigma) << "\n";
  if (c.identity.estimate_average_windows != 1)
    o << "average_windows = " << c.identity.estimate_average_windows << "\n";
  o << "\n"
    << "[actuators]\n"
    << "torque_constant_scale = " << list(c.torque_constant_scale.begin(), c.torque_constant_scale.end()) << "\n"
    << "torque_constant_sigma = " << list(c.torque_constant_sigma.begin(), c.torque_constant_sigma.end()) << "\n"
    << "friction_scale = " << list(c.friction_scale.begin(), c.friction_scale.end()) << "\n"
    << "friction_sigma = " << list(c.friction_sigma.begin(), c.friction_sigma.end()) << "\n";
  for (int s = 0; s < 2; ++s) {
    const MassDistribution& d = c.identity.pinned[s];
    const MassDistribution& e = c.sigma[s];
    o << "\n[" << kStanceSection[s] << "]\n"
      << "K = " << list(d.K.data(), d.K.data() + 49) << "\n"
      << "first_moment = " << list(d.first_moment.data(), d.first_moment.data() + 7) << "\n"
      << "link_inertia = " << list(d.link_inertia.data(), d.link_inertia.data() + 7) << "\n"
      << "mass_kg = " << number(d.mass_kg) << "\n"
      << "K_sigma = " << list(e.K.data(), e.K.data() + 49) << "\n"
      << "first_moment_sigma = " << list(e.first_moment.data(), e.first_moment.data() + 7) << "\n"
      << "link_inertia_sigma = " << list(e.link_inertia.data(), e.link_inertia.data() + 7) << "\n"
      << "mass_sigma_kg = " << number(e.mass_kg) << "\n";
  }
  return o.str();
}

bool checkPhysicalBounds(const RobotFileContents& c, std::string& error) {
  const MassDistribution& nominal = pinnedMassDistribution();
  const double k_scale = nominal.K.cwiseAbs().maxCoeff(), m_scale = nominal.first_moment.cwiseAbs().maxCoeff();
  for (int s = 0; s < 2; ++s) {
    const MassDistribution& d = c.identity.pinned[s];
    const std::string where = std::string("[") + kStanceSection[s] + "] ";
    if (!d.K.allFinite() || !d.first_moment.allFinite() || !d.link_inertia.allFinite() || !std::isfinite(d.mass_kg))
      return (error = where + "has a value that is not finite"), false;
    if ((d.K - d.K.transpose()).cwiseAbs().maxCoeff() > 1e-9 * k_scale)
      return (error = where + "K is not symmetric"), false;
    for (int i = 0; i < 49; ++i)
      if (!withinTolerance(d.K.data()[i], nominal.K.data()[i], k_scale))
        return (error = where + "K[" + std::to_string(i / 7) + "][" + std::to_string(i % 7) +
                        "] = " + number(d.K.data()[i]) + " is outside the build tolerance of the nominal " +
                        number(nominal.K.data()[i])),
               false;
    for (int l = 0; l < 7; ++l) {
      if (!withinTolerance(d.first_moment[l], nominal.first_moment[l], m_scale))
        return (error = where + "first_moment[" + std::to_string(l) + "] = " + number(d.first_moment[l]) +
                        " is outside the build tolerance of the nominal " + number(nominal.first_moment[l])),
               false;
      if (!(d.link_inertia[l] >= 0.0)) return (error = where + "a link inertia is negative"), false;
    }
    if (!withinTolerance(d.mass_kg, nominal.mass_kg, 0.0))
      return (error = where + "mass_kg is outside the build tolerance"), false;
    Eigen::Matrix<double, 7, 7> link_space = d.K;
    link_space.diagonal() += d.link_inertia;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 7, 7>> eig(link_space, Eigen::EigenvaluesOnly);
    if (eig.info() != Eigen::Success || !(eig.eigenvalues().minCoeff() > 0.0))
      return (error = where + "the link-space inertia K + diag(I) is not positive definite"), false;
  }
  const RobotIdentity& r = c.identity;
  if (!std::isfinite(r.imu_offset_rad) || std::abs(r.imu_offset_rad) > kMaxImuOffset_rad)
    return (error = "[imu] offset_rad must be within 0.2 rad"), false;
  if (!(r.imu_offset_sigma_rad >= 0.0 && r.imu_offset_sigma_rad <= kMaxImuOffset_rad))
    return (error = "[imu] offset_sigma_rad must be within [0, 0.2] rad"), false;
  if (!(std::abs(r.payload_bias_kg) <= kMaxPayloadBias_kg) ||
      !(r.payload_bias_sigma_kg >= 0.0 && r.payload_bias_sigma_kg <= kMaxPayloadBias_kg))
    return (error = "[supervisor] payload_bias_kg and its sigma must be within 0.2 kg (the sigma >= 0)"), false;
  if (!(r.payload_gain > kMinPayloadGain && r.payload_gain < kMaxPayloadGain) ||
      !(r.payload_gain_sigma >= 0.0 && r.payload_gain_sigma <= kMaxPayloadGain - kMinPayloadGain))
    return (error = "[supervisor] payload_gain must be within (0.5, 1.5) and its sigma within [0, 1]"), false;
  if (!(r.estimate_average_windows >= 1 && r.estimate_average_windows <= kMaxAverageWindows))
    return (error = "[supervisor] average_windows must be a whole number in [1, 16]"), false;
  if (!(c.residual_rms_Nm >= 0.0 && std::isfinite(c.residual_rms_Nm)))
    return (error = "residual_rms_Nm must be finite and >= 0"), false;
  for (int j = 0; j < 6; ++j)
    if (!(c.torque_constant_sigma[j] >= 0.0 && std::isfinite(c.torque_constant_sigma[j]) &&
          c.friction_sigma[j] >= 0.0 && std::isfinite(c.friction_sigma[j])))
      return (error = "[actuators] sigmas must be finite and >= 0"), false;
  for (int s = 0; s < 2; ++s) {
    const MassDistribution& e = c.sigma[s];
    if (!(e.K.allFinite() && e.first_moment.allFinite() && e.link_inertia.allFinite() && std::isfinite(e.mass_kg)) ||
        e.K.minCoeff() < 0.0 || e.first_moment.minCoeff() < 0.0 || e.link_inertia.minCoeff() < 0.0 || e.mass_kg < 0.0)
      return (error = std::string("[") + kStanceSection[s] + "] sigmas must be finite and >= 0"), false;
  }
  for (int j = 0; j < 6; ++j)
    if (!(c.torque_constant_scale[j] > 0.5 && c.torque_constant_scale[j] < 1.5 && c.friction_scale[j] >= 0.0 &&
          c.friction_scale[j] < 5.0))
      return (error = "[actuators] a torque constant scale is outside (0.5, 1.5) or a friction scale outside [0, 5)"),
             false;
  return true;
}

bool parseRobotFile(const std::string& text, RobotFileContents& c, std::string& error) {
  std::map<std::string, Value> table;
  if (!readTable(text, table, error)) return false;
  Reader r(table);
  std::string format, hash;
  double samples = 0, offset_known = 0, average_windows = 1;
  c = RobotFileContents{};
  const bool ok = r.string("format", format) && r.string("name", c.name) && r.string("model_hash", hash) &&
                  r.string("procedure", c.procedure) && r.numbers("samples", &samples, 1) &&
                  r.numbers("residual_rms_Nm", &c.residual_rms_Nm, 1) &&
                  r.numbers("imu.offset_known", &offset_known, 1) &&
                  r.numbers("imu.offset_rad", &c.identity.imu_offset_rad, 1) &&
                  r.numbers("imu.offset_sigma_rad", &c.identity.imu_offset_sigma_rad, 1) &&
                  r.numbers("supervisor.payload_bias_kg", &c.identity.payload_bias_kg, 1) &&
                  r.numbers("supervisor.payload_bias_sigma_kg", &c.identity.payload_bias_sigma_kg, 1) &&
                  r.optionalNumber("supervisor.payload_gain", c.identity.payload_gain) &&
                  r.optionalNumber("supervisor.payload_gain_sigma", c.identity.payload_gain_sigma) &&
                  r.optionalNumber("supervisor.average_windows", average_windows) &&
                  r.numbers("actuators.torque_constant_scale", c.torque_constant_scale.data(), 6) &&
                  r.numbers("actuators.torque_constant_sigma", c.torque_constant_sigma.data(), 6) &&
                  r.numbers("actuators.friction_scale", c.friction_scale.data(), 6) &&
                  r.numbers("actuators.friction_sigma", c.friction_sigma.data(), 6) &&
                  readDistribution(r, kStanceSection[0], c.identity.pinned[0], c.sigma[0]) &&
                  readDistribution(r, kStanceSection[1], c.identity.pinned[1], c.sigma[1]);
  if (!format.empty() && format != kFormat)
    return (error = "format is '" + format + "', this firmware reads '" + kFormat + "'"), false;
  if (!ok) return (error = r.error()), false;
  if (!r.leftovers(error)) return false;
  if (hash != hexHash(modelHash()))
    return (error = "model_hash " + hash + " is not this firmware's model (" + hexHash(modelHash()) +
                    "): the file was identified against another model; commission the robot again"),
           false;
  if (offset_known != 0 && offset_known != 1) return (error = "[imu] offset_known must be 0 or 1"), false;
  if (!(samples >= 0 && samples <= 2e9 && samples == std::floor(samples)))
    return (error = "samples must be a whole number >= 0"), false;
  if (!(average_windows >= 1 && average_windows <= kMaxAverageWindows &&
        average_windows == std::floor(average_windows)))
    return (error = "[supervisor] average_windows must be a whole number in [1, 16]"), false;
  c.identity.estimate_average_windows = static_cast<int>(average_windows);
  c.identity.imu_offset_known = offset_known == 1;
  c.samples = static_cast<int>(samples);
  c.identity.file_hash = fnv1a(text);
  return checkPhysicalBounds(c, error);
}

bool loadRobotFile(const std::string& path, RobotFileContents& out, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return (error = "cannot read robot file '" + path + "'"), false;
  std::ostringstream text;
  text << in.rdbuf();
  if (!parseRobotFile(text.str(), out, error)) return (error = "robot file '" + path + "': " + error), false;
  return true;
}

cli::OptionSpec robotFileOptionSpec() {
  return {"robot-file", true,
          "the robot file from tools/commission: this robot's IMU offset, estimate bias and (if identified) bodies "
          "(default: the nominal robot)",
          "FILE"};
}

bool readRobotFileOption(cli::Args& args, RobotFileContents& out, bool& loaded, std::string& error) {
  loaded = false;
  if (!args.has("robot-file")) return true;
  if (!loadRobotFile(args.string("robot-file"), out, error)) return false;
  loaded = true;
  return true;
}

void applyRobotIdentity(const RobotIdentity& robot, SupervisorConfig& supervisor) {
  supervisor.estimate_gain = robot.payload_gain;
  supervisor.estimate_average_windows = robot.estimate_average_windows;
}

void applyRobotIdentity(const RobotIdentity& robot, EstimationSettings& estimation) {
  PitchFilterSettings& p = estimation.pitch;
  p.offset_known = robot.imu_offset_known;
  p.known_offset_rad = robot.imu_offset_rad;
  // At least 2 mrad: the file's offset starts the filter, and the toe line goes on checking it (a
  // file of another robot shows as an offset that moves away, WalkingController::robotMismatch).
  p.known_offset_sigma = std::max(robot.imu_offset_sigma_rad, kMinImuOffsetSigma_rad);
}

}  // namespace biped
