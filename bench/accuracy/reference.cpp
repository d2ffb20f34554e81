// rotkit accuracy report: the extended-precision reference (see reference.hpp).
#include "reference.hpp"

#include <cmath>

namespace rotkit_accuracy {

const Convention k_conventions[24] = {
    {{0, 1, 2}, true, "XYZ"},  {{1, 2, 0}, true, "YZX"},  {{2, 0, 1}, true, "ZXY"},
    {{0, 2, 1}, true, "XZY"},  {{2, 1, 0}, true, "ZYX"},  {{1, 0, 2}, true, "YXZ"},
    {{2, 0, 2}, true, "ZXZ"},  {{0, 1, 0}, true, "XYX"},  {{1, 2, 1}, true, "YZY"},
    {{2, 1, 2}, true, "ZYZ"},  {{0, 2, 0}, true, "XZX"},  {{1, 0, 1}, true, "YXY"},
    {{0, 1, 2}, false, "xyz"}, {{1, 2, 0}, false, "yzx"}, {{2, 0, 1}, false, "zxy"},
    {{0, 2, 1}, false, "xzy"}, {{2, 1, 0}, false, "zyx"}, {{1, 0, 2}, false, "yxz"},
    {{2, 0, 2}, false, "zxz"}, {{0, 1, 0}, false, "xyx"}, {{1, 2, 1}, false, "yzy"},
    {{2, 1, 2}, false, "zyz"}, {{0, 2, 0}, false, "xzx"}, {{1, 0, 1}, false, "yxy"},
};

Q3 euler_angles(const Convention& c, const QM& R) {
  // Intrinsic form R = R_i(α) R_j(β) R_l(γ), l = i (proper) or the remaining axis k.
  const int i = c.intrinsic ? c.a[0] : c.a[2];
  const int j = c.a[1];
  const int k = 3 - i - j;
  const quad e = ((j - i + 3) % 3 == 1) ? 1 : -1;
  const auto r = [&R](int row, int col) { return R[3 * row + col]; };
  quad al, be, ga;
  if (c.a[0] == c.a[2]) {
    be = atan2q(sqrtq(r(i, j) * r(i, j) + r(i, k) * r(i, k)), r(i, i));
    al = atan2q(r(j, i), -e * r(k, i));
    ga = atan2q(r(i, j), e * r(i, k));
  } else {
    be = atan2q(e * r(i, k), sqrtq(r(j, k) * r(j, k) + r(k, k) * r(k, k)));
    al = atan2q(-e * r(j, k), r(k, k));
    ga = atan2q(-e * r(i, j), r(i, i));
  }
  return c.intrinsic ? Q3{al, be, ga} : Q3{ga, be, al};
}

namespace {

quad det3(const QM& M) {
  return M[0] * (M[4] * M[8] - M[5] * M[7]) - M[1] * (M[3] * M[8] - M[5] * M[6]) +
         M[2] * (M[3] * M[7] - M[4] * M[6]);
}

// X⁻ᵀ = cofactor matrix / det.
QM inverse_transpose(const QM& M) {
  const quad d = det3(M);
  QM C;
  C[0] = (M[4] * M[8] - M[5] * M[7]) / d;
  C[1] = -(M[3] * M[8] - M[5] * M[6]) / d;
  C[2] = (M[3] * M[7] - M[4] * M[6]) / d;
  C[3] = -(M[1] * M[8] - M[2] * M[7]) / d;
  C[4] = (M[0] * M[8] - M[2] * M[6]) / d;
  C[5] = -(M[0] * M[7] - M[1] * M[6]) / d;
  C[6] = (M[1] * M[5] - M[2] * M[4]) / d;
  C[7] = -(M[0] * M[5] - M[2] * M[3]) / d;
  C[8] = (M[0] * M[4] - M[1] * M[3]) / d;
  return C;
}

quad frob(const QM& M) {
  quad s = 0;
  for (quad v : M) s += v * v;
  return sqrtq(s);
}

}  // namespace

QM polar_factor(const QM& M) {
  QM X = M;
  for (int it = 0; it < 60; ++it) {
    const QM Y = inverse_transpose(X);
    // Scaling (Higham): ζ = sqrt(‖X⁻¹‖_F / ‖X‖_F) speeds up far-from-orthogonal inputs; near
    // convergence ζ = 1 to quad precision and the iteration is the plain quadratic Newton.
    const quad z = sqrtq(frob(Y) / frob(X));
    QM N;
    quad change = 0;
    for (int n = 0; n < 9; ++n) {
      N[n] = (z * X[n] + Y[n] / z) / 2;
      change = fmaxq(change, qabs(N[n] - X[n]));
    }
    X = N;
    if (change < quad(1e-33)) break;
  }
  return X;
}

Q4 slerp(const Q4& a_in, const Q4& b_in, quad t) {
  Q4 a = a_in, b = b_in;
  const quad na = norm4(a), nb = norm4(b);
  for (int n = 0; n < 4; ++n) {
    a[n] /= na;
    b[n] /= nb;
  }
  const quad dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  if (dot < 0)
    for (auto& c : b) c = -c;
  const Q4 d = qmul(qconj(a), b);
  const quad s = sqrtq(d[1] * d[1] + d[2] * d[2] + d[3] * d[3]);
  if (s == 0) return a;
  const quad half = atan2q(s, d[0]);  // half the angle, in [0, π/2]
  const quad k = sinq(t * half) / s;
  const Q4 p{cosq(t * half), k * d[1], k * d[2], k * d[3]};
  return qmul(a, p);
}

double self_test() {
  std::uint64_t state = 0x243F6A8885A308D3ull;
  const auto uni = [&state]() {  // uniform in [0, 1), a fixed LCG (reference only)
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<quad>(state >> 11) / quad(9007199254740992.0);
  };
  quad worst = 0;
  for (int s = 0; s < 2000; ++s) {
    const Convention& c = k_conventions[s % 24];
    const bool proper = c.a[0] == c.a[2];
    Q3 ang{(2 * uni() - 1) * 3, 0, (2 * uni() - 1) * 3};
    ang[1] = proper ? quad(0.05) + uni() * 3 : (2 * uni() - 1) * quad(1.5);
    const QM R = euler_matrix(c, ang);
    const Q3 back = euler_angles(c, R);
    for (int n = 0; n < 3; ++n) worst = fmaxq(worst, qabs(angle_diff(back[n], ang[n])));
    const QM Rq = quat_matrix(euler_quat(c, ang));
    for (int n = 0; n < 9; ++n) worst = fmaxq(worst, qabs(Rq[n] - R[n]));
    const Q3 r{(2 * uni() - 1) * quad(1.8), (2 * uni() - 1) * quad(1.8), (2 * uni() - 1) * quad(1.8)};
    const QM Rr = rotvec_matrix(r), Rrq = quat_matrix(rotvec_quat(r));
    for (int n = 0; n < 9; ++n) worst = fmaxq(worst, qabs(Rr[n] - Rrq[n]));
    const Q3 rb = quat_rotvec(rotvec_quat(r));
    for (int n = 0; n < 3; ++n) worst = fmaxq(worst, qabs(rb[n] - r[n]));
    QM Rs = R;
    for (auto& v : Rs) v *= 2;
    const QM P = polar_factor(Rs);
    for (int n = 0; n < 9; ++n) worst = fmaxq(worst, qabs(P[n] - R[n]));
    worst = fmaxq(worst, rotation_angle_between(R, Rq));
  }
  return static_cast<double>(worst);
}

}  // namespace rotkit_accuracy
