// Heap allocations on rotkit's valid-input paths: parsing a valid Euler sequence,
// rpy() and to_rpy() allocate nothing; only a refused input builds a message.
//
// A separate executable (registered with ctest as `allocations`) because it replaces the
// global operator new/delete to count every allocation of the process. Single-threaded.
#include <cstdio>
#include <cstdlib>
#include <new>
#include <rotkit/rotkit.hpp>
#include <string>
#include <string_view>

namespace {
std::size_t allocations = 0;

void* counted_alloc(std::size_t n) {
  ++allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return counted_alloc(n); }
void* operator new[](std::size_t n) { return counted_alloc(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++allocations;
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  ++allocations;
  return std::malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

int failures = 0;

void expect(bool ok, const char* what) {
  std::printf("[%s] %s\n", ok ? "ok" : "FAILED", what);
  if (!ok) ++failures;
}

/// Allocations made by f().
template <typename F>
std::size_t count(F&& f) {
  const std::size_t before = allocations;
  f();
  return allocations - before;
}

// Sequences are literal types: these are checked by the compiler.
using rotkit::EulerSequence;
namespace seq = rotkit::sequences;
constexpr EulerSequence zxz_c("zxz");
static_assert(zxz_c.is_extrinsic() && zxz_c.is_proper_euler() && zxz_c.axis(0) == 2 && zxz_c.axis(1) == 0);
static_assert(seq::ZYX.is_intrinsic() && seq::ZYX.is_tait_bryan() && seq::ZYX.axis(0) == 2);
static_assert(seq::ZYX.reversed() == seq::xyz && seq::xyz.reversed() == seq::ZYX);
static_assert(seq::ZYX != seq::zyx);
static_assert(EulerSequence::all().size() == 24 && EulerSequence::all()[4] == seq::ZYX &&
              EulerSequence::all()[12] == seq::xyz && EulerSequence::all()[23] == seq::yxy);

}  // namespace

int main(int argc, char** argv) {
  // Inputs the optimizer cannot see through (argv[0] is never one of them).
  volatile int salt = argc > 99 ? 1 : 0;
  const char* names[24] = {"XYZ", "YZX", "ZXY", "XZY", "ZYX", "YXZ", "ZXZ", "XYX", "YZY", "ZYZ", "XZX", "YXY",
                           "xyz", "yzx", "zxy", "xzy", "zyx", "yxz", "zxz", "xyx", "yzy", "zyz", "xzx", "yxy"};
  const double roll = 0.1 + salt, pitch = 0.2 + salt, yaw = 0.3 + salt;
  (void)argv;

  // The counter itself works: a string too long for the small-string buffer allocates.
  expect(count([] { std::string s(100, 'x'); (void)s; }) >= 1, "the counting operator new is in use");

  int parsed = 0;
  const std::size_t n_parse = count([&] {
    for (const char* name : names) {
      const EulerSequence s{std::string_view(name)};
      parsed += s.axis(0) + 1;
    }
  });
  expect(n_parse == 0 && parsed > 0, "parsing the 24 valid sequences allocates nothing");
  expect(count([&] {
           const auto all = EulerSequence::all();
           parsed += all[static_cast<size_t>(salt)].axis(1);
         }) == 0,
         "EulerSequence::all() allocates nothing");

  rotkit::RotationMatrixd R;
  expect(count([&] { R = rotkit::rpy(roll, pitch, yaw); }) == 0, "rpy(roll, pitch, yaw) allocates nothing");
  rotkit::RollPitchYaw<double> r;
  expect(count([&] { r = rotkit::to_rpy(R); }) == 0, "to_rpy(RotationMatrix) allocates nothing");
  expect(std::fabs(r.roll - roll) < 1e-15 && std::fabs(r.pitch - pitch) < 1e-15 && std::fabs(r.yaw - yaw) < 1e-15,
         "to_rpy(rpy(r, p, y)) = (r, p, y)");
  const auto q = rotkit::UnitQuaterniond::from_rotation_matrix(R);
  expect(count([&] { r = rotkit::to_rpy(q); }) == 0, "to_rpy(UnitQuaternion) allocates nothing");
  expect(count([&] { R = rotkit::rpy(r); }) == 0, "rpy(RollPitchYaw) allocates nothing");
  expect(count([&] {
           R = rotkit::euler_to_rotation_matrix(EulerSequence(names[6 + salt]), Eigen::Vector3d(roll, pitch, yaw));
         }) == 0,
         "euler_to_rotation_matrix with a freshly parsed sequence allocates nothing");

  // A refused input does build its message (and keeps its text).
  std::string message;
  const std::size_t n_bad = count([&] {
    try {
      const EulerSequence bad{std::string_view(names[0] + 1 + salt)};  // "YZ": two characters
      (void)bad;
    } catch (const rotkit::invalid_euler_sequence& e) {
      message = e.what();
    }
  });
  expect(n_bad > 0 && message.rfind("rotkit::EulerSequence: \"YZ\" is not an Euler sequence: it has 2 characters", 0) == 0,
         "a refused sequence builds its message only then");

  if (failures == 0) std::printf("all allocation checks passed\n");
  return failures == 0 ? 0 : 1;
}
