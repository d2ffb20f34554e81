// rotkit._rotkit: the estimators and curves of the library on arrays — the chordal mean
// (mean.hpp), vector alignment (alignment.hpp), the rotation spline (spline.hpp).
#include <array>
#include <string>
#include <vector>

#include "marshal.hpp"

namespace rotkit_python {
namespace {

/// RotationSpline<double> on xyzw arrays, for the Python RotationSpline.
class Spline {
 public:
  Spline(const Arr& times, const Arr& q) : spline_(doubles_of(times), quats_of(q, "rotations")) {}
  py::array_t<double> evaluate(const Arr& ts, DerivativeOrder order) const {
    const std::vector<double> t = doubles_of(ts);
    if (order == 0) {
      std::vector<rotkit::UnitQuaternion<double>> q;
      {
        py::gil_scoped_release nogil;
        q = spline_.rotations(t);
      }
      return quats_out(q);
    }
    std::vector<Eigen::Vector3d> v;
    {
      py::gil_scoped_release nogil;
      v = order == 1 ? spline_.angular_velocities(t) : spline_.angular_accelerations(t);
    }
    return vectors_out(v);
  }
  /// RotationSpline::power_coefficients in its layout (4, n − 1, 3): scipy's PPoly coefficients.
  py::array_t<double> power_coefficients() const {
    const std::vector<double> c = spline_.power_coefficients();
    const auto segments = static_cast<py::ssize_t>(spline_.times().size() - 1);
    return py::array_t<double>({py::ssize_t(4), segments, py::ssize_t(3)}, c.data());
  }

 private:
  rotkit::RotationSpline<double> spline_;
};

}  // namespace

void def_estimation(py::module_& m) {
  m.def(
      "chordal_mean",
      [](const Arr& q, const Arr& weights) {
        // Each row read by batch::read_quaternions (a refused row raises the conversion engine's
        // message); the library checks the weights.
        const std::vector<rotkit::UnitQuaternion<double>> rows = quats_of(q, "rotations");
        const std::vector<double> w = doubles_of(weights);
        rotkit::ChordalMean<double> r;
        {
          py::gil_scoped_release nogil;
          r = rotkit::chordal_mean(rows, w);
        }
        return py::make_tuple(quats_out({r.q_mean}), r.unique, r.relative_gap);
      },
      py::arg("q"), py::arg("weights"), "chordal_mean (mean.hpp): (q_mean (1, 4) xyzw, unique, relative_gap).");
  m.def(
      "check_key_times",
      [](const Arr& times, const std::string& who) {
        rotkit::check_key_times(times.data(), static_cast<std::size_t>(times.size()), who.c_str());
      },
      py::arg("times"), py::arg("who"),
      "check_key_times (spline.hpp): raises NonFiniteInput naming the first NaN or Inf key time, InvalidInput the "
      "first key time not after the one before; `who` starts the message.");
  py::class_<Spline>(m, "Spline")
      .def(py::init<const Arr&, const Arr&>(), py::arg("times"), py::arg("q"))
      .def("evaluate", &Spline::evaluate, py::arg("ts"), py::arg("order"))
      .def("power_coefficients", &Spline::power_coefficients,
           "RotationSpline::power_coefficients (spline.hpp): the segment cubics in powers of t - t_k, scipy's PPoly "
           "coefficients (4, n - 1, 3).");
  m.def(
      "align_vectors",
      [](const Arr& a, const Arr& b, const Arr& weights, bool exact_primary) {
        // The Python layer has checked the shapes as scipy does; the library checks the sizes.
        const std::vector<Eigen::Vector3d> va = vectors_of(a, "a"), vb = vectors_of(b, "b");
        const std::vector<double> w = doubles_of(weights);
        rotkit::AlignmentOptions<double> options;
        options.exact_primary = exact_primary;
        rotkit::Alignment<double> r;
        {
          py::gil_scoped_release nogil;
          r = rotkit::align_vectors(va, vb, w, options);
        }
        auto S = empty_out(3, 3);
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) S.mutable_data()[3 * i + j] = r.sensitivity(i, j);
        return py::make_tuple(quats_out({rotkit::UnitQuaternion<double>::from_rotation_matrix(r.R_AB)}), r.rssd,
                              r.has_sensitivity ? py::object(S) : py::none());
      },
      py::arg("a"), py::arg("b"), py::arg("weights"), py::arg("exact_primary") = false,
      "align_vectors (alignment.hpp): (q_AB (1, 4) xyzw, rssd, sensitivity (3, 3) or None in exact_primary mode).");
  m.def(
      "triad",
      [](const Arr& a, const Arr& b) {
        if (a.size() != 6 || b.size() != 6)
          throw rotkit::invalid_input("triad takes two vectors in each frame (shape (2, 3) each), got " +
                                      std::to_string(a.size()) + " and " + std::to_string(b.size()) + " values");
        const double *pa = a.data(), *pb = b.data();
        const std::array<Eigen::Vector3d, 2> va{Eigen::Vector3d(pa[0], pa[1], pa[2]), Eigen::Vector3d(pa[3], pa[4], pa[5])};
        const std::array<Eigen::Vector3d, 2> vb{Eigen::Vector3d(pb[0], pb[1], pb[2]), Eigen::Vector3d(pb[3], pb[4], pb[5])};
        return quats_out({rotkit::UnitQuaternion<double>::from_rotation_matrix(rotkit::triad<double>(va, vb))});
      },
      py::arg("a"), py::arg("b"), "triad (alignment.hpp): q_AB (1, 4) xyzw with R_AB b_B[0] ∥ a_A[0].");
  m.def(
      "shortest_rotation",
      [](const Arr& from, const Arr& to) {
        const std::size_t n = count(from, 3, "from_B");
        if (count(to, 3, "to_A") != n)
          throw rotkit::invalid_input("shortest_rotation needs as many to_A vectors as from_B vectors, got " +
                                      std::to_string(count(to, 3, "to_A")) + " and " + std::to_string(n));
        auto out = empty_out(n, 4);
        const double *pf = from.data(), *pt = to.data();
        Report r;
        {
          const ReleaseGil nogil(n);
          r = rotkit::batch::shortest_rotation(pf, pt, out.mutable_data(), QuatOrder::xyzw, n);
        }
        if (r.invalid) {  // the library's exception and message for the first refused element
          const std::size_t i = r.first_invalid;
          try {
            (void)rotkit::shortest_rotation(Eigen::Vector3d(pf[3 * i], pf[3 * i + 1], pf[3 * i + 2]),
                                            Eigen::Vector3d(pt[3 * i], pt[3 * i + 1], pt[3 * i + 2]));
          } catch (const rotkit::non_finite_input& e) {
            throw rotkit::non_finite_input("element " + std::to_string(i) + ": " + e.what());
          } catch (const rotkit::invalid_input& e) {
            throw rotkit::invalid_input("element " + std::to_string(i) + ": " + e.what());
          }
        }
        return py::object(out);
      },
      py::arg("from_B"), py::arg("to_A"),
      "batch::shortest_rotation per row: q_AB (n, 4) xyzw, canonical, taking from_B's direction onto to_A's.");
}

}  // namespace rotkit_python
