// rotkit._rotkit.RotationBase, the C base class of rotkit.Rotation (rotation_base.cpp).
#pragma once

#include <Python.h>

namespace rotkit_python {

/// Creates the type RotationBase and adds it to `module`. Returns 0, or -1 with a Python
/// error set (numpy's C API or the type could not be set up).
int add_rotation_base(PyObject* module);

}  // namespace rotkit_python
