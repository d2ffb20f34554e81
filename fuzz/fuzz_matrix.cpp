// libFuzzer target: checked matrix construction and the nearest-rotation repair
// (RotationMatrix(M), is_valid, measure, nearest; CONVENTIONS §1, §6).
//
// Input: a mode byte, then raw doubles. Mode 0: nine arbitrary bit patterns. Mode 1: a
// rotation (from a normalized arbitrary quaternion) plus noise of size 2^-k·[−1, 1] per
// entry, k in 0..63 (defects from ~1 down to ~1e-19, both sides of the 128-eps tolerance).
// Mode 2: a rotation made bad on purpose: a column negated (reflection), zeroed or copied
// (rank-deficient), or scaled.
// Invariants:
//  - RotationMatrix(M) accepts exactly when an independent long double check says M is
//    finite, max|MᵀM − I| <= 128 eps and det > 0 (a 10% band around the tolerance is left
//    to rounding); accepted matrices are stored bit for bit; is_valid agrees with the
//    constructor; rejections are not_a_rotation with the measured defect in the message.
//  - nearest(M) throws not_a_rotation only for non-finite, (near) rank-deficient or det < 0
//    input, and otherwise returns a rotation Q that is the orthogonal polar factor of M:
//    QᵀM is symmetric positive semidefinite (backward-stable check, to 64 eps·‖M‖).
//    For a rotation plus small noise E, ‖Q − R‖ <= 2‖E‖ + 64 eps.
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "fuzz_common.hpp"

using fuzz::eps;
using fuzz::ld;

namespace {

Eigen::Matrix3d some_rotation(fuzz::Reader& in) {
  const double w = in.raw_double(), x = in.raw_double(), y = in.raw_double(), z = in.raw_double();
  rotkit::UnitQuaterniond q;
  fuzz::attempt([&] { q = rotkit::UnitQuaterniond::from_wxyz_normalized(w, x, y, z); });
  return q.to_rotation_matrix().matrix();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::Reader in(data, size);
  const int mode = in.byte() % 3;
  Eigen::Matrix3d M, R0 = Eigen::Matrix3d::Identity();
  ld noise = -1;  // Frobenius norm of the noise in mode 1
  if (mode == 0) {
    M = in.raw_mat3();
  } else if (mode == 1) {
    R0 = some_rotation(in);
    const int k = in.byte() % 64;
    Eigen::Matrix3d E;
    for (int i = 0; i < 9; ++i) E(i) = std::ldexp(in.unit_noise(), -k);
    M = R0 + E;
    noise = fuzz::mdist(M, R0);
  } else {
    R0 = some_rotation(in);
    M = R0;
    const int col = in.byte() % 3, what = in.byte() % 4;
    const double s = in.raw_double();
    if (what == 0) M.col(col) = -M.col(col);
    if (what == 1) M.col(col).setZero();
    if (what == 2) M.col(col) = M.col((col + 1) % 3);
    if (what == 3) M.col(col) *= s;
  }

  // --- checked construction -------------------------------------------------------------
  const bool fin = fuzz::finite(M);
  const ld defect = fin ? fuzz::orthonormality_defect(M) : ld(INFINITY);
  const ld tol = 128 * eps;
  const bool clearly_ok = fin && defect <= 0.9L * tol && fuzz::det(M) > 0;
  const bool clearly_bad = !fin || defect > 1.1L * tol || !(fuzz::det(M) > 0);
  bool accepted = false;
  try {
    const rotkit::RotationMatrixd R(M);
    accepted = true;
    fuzz::require(!clearly_bad, "checked constructor accepted a non-rotation", fuzz::show(M));
    fuzz::require((R.matrix().array() == M.array()).all(), "checked constructor changed the matrix");
  } catch (const rotkit::not_a_rotation& e) {
    const std::string m = e.what();
    fuzz::require(!clearly_ok, "checked constructor rejected a rotation", fuzz::show(M) + "\n" + m);
    fuzz::require(m.rfind("rotkit::RotationMatrix: ", 0) == 0, "message does not name the constructor", m);
    if (!fin) {
      fuzz::require(m.find("NaN or Inf") != std::string::npos, "non-finite rejection message", m);
    } else if (defect > 1.1L * tol) {
      const double measured = rotkit::RotationMatrixd::measure(M).orthonormality;
      fuzz::require(m.find("max|RᵀR − I| = " + fuzz::num(measured)) != std::string::npos,
                    "message lacks the measured defect", m);
      fuzz::require(m.find("nearest()") != std::string::npos, "message lacks the remedy", m);
    } else if (defect <= 0.9L * tol) {
      fuzz::require(m.find("reflection") != std::string::npos, "det<0 message", m);
    }
  } catch (...) {
    fuzz::check_documented_exception();
    fuzz::fail("checked constructor threw a rotkit exception other than not_a_rotation");
  }
  fuzz::require(rotkit::RotationMatrixd::is_valid(M) == accepted, "is_valid disagrees with the constructor",
                fuzz::show(M));

  // --- nearest ----------------------------------------------------------------------------
  // Independent classification with a long double SVD of M scaled to max|m_ij| = 1.
  bool must_throw = !fin, may_throw = !fin;
  ld smax = 0, smin = 0, dM = 0, scale = 0;
  if (fin) {
    scale = M.cwiseAbs().maxCoeff();
    if (scale == 0) {
      must_throw = may_throw = true;
    } else {
      int e = 0;
      std::frexp(static_cast<double>(scale), &e);
      const Eigen::Matrix<ld, 3, 3> Ms = M.cast<ld>() * std::ldexp(1.0L, -e);
      Eigen::JacobiSVD<Eigen::Matrix<ld, 3, 3>> svd(Ms, Eigen::ComputeFullU | Eigen::ComputeFullV);
      smax = svd.singularValues()[0];
      smin = svd.singularValues()[2];
      // det of the scaled matrix with the sign of det U · det V (reliable where det itself
      // is below its rounding error).
      const ld sign = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
      dM = sign * svd.singularValues().prod();
      const ld rank_tol = 16 * eps;
      must_throw = smin <= 0.5L * rank_tol * smax || dM < 0;
      may_throw = smin <= 2 * rank_tol * smax || dM <= 0;
      // A subnormal-scale matrix loses relative precision in double, so let double and
      // long double disagree there.
      if (scale < 1e-290) may_throw = true;
    }
  }
  try {
    const rotkit::RotationMatrixd Q = rotkit::RotationMatrixd::nearest(M);
    fuzz::require(!must_throw, "nearest returned a rotation for an input it must refuse", fuzz::show(M));
    fuzz::check_rotation(Q, "nearest() result is not a rotation", 16 * eps);
    // Q is the polar factor: S = QᵀM symmetric positive semidefinite (scaled to ‖M‖max = 1).
    int e = 0;
    std::frexp(static_cast<double>(scale), &e);
    const Eigen::Matrix<ld, 3, 3> S = Q.matrix().cast<ld>().transpose() * (M.cast<ld>() * std::ldexp(1.0L, -e));
    const ld asym = (S - S.transpose()).cwiseAbs().maxCoeff();
    fuzz::require(asym <= 64 * eps, "nearest() is not the polar factor: QᵀM not symmetric",
                  fuzz::show(M) + " asym " + fuzz::num(double(asym)));
    const Eigen::Matrix3d Ssym = ((S + S.transpose()) / 2).cast<double>();
    const double lmin = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(Ssym).eigenvalues()[0];
    fuzz::require(lmin >= -64 * eps, "nearest() is not the polar factor: QᵀM not positive semidefinite",
                  fuzz::show(M) + " lambda_min " + fuzz::num(lmin));
    if (noise >= 0 && noise < 0.05L) {
      fuzz::require(fuzz::mdist(Q.matrix(), R0) <= 2 * noise + 64 * eps, "nearest(R + E) is far from R",
                    fuzz::show(M));
    }
    if (accepted) {
      fuzz::require(fuzz::mdist(Q.matrix(), M) <= 4 * defect + 32 * eps, "nearest moved a valid rotation",
                    fuzz::show(M));
    }
  } catch (const rotkit::not_a_rotation& e) {
    fuzz::require(may_throw, "nearest refused a full-rank, positive-determinant matrix",
                  fuzz::show(M) + "\n" + e.what() + "\nsmin/smax " + fuzz::num(double(smin / smax)) + " det " +
                      fuzz::num(double(dM)));
    const std::string m = e.what();
    fuzz::require(m.rfind("rotkit::RotationMatrix::nearest: ", 0) == 0, "nearest message prefix", m);
  } catch (...) {
    fuzz::check_documented_exception();
    fuzz::fail("nearest threw a rotkit exception other than not_a_rotation");
  }
  return 0;
}
