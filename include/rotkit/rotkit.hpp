// rotkit — 3-D rotations with every convention explicit. Umbrella header.
// Conventions: docs/CONVENTIONS.md.
#pragma once

#include "alignment.hpp"
#include "angles.hpp"
#include "axis_angle.hpp"
#include "conversion.hpp"
#include "davenport.hpp"
#include "errors.hpp"
#include "euler.hpp"
#include "euler_rates.hpp"
#include "frames.hpp"
#include "kinematics.hpp"
#include "quaternion.hpp"
#include "random.hpp"
#include "representation.hpp"
#include "rodrigues.hpp"
#include "rotation2d.hpp"
#include "rotation_matrix.hpp"
#include "tolerances.hpp"
#include "typed.hpp"
