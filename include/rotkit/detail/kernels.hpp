// rotkit internals: forwards to the kernels umbrella (kernels/kernels.hpp), kept so that
// code including the old single-file header keeps compiling.
#pragma once

#include "kernels/kernels.hpp"
