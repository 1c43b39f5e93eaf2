// model-eval: the model's quantities at one state, as JSON, in the URDF's joint coordinates.
#include <iostream>
#include <vector>

#include "common/cli_args.h"
#include "common/json_writer.h"
#include "model/model.h"
#include "urdf/urdf_coordinates.h"

namespace {

using biped::Mat7;
using biped::Vec7;

std::string position3(const biped::Vec2<double>& xz) {
  return biped::json::array(std::vector<double>{xz[0], 0.0, xz[1]});
}

}  // namespace

int main(int argc, char** argv) {
  using biped::cli::Args;
  Args args({{"payload-kg", true, "payload mass at the hand (default 0)", "KG"},
             {"q", true, "7 joint angles, rad, in the URDF's joint order", "v1,...,v7"},
             {"qd", true, "7 joint rates, rad/s, same order (default zeros)", "v1,...,v7"},
             {"help", false, "show this help", ""}});
  const char* summary =
      "Evaluates the robot model at one state and prints JSON: M (7x7, row major), h, G,\n"
      "kinetic_energy, potential_energy, hand_position, swing_foot_position ([x, y, z], m, stance\n"
      "toe at the origin). Coordinates are the URDF's joints in file order: stance_ankle,\n"
      "stance_knee, stance_hip, swing_hip, swing_knee, shoulder, elbow.";
  if (!args.parse(argc, argv)) {
    std::cerr << "model-eval: " << args.error() << "\n";
    return biped::cli::kExitUsage;
  }
  if (args.has("help")) {
    std::cout << args.usage("model-eval", summary);
    return 0;
  }
  double payload = 0.0;
  std::vector<double> q_in, qd_in(7, 0.0);
  if (!args.number("payload-kg", 0.0, payload) || !args.has("q") || !args.numberList("q", 7, q_in) ||
      (args.has("qd") && !args.numberList("qd", 7, qd_in))) {
    std::cerr << "model-eval: " << (args.has("q") ? args.error() : "option '--q' is required") << "\n";
    return biped::cli::kExitUsage;
  }
  if (payload < 0.0) {
    std::cerr << "model-eval: --payload-kg must be >= 0, got " << payload << "\n";
    return biped::cli::kExitUsage;
  }

  const Mat7<double> T = biped::urdf::modelFromUrdf();
  const Vec7<double> q = T * Eigen::Map<const Vec7<double>>(q_in.data());
  const Vec7<double> qd = T * Eigen::Map<const Vec7<double>>(qd_in.data());
  const biped::LinkTrig<double> trig(q, qd);
  const biped::DynamicsTerms<double> d = biped::computeDynamicsTerms<double>(trig);
  const Mat7<double> M = T.transpose() * d.M(payload) * T;
  const Vec7<double> h = T.transpose() * d.h(payload);
  const Vec7<double> G = T.transpose() * d.G(payload);

  std::vector<double> m_rows(M.data(), M.data() + 49);
  Eigen::Map<Eigen::Matrix<double, 7, 7, Eigen::RowMajor>>(m_rows.data()) = M;
  std::cout << "{\n"
            << "  \"payload_kg\": " << biped::json::number(payload) << ",\n"
            << "  \"coordinates\": \"urdf\",\n"
            << "  \"M\": " << biped::json::array(m_rows) << ",\n"
            << "  \"h\": " << biped::json::array(h) << ",\n"
            << "  \"G\": " << biped::json::array(G) << ",\n"
            << "  \"kinetic_energy\": " << biped::json::number(0.5 * qd.dot(d.M(payload) * qd)) << ",\n"
            << "  \"potential_energy\": " << biped::json::number(biped::potentialEnergy<double>(q, payload)) << ",\n"
            << "  \"hand_position\": " << position3(biped::pointPosition<double>(biped::pinned::kHand, trig)) << ",\n"
            << "  \"swing_foot_position\": " << position3(biped::pointPosition<double>(biped::pinned::kSwingToe, trig))
            << "\n}\n";
  return std::cout ? 0 : 1;
}
