// rotkit._rotkit: the marshalling helpers of marshal.hpp.
#include "marshal.hpp"

namespace rotkit_python {

QuatOrder parse_order(const std::string& s) {
  if (s == "xyzw") return QuatOrder::xyzw;
  if (s == "wxyz") return QuatOrder::wxyz;
  throw rotkit::invalid_input("quaternion order must be \"xyzw\" (scalar last) or \"wxyz\" (scalar first), got \"" +
                              s + "\"");
}

rotkit::GimbalLockPolicy parse_policy(const std::string& s) {
  if (s == "zero_third") return rotkit::GimbalLockPolicy::zero_third;
  if (s == "zero_first") return rotkit::GimbalLockPolicy::zero_first;
  throw rotkit::invalid_input("gimbal-lock policy must be \"zero_third\" (scipy's) or \"zero_first\" (the lecture's), "
                              "got \"" + s + "\"");
}

std::size_t count(const Arr& a, py::ssize_t w, const char* what) {
  const py::ssize_t size = a.size();
  if (size % w != 0)
    throw rotkit::invalid_input(std::string(what) + " must hold a multiple of " + std::to_string(w) +
                                " values (elements of " + std::to_string(w) + "), got " + std::to_string(size));
  return static_cast<std::size_t>(size / w);
}

Call::Call(std::size_t n, unsigned threads, bool normalize, bool want_status, bool want_lock) {
  o.threads = threads;
  o.normalize = normalize;
  if (want_status) {
    py::array_t<std::uint8_t> s(static_cast<py::ssize_t>(n));
    o.status = s.mutable_data();
    status = s;
  }
  if (want_lock) {
    py::array_t<std::uint8_t> l(static_cast<py::ssize_t>(n));
    o.gimbal_lock = l.mutable_data();
    lock = l;
  }
}

py::tuple Call::result(const py::object& out, const Report& r) const {
  return py::make_tuple(out, status, lock, r.invalid, r.gimbal_lock, first_index(r));
}

[[noreturn]] __attribute__((noinline)) void refuse_quaternion_row(const double* p, std::size_t i, const char* what) {
  rotkit::ConversionOptions o;
  rotkit::ConvertedRotation<double> rot;
  rotkit::ConversionReport<double> rep;
  rotkit::ConversionDiagnostic<double> diag;
  const rotkit::Representation in = rotkit::Representation::from_name("quat-xyzw");
  const Status s = rotkit::try_read_rotation(in, p, 4, o, rot, rep, &diag);
  rotkit::ConversionOptionNames names;
  names.normalize = "normalize=True";
  const std::string message = std::string(what) + "[" + std::to_string(i) + "]: " +
                              (s == Status::ok ? std::string("refused") : rotkit::conversion_message(in, diag, names));
  if (s == Status::non_finite) throw rotkit::non_finite_input(message);
  throw rotkit::invalid_quaternion(message);
}

std::vector<rotkit::UnitQuaternion<double>> quats_of(const Arr& q, const char* what) {
  const std::size_t n = count(q, 4, what);
  std::vector<rotkit::UnitQuaternion<double>> out(n);
  const Report r = rotkit::batch::read_quaternions(q.data(), QuatOrder::xyzw, out.data(), n);
  if (r.invalid) refuse_quaternion_row(q.data() + 4 * r.first_invalid, r.first_invalid, what);
  return out;
}

std::vector<Eigen::Vector3d> vectors_of(const Arr& v, const char* what) {
  const std::size_t n = count(v, 3, what);
  std::vector<Eigen::Vector3d> out(n);
  const double* p = v.data();
  for (std::size_t i = 0; i < n; ++i) out[i] = Eigen::Vector3d(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
  return out;
}

py::array_t<double> quats_out(const std::vector<rotkit::UnitQuaternion<double>>& q) {
  auto out = empty_out(q.size(), 4);
  double* p = out.mutable_data();
  for (std::size_t i = 0; i < q.size(); ++i) {
    const Eigen::Vector4d c = q[i].coeffs_xyzw();
    for (int k = 0; k < 4; ++k) p[4 * i + k] = c[k];
  }
  return out;
}

py::array_t<double> vectors_out(const std::vector<Eigen::Vector3d>& v) {
  auto out = empty_out(v.size(), 3);
  double* p = out.mutable_data();
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < 3; ++k) p[3 * i + k] = v[i][k];
  return out;
}

}  // namespace rotkit_python
