// Shared by the examples: print a claim, verify it numerically, and count failures.
// Every example ends with `return report();`, which prints "all N checks passed" (the line
// examples/CMakeLists.txt looks for) and returns non-zero if any claim failed.
#pragma once

#include <Eigen/Core>
#include <cstdio>
#include <string>

namespace example {

inline int& checks() {
  static int n = 0;
  return n;
}
inline int& failures() {
  static int n = 0;
  return n;
}

/// Records a claim: prints "[ok]" or "[FAILED]" and the description.
inline void check(bool ok, const std::string& claim) {
  ++checks();
  if (!ok) ++failures();
  std::printf("  [%s] %s\n", ok ? "ok" : "FAILED", claim.c_str());
}

/// "all N checks passed" (exit code 0) or "K of N checks FAILED" (exit code 1).
inline int report() {
  if (failures() == 0) {
    std::printf("all %d checks passed\n", checks());
    return 0;
  }
  std::printf("%d of %d checks FAILED\n", failures(), checks());
  return 1;
}

/// Prints a titled matrix with fixed precision.
template <typename Derived>
void print(const char* title, const Eigen::MatrixBase<Derived>& M) {
  std::printf("%s =\n", title);
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    std::printf("    [");
    for (Eigen::Index j = 0; j < M.cols(); ++j) std::printf(" %9.5f", static_cast<double>(M(i, j)));
    std::printf(" ]\n");
  }
}

inline void section(const char* title) { std::printf("\n== %s ==\n", title); }

}  // namespace example
