// The library's rules that the Python layer applies, exported to it (rules.cpp).
#pragma once

#include <pybind11/pybind11.h>

namespace rotkit_python {

/// Adds to `m` the library's rules the pure-Python package needs instead of copies of its own:
/// the padding of scipy's short Euler and Davenport sequences, the status codes by name and the
/// exception class of each refusal status, and the tolerances the docstrings name. Call it after
/// the exception classes (InvalidInput, ...) have been added to `m`.
void def_rules(pybind11::module_& m);

}  // namespace rotkit_python
