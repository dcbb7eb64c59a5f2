#include "fem_planar.hpp"

#include <cmath>
#include <limits>

namespace softafford::fem {

namespace {

constexpr int kInPlane[4] = {0, 1, 3, 4};  // 2D vec index -> 3D vec index (column-major)
constexpr int kOutOfPlane = 8;             // (2, 2)

Matrix3 embed(const Matrix2& F, double stretch) {
  Matrix3 F3 = Matrix3::Zero();
  F3.topLeftCorner<2, 2>() = F;
  F3(2, 2) = stretch;
  return F3;
}

void reduce(const StressResponse3& r3, bool condense, StressResponse2& out) {
  out.energy = r3.energy;
  out.stress = r3.stress.topLeftCorner<2, 2>();
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) out.tangent(a, b) = r3.tangent(kInPlane[a], kInPlane[b]);
  if (condense) {
    const double c33 = r3.tangent(kOutOfPlane, kOutOfPlane);
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        out.tangent(a, b) -=
            r3.tangent(kInPlane[a], kOutOfPlane) * r3.tangent(kOutOfPlane, kInPlane[b]) / c33;
  }
}

bool failed(StressResponse2& out) {
  out.energy = std::numeric_limits<double>::infinity();
  return false;
}

}  // namespace

const char* planeModeName(PlaneMode mode) {
  return kPlaneModes.name(mode).data();  // a string literal of the table
}

bool evaluateMaterial2(MaterialLaw law, const Lame& lame, PlaneMode mode, const Matrix2& F,
                       bool want_tangent, StressResponse2& out) {
  StressResponse3 r3;
  if (mode == PlaneMode::Strain) {
    if (!evaluateMaterial3(law, lame, embed(F, 1.0), want_tangent, r3)) return failed(out);
    reduce(r3, false, out);
    out.out_of_plane_stretch = 1.0;
    return true;
  }
  // Plane stress: Newton on s = F33 for P33(s) = 0 (P33 is increasing in s for every law).
  const double stress_scale = lame.mu + std::abs(lame.lambda);
  double s = 1.0;
  bool converged = false;
  for (int iteration = 0; iteration < 50; ++iteration) {
    if (!evaluateMaterial3(law, lame, embed(F, s), true, r3)) return failed(out);
    const double p33 = r3.stress(2, 2);
    const double c33 = r3.tangent(kOutOfPlane, kOutOfPlane);
    if (!(c33 > 0.0)) return failed(out);
    if (std::abs(p33) <= 1e-14 * (stress_scale + r3.stress.norm())) {
      converged = true;
      break;
    }
    double next = s - p33 / c33;
    if (next <= 0.0) next = 0.5 * s;  // stay in J > 0
    s = next;
  }
  if (!converged) return failed(out);
  reduce(r3, true, out);
  out.out_of_plane_stretch = s;
  return true;
}

}  // namespace softafford::fem
