// The robot file: what commissioning (tools/commission) identified of one robot, in a small,
// human-readable TOML subset (comments, [sections], `key = "string"`, `key = number`,
// `key = [numbers]` on one line). Read once at start-up, before the loop (it allocates); the
// firmware keeps the result in a fixed-size RobotIdentity. A file made for another model (its
// model hash) or with values outside physical bounds is refused with the reason.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "common/cli_args.h"
#include "estimation/state_estimator.h"
#include "model/robot_identity.h"
#include "supervisor/supervisor_config.h"

namespace biped {

// The identified values with their 1-sigma uncertainties and how they were obtained.
struct RobotFileContents {
  std::string name;                       // e.g. "sil realistic seed 5001" or the robot's serial
  std::string procedure;                  // what commissioning ran (walks, steps, calibration mass)
  RobotIdentity identity;                 // file_hash is filled in by the reader
  std::array<MassDistribution, 2> sigma;  // 1-sigma of each entry of identity.pinned (same layout)
  std::array<double, 6> torque_constant_scale{1, 1, 1, 1, 1, 1};  // identified, physical joints
  std::array<double, 6> torque_constant_sigma{};
  std::array<double, 6> friction_scale{1, 1, 1, 1, 1, 1};
  std::array<double, 6> friction_sigma{};
  double residual_rms_Nm = 0.0;  // the fit's torque residual over the commissioning data
  int samples = 0;
};

// The hash of the nominal model the firmware is built with (parameter table, kinematics, rotor
// inertias): a robot file is valid only for the model it was identified against.
std::uint64_t modelHash();
std::string hexHash(std::uint64_t h);
std::uint64_t fnv1a(const std::string& bytes);

// The file's text, byte for byte the same for the same contents (17 significant digits).
std::string formatRobotFile(const RobotFileContents& c);
// Parses and validates; false with a one-line reason (line number where it applies).
bool parseRobotFile(const std::string& text, RobotFileContents& c, std::string& error);
bool loadRobotFile(const std::string& path, RobotFileContents& out, std::string& error);
// Physical bounds: finite, each stance's link-space inertia positive definite, every entry within
// the build tolerance of the nominal table, the IMU offset within 0.2 rad.
bool checkPhysicalBounds(const RobotFileContents& c, std::string& error);

// The --robot-file option every program that runs the firmware's controller accepts, and its
// reading: false with the reason when the file is given but refused; `loaded` says whether one was.
cli::OptionSpec robotFileOptionSpec();
bool readRobotFileOption(cli::Args& args, RobotFileContents& out, bool& loaded, std::string& error);

// What the robot file changes in the firmware's state estimate (the known mounting offset).
void applyRobotIdentity(const RobotIdentity& robot, EstimationSettings& estimation);
// And in the supervisor's configuration: the estimate's gain over the load and the mean over
// settled windows (the bias itself reaches the supervisor with WalkingController::setRobot).
void applyRobotIdentity(const RobotIdentity& robot, SupervisorConfig& supervisor);

}  // namespace biped
