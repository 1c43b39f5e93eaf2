// The commissioning procedure: walks with known loads through the firmware's own controller and
// state estimate (here against the ODE plant with a robot profile), recorded as the firmware sees
// them, then the identification (inertial_fit.h).
#pragma once

#include <string>
#include <vector>

#include "commissioning/inertial_fit.h"
#include "walk/walk_session.h"

namespace biped::commission {

struct CommissionSettings {
  walk::WalkOptions walk;  // plant, robot profile, rates, supervisor (payload and controller are set per walk)
  std::vector<double> loads_kg{0.0};  // identification walks, one each, the controller of that mass, no supervisor
  // Then one walk with each known load and the supervisor in the loop. One load: the estimate bias.
  // Two or more (distinct): the estimate's bias at zero load and its gain over the load, fitted
  // through the walks' means (each walked with the correction found so far, so the estimators reach
  // what the robot reads and the controller in the loop is the load's).
  std::vector<double> calibration_kg{0.2};
  // How many times the calibration loads are walked, each pass with the previous pass's fit
  // (0: one with one load, two with more).
  int calibration_passes = 0;
  // The supervisor's mean over settled windows written to the file: N, or 0 (auto) for the fewest
  // windows whose mean has the calibration's step-to-step spread at most average_target_kg.
  int average_windows = 1;
  double average_target_kg = 0.004;
  int steps = 70;             // per walk
  int first_scored_step = 6;  // the calibration's p_hat counts from step index 6 (the 7th step) on
  // The robot file carries the fitted bodies and actuators; else (default) the nominal table, and
  // the calibration alone says what the model misses at the hand (docs/commissioning.md).
  bool identified_model = false;
  FitSettings fit;
  bool progress = false;  // one line a walk on stderr
};

struct CommissionResult {
  FitReport fit;
  double walked_s = 0.0;  // simulated walking time
  std::vector<WalkRecord> walks;
  // What the uncorrected estimate read above the known load (p_hat - load with one calibration
  // pass), each scored step of the last pass's calibration walks.
  std::vector<double> calibration_errors_kg;
  // Per calibration walk: its load, the mean of what the uncorrected estimate reads above it, that
  // mean's sigma, and its steps' spread about it.
  struct Calibration {
    double load_kg, mean_error_kg, sigma_kg, spread_kg;
  };
  std::vector<Calibration> calibrations;  // the last pass's
};

// The robot file keeps the nominal bodies and actuators (the default model), with the fit's priors
// as their uncertainty.
void keepNominalModel(const FitSettings& fit, RobotFileContents& c);
// The estimate bias and its sigma from the calibration walk's p_hat - known load, one a scored
// step; false when there are fewer than 10.
bool setEstimateBias(const std::vector<double>& errors_kg, RobotIdentity& identity, std::string& error);
// Bias at zero load and gain (with sigmas) through the calibrations' means (at least two loads).
bool setEstimateGain(const std::vector<CommissionResult::Calibration>& c, RobotIdentity& identity, std::string& error);
// The fewest settled windows (1..8) whose mean has a spread of at most target_kg, given the
// steps' spread (the steps counted independent).
int averageWindowsFor(double spread_kg, double target_kg);

// false with the reason (a walk fell, too little data, a singular fit). Only what the firmware has
// enters the fit: its estimated state and its commands.
bool commissionRobot(const CommissionSettings& settings, CommissionResult& out, std::string& error);

}  // namespace biped::commission
