// rotkit_accuracy: the families of docs/accuracy.md — their inputs (generated with a fixed
// seed), their exact references in binary128, their metrics and targets, and the errors of
// one output. main.cpp runs the libraries on them and makes the table.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "accuracy.hpp"

namespace rotkit_accuracy {

struct Metric {
  std::string label;
  double target;      // rotkit must have worst <= target; < 0: informational
  bool rotkit_only;   // peers are not measured on it (e.g. their Euler ranges differ)
};

struct Ref {
  QM R;          // exact rotation of the input
  quad theta;    // its angle (relative metrics)
  Q3 ang;        // exact Euler angles (Euler families)
  quad d;        // distance of the exact middle angle from the lock
  Q4 q;          // exact slerp result
};

using Sample = std::array<double, 9>;

struct Family {
  std::string name;
  Op op;
  bool relative = false;
  std::vector<Sample> in;
  std::vector<int> conv;
  std::vector<Ref> ref;
  std::vector<Metric> metrics;
};

/// Every family, n samples each (fixed seed), metrics not yet assigned.
std::vector<Family> build_families(std::size_t n);
/// The metrics and targets of a family (the target column of docs/accuracy.md).
void assign_metrics(Family& f);
/// The exact reference of each sample, from its double input only.
void compute_refs(Family& f);
/// The errors of one output of sample s; `err` has one slot per metric, NaN = not measured.
void errors_of(const Family& f, std::size_t s, const Output& o, bool is_rotkit, std::vector<double>& err);

}  // namespace rotkit_accuracy
