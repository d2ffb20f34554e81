// Why SLEEF for the batch engine's sin/cos/atan2: measures, on this machine, the
// ulp error (against binary128) and the speed of the candidates for AVX-512 lanes of doubles:
// SLEEF 3.5 u10 and u35, xsimd 8.1's own functions, and glibc's scalar ones. Highway 1.0's
// contrib/math has no atan2 and its sin/cos are documented at 3 ulp, so it is not measured.
// Build: see bench/simd_choice/README.md.
#include <quadmath.h>
#include <sleef.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>
#include <xsimd/xsimd.hpp>

using B = xsimd::batch<double, xsimd::avx512f>;
constexpr int W = B::size;

double ulps(double got, __float128 exact) {
  const double e = static_cast<double>(exact);
  const double u = std::nextafter(std::fabs(e), INFINITY) - std::fabs(e);
  return static_cast<double>(fabsq(static_cast<__float128>(got) - exact)) / u;
}

template <class F>
double time_ns(F f, int reps) {
  double best = 1e30;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

int main() {
  const int n = 1 << 20;
  std::mt19937_64 g(42);
  std::uniform_real_distribution<double> ang(-4, 4), co(-1, 1);
  std::vector<double> x(n), y(n), out(n);
  for (int i = 0; i < n; ++i) x[i] = ang(g), y[i] = co(g);
  volatile double sink = 0;
  struct Row { const char* name; double max_ulp; double ns; };
  std::vector<Row> rows;
  auto run1 = [&](const char* name, auto vec_fn, auto exact_fn) {
    auto pass = [&] {
      for (int i = 0; i < n; i += W) vec_fn(&x[i], &y[i], &out[i]);
      sink = sink + out[n / 2];
    };
    pass();
    double mu = 0;
    for (int i = 0; i < n; ++i) mu = std::max(mu, ulps(out[i], exact_fn(x[i], y[i])));
    rows.push_back({name, mu, time_ns(pass, 7) / n});
  };
  auto qsin = [](double a, double) { return sinq(a); };
  auto qcos = [](double a, double) { return cosq(a); };
  auto qatan2 = [](double a, double b) { return atan2q(b, a); };  // atan2(y, x) with y = b
  run1("sin   SLEEF u10", [](const double* a, const double*, double* o) { _mm512_storeu_pd(o, Sleef_sind8_u10avx512f(_mm512_loadu_pd(a))); }, qsin);
  run1("sin   SLEEF u35", [](const double* a, const double*, double* o) { _mm512_storeu_pd(o, Sleef_sind8_u35avx512f(_mm512_loadu_pd(a))); }, qsin);
  run1("sin   xsimd", [](const double* a, const double*, double* o) { xsimd::sin(B::load_unaligned(a)).store_unaligned(o); }, qsin);
  run1("sin   glibc", [](const double* a, const double*, double* o) { for (int k = 0; k < W; ++k) o[k] = std::sin(a[k]); }, qsin);
  run1("cos   SLEEF u10", [](const double* a, const double*, double* o) { _mm512_storeu_pd(o, Sleef_cosd8_u10avx512f(_mm512_loadu_pd(a))); }, qcos);
  run1("cos   xsimd", [](const double* a, const double*, double* o) { xsimd::cos(B::load_unaligned(a)).store_unaligned(o); }, qcos);
  run1("cos   glibc", [](const double* a, const double*, double* o) { for (int k = 0; k < W; ++k) o[k] = std::cos(a[k]); }, qcos);
  run1("atan2 SLEEF u10", [](const double* a, const double* b, double* o) { _mm512_storeu_pd(o, Sleef_atan2d8_u10avx512f(_mm512_loadu_pd(b), _mm512_loadu_pd(a))); }, qatan2);
  run1("atan2 SLEEF u35", [](const double* a, const double* b, double* o) { _mm512_storeu_pd(o, Sleef_atan2d8_u35avx512f(_mm512_loadu_pd(b), _mm512_loadu_pd(a))); }, qatan2);
  run1("atan2 xsimd", [](const double* a, const double* b, double* o) { xsimd::atan2(B::load_unaligned(b), B::load_unaligned(a)).store_unaligned(o); }, qatan2);
  run1("atan2 glibc", [](const double* a, const double* b, double* o) { for (int k = 0; k < W; ++k) o[k] = std::atan2(b[k], a[k]); }, qatan2);
  std::printf("| function | max error (ulp) | ns per element |\n|---|---|---|\n");
  for (const Row& r : rows) std::printf("| %s | %.3f | %.2f |\n", r.name, r.max_ulp, r.ns);
  return 0;
}
