// The robot model in one include: parameters, coordinates, kinematics, dynamics, impact, bank.
#pragma once

#include "model/actuators.h"
#include "model/dynamics.h"
#include "model/extended_dynamics.h"
#include "model/payload_bank.h"
#include "model/planar_kinematics.h"
#include "model/relabel.h"
#include "model/robot_parameters.h"
