// rotkit — 3-D rotations with every convention explicit. Umbrella header.
// Conventions: docs/CONVENTIONS.md.
#pragma once

#include "angles.hpp"
#include "axis_angle.hpp"
#include "conversion.hpp"
#include "errors.hpp"
#include "euler.hpp"
#include "euler_rates.hpp"
#include "frames.hpp"
#include "interpolation.hpp"
#include "kinematics.hpp"
#include "mean.hpp"
#include "quaternion.hpp"
#include "representation.hpp"
#include "rotation2d.hpp"
#include "rotation_matrix.hpp"
#include "spline.hpp"
#include "tolerances.hpp"
#include "typed.hpp"
