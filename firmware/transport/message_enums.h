// The firmware's enums that travel in messages, checked against their twins in lcmtypes/*.lcm.
// The .lcm constants are the wire format (lcm-spy, logs, the plant read them); the C++ enums are
// what the code switches on. A value added or renumbered on one side only fails the build here,
// instead of mislabelling trips or drops in every log. Include this wherever an enum is packed.
#pragma once

#include <cstdint>

#include "biped_lcm/loop_timing_t.hpp"
#include "biped_lcm/supervisor_status_t.hpp"
#include "commander/firmware_core.h"
#include "commander/input_validator.h"
#include "commander/trips.h"
#include "supervisor/supervisor_config.h"
#include "transport/message_auth.h"

namespace biped::wire {

using Status = biped_lcm::supervisor_status_t;
using Timing = biped_lcm::loop_timing_t;

template <typename Enum>
constexpr std::int8_t code(Enum e) {
  return static_cast<std::int8_t>(e);
}

static_assert(code(SupervisorMode::kOff) == Status::MODE_OFF);
static_assert(code(SupervisorMode::kBinary) == Status::MODE_BINARY);
static_assert(code(SupervisorMode::kBracket) == Status::MODE_BRACKET);
static_assert(code(SupervisorMode::kBank9) == Status::MODE_BANK9);
static_assert(code(SupervisorMode::kBank401) == Status::MODE_BANK401);
static_assert(code(SupervisorMode::kRandom) == Status::MODE_RANDOM);

static_assert(code(FirmwareMode::kWaiting) == Status::FW_WAITING);
static_assert(code(FirmwareMode::kWalking) == Status::FW_WALKING);
static_assert(code(FirmwareMode::kSafe) == Status::FW_SAFE);
static_assert(code(FirmwareMode::kRampIn) == Status::FW_RAMP_IN);

static_assert(code(Trip::kNone) == Status::TRIP_NONE);
static_assert(code(Trip::kStale) == Status::TRIP_STALE);
static_assert(code(Trip::kFall) == Status::TRIP_FALL);
static_assert(code(Trip::kMissedTouchdown) == Status::TRIP_MISSED_TOUCHDOWN);
static_assert(code(Trip::kJointPosition) == Status::TRIP_JOINT_POSITION);
static_assert(code(Trip::kJointRate) == Status::TRIP_JOINT_RATE);
static_assert(code(Trip::kTorqueSaturation) == Status::TRIP_TORQUE_SATURATION);
static_assert(code(Trip::kInvalidControl) == Status::TRIP_INVALID_CONTROL);
static_assert(code(Trip::kOverrun) == Status::TRIP_OVERRUN);
static_assert(code(Trip::kClockError) == Status::TRIP_CLOCK_ERROR);
static_assert(code(Trip::kReceiveError) == Status::TRIP_RECEIVE_ERROR);
static_assert(code(Trip::kDisarm) == Status::TRIP_DISARM);
static_assert(kNumTrips == Status::TRIP_DISARM + 1, "a trip without its TRIP_ constant");

static_assert(code(DropReason::kDecode) == Timing::DROP_DECODE);
static_assert(code(DropReason::kNotFinite) == Timing::DROP_NOT_FINITE);
static_assert(code(DropReason::kOutOfRange) == Timing::DROP_OUT_OF_RANGE);
static_assert(code(DropReason::kStaleTime) == Timing::DROP_STALE_TIME);
static_assert(code(DropReason::kRepeatedSeq) == Timing::DROP_REPEATED_SEQ);
static_assert(code(DropReason::kOldSeq) == Timing::DROP_OLD_SEQ);
static_assert(code(DropReason::kWrongSize) == Timing::DROP_WRONG_SIZE);
static_assert(code(DropReason::kOther) == Timing::DROP_OTHER);
static_assert(code(DropReason::kSeqJump) == Timing::DROP_SEQ_JUMP);
static_assert(code(DropReason::kUtimeJump) == Timing::DROP_UTIME_JUMP);
static_assert(code(DropReason::kResyncing) == Timing::DROP_RESYNCING);
static_assert(code(DropReason::kUnauthenticated) == Timing::DROP_UNAUTHENTICATED);
static_assert(kNumDropReasons == Timing::DROP_UNAUTHENTICATED + 1, "a drop reason without its DROP_ constant");

static_assert(code(AuthOutcome::kAccepted) == Timing::AUTH_ACCEPTED);
static_assert(code(AuthOutcome::kMalformed) == Timing::AUTH_MALFORMED);
static_assert(code(AuthOutcome::kUnknownKey) == Timing::AUTH_UNKNOWN_KEY);
static_assert(code(AuthOutcome::kBadSignature) == Timing::AUTH_BAD_SIGNATURE);
static_assert(code(AuthOutcome::kReplay) == Timing::AUTH_REPLAY);
static_assert(code(AuthOutcome::kTooOld) == Timing::AUTH_TOO_OLD);
static_assert(code(AuthOutcome::kTooFarAhead) == Timing::AUTH_TOO_FAR_AHEAD);
static_assert(code(AuthOutcome::kSenderTableFull) == Timing::AUTH_SENDER_TABLE_FULL);
static_assert(code(AuthOutcome::kBadAction) == Timing::AUTH_BAD_ACTION);
static_assert(kNumAuthOutcomes == Timing::AUTH_BAD_ACTION + 1, "an auth outcome without its AUTH_ constant");

}  // namespace biped::wire
