// The batched (SIMD across elements) tet kernels against the element-by-element ones: the
// Jacobi eigensolver lane by lane, and the projections, energies and Hessian blocks of whole
// tet groups, on every SIMD path this CPU has, to 1e-12.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include "batched_eigen3.hpp"
#include "batched_polar3.hpp"
#include "batched_volume_spectrum3.hpp"
#include "constraint_group.hpp"
#include "mesh_constraints.hpp"
#include "rotation_kernels.hpp"
#include "softafford/mesh_io.hpp"
#include "volume_spectrum.hpp"

namespace softafford::pd {
namespace {

std::vector<SimdPath> batchedPaths() {
  std::vector<SimdPath> paths;
  for (SimdPath p : {SimdPath::Generic, SimdPath::Avx2, SimdPath::Avx512})
    if (simdPathAvailable(p)) paths.push_back(p);
  return paths;
}

// Restores the process-wide path when a test ends.
struct PathGuard {
  SimdPath saved = elementSimdPath();
  ~PathGuard() { setElementSimdPath(saved); }
};

Mat3 randomSymmetric(std::mt19937& rng, double amplitude) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mat3 S = Mat3::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = r; c < 3; ++c) S(r, c) = S(c, r) = S(r, c) + amplitude * u(rng);
  return S;
}

TEST(PdSimd, TheGenericPathIsAlwaysThereAndOffCannotRunABatch) {
  EXPECT_TRUE(simdPathAvailable(SimdPath::Generic));
  EXPECT_NE(bestSimdPath(), SimdPath::Off);
  Eigen3Batch batch{};
  EXPECT_THROW(symmetricEigen3Batch(SimdPath::Off, 1, batch), std::invalid_argument);
  EXPECT_THROW(symmetricEigen3Batch(SimdPath::Generic, kSimdBatch + 1, batch),
               std::invalid_argument);
}

// Each lane equals symmetricEigen3 from the same warm start: random matrices from random and
// from nearby warm starts, the rest state S = I, a double eigenvalue and zero; full and
// partial batches.
TEST(PdSimd, BatchedJacobiEqualsTheScalarSolverLaneByLane) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Mat3> matrices;
  std::vector<Eigen::Quaterniond> warms;
  for (int k = 0; k < 40; ++k) {
    matrices.push_back(randomSymmetric(rng, 0.5));
    warms.push_back(Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized());
  }
  // nearby warm starts: the eigenvectors of a slightly different matrix
  for (int k = 0; k < 8; ++k) {
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    Mat3 V;
    Eigen::Vector3d lambda;
    symmetricEigen3(matrices[k], q, V, lambda);
    Mat3 dS = randomSymmetric(rng, 1e-3) - Mat3::Identity();
    matrices.push_back(matrices[k] + dS);
    warms.push_back(q);
  }
  matrices.push_back(Mat3::Identity());
  matrices.push_back(Eigen::Vector3d(1.0, 1.0, 2.0).asDiagonal().toDenseMatrix());
  matrices.push_back(Mat3::Zero());
  for (int k = 0; k < 3; ++k)
    warms.push_back(
        Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())));
  const int count = static_cast<int>(matrices.size());
  ASSERT_EQ(count % kSimdBatch, 3);  // the last batch is partial
  for (SimdPath path : batchedPaths()) {
    double worst = 0.0;
    for (int begin = 0; begin < count; begin += kSimdBatch) {
      const int lanes = std::min(kSimdBatch, count - begin);
      Eigen3Batch batch;
      for (int l = 0; l < lanes; ++l) {
        const Mat3 V0 = warms[begin + l].normalized().toRotationMatrix();
        for (int e = 0; e < 9; ++e) {
          batch.S[e][l] = matrices[begin + l](e / 3, e % 3);
          batch.V[e][l] = V0(e / 3, e % 3);
        }
      }
      symmetricEigen3Batch(path, lanes, batch);
      for (int l = 0; l < lanes; ++l) {
        Eigen::Quaterniond q = warms[begin + l];
        Mat3 V;
        Eigen::Vector3d lambda;
        const bool converged = symmetricEigen3(matrices[begin + l], q, V, lambda);
        EXPECT_EQ(batch.converged[l] != 0, converged) << simdPathName(path) << " " << begin + l;
        for (int e = 0; e < 9; ++e)
          worst = std::max(worst, std::abs(batch.V[e][l] - V(e / 3, e % 3)));
        for (int k = 0; k < 3; ++k)
          worst = std::max(worst, std::abs(batch.lambda[k][l] - lambda(k)));
      }
    }
    // measured: 4.6e-15 (generic, avx2), 6.6e-15 (avx512): the same rotations, but V^T S V
    // and the norms are summed in another order than Eigen's
    EXPECT_LT(worst, 1e-12) << simdPathName(path);
  }
}

// Each lane equals polarRotation3 from the same warm start (R and the updated quaternion):
// random F with a rigid rotation, from the identity and from nearby warm starts, an inverted
// F, F = 0; a warm start so far off that tr(R^T F) <= 0 is reported unconverged (the caller
// then uses polarRotation3 with its SVD fallback).
TEST(PdSimd, BatchedPolarRotationEqualsTheScalarOneLaneByLane) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Mat3> matrices;
  std::vector<Eigen::Quaterniond> warms;
  for (int k = 0; k < 30; ++k) {
    Mat3 F = Mat3::Identity();
    for (int e = 0; e < 9; ++e) F(e / 3, e % 3) += 0.4 * u(rng);
    const Eigen::Quaterniond rigid =
        Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    F = rigid.toRotationMatrix() * F;
    matrices.push_back(F);
    // from the identity (cold), or from a nearby rotation (warm, not normalised)
    warms.push_back(
        k % 2 == 0 ? Eigen::Quaterniond::Identity()
                   : Eigen::Quaterniond(rigid.coeffs() * 1.3 +
                                        0.05 * Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng))));
  }
  Mat3 inverted = Eigen::Vector3d(1.1, 0.9, -0.2).asDiagonal();
  matrices.push_back(inverted);
  warms.push_back(Eigen::Quaterniond::Identity());
  matrices.push_back(Mat3::Zero());
  warms.push_back(Eigen::Quaterniond::Identity());
  matrices.push_back(Mat3::Identity());  // warm start: a half turn, tr(R^T F) = -1
  warms.push_back(Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0));
  const int count = static_cast<int>(matrices.size());
  ASSERT_EQ(count % kSimdBatch, 1);  // the last batch is partial
  for (SimdPath path : batchedPaths()) {
    double worst = 0.0;
    int unconverged = 0;
    for (int begin = 0; begin < count; begin += kSimdBatch) {
      const int lanes = std::min(kSimdBatch, count - begin);
      Polar3Batch batch;
      for (int l = 0; l < lanes; ++l) {
        for (int e = 0; e < 9; ++e) batch.F[e][l] = matrices[begin + l](e / 3, e % 3);
        const Eigen::Quaterniond& q = warms[begin + l];
        batch.q[0][l] = q.w();
        batch.q[1][l] = q.x();
        batch.q[2][l] = q.y();
        batch.q[3][l] = q.z();
      }
      polarRotation3Batch(path, lanes, batch);
      for (int l = 0; l < lanes; ++l) {
        // polarRotation3 goes to its SVD where the warm start is so far off that
        // tr(R0^T F) <= 0 (here the cold starts from the identity under large rigid
        // rotations, and the half turn); everywhere else Newton converges.
        const Mat3& F = matrices[begin + l];
        const Mat3 R0 = warms[begin + l].normalized().toRotationMatrix();
        const bool far = F.norm() > 0.0 && (R0.transpose() * F).trace() <= 0.0;
        EXPECT_EQ(batch.converged[l] == 0, far) << simdPathName(path) << " " << begin + l;
        if (!batch.converged[l]) {
          ++unconverged;
          continue;
        }
        Eigen::Quaterniond q = warms[begin + l];
        const Mat3 R = polarRotation3(matrices[begin + l], q);
        for (int e = 0; e < 9; ++e)
          worst = std::max(worst, std::abs(batch.R[e][l] - R(e / 3, e % 3)));
        worst = std::max({worst, std::abs(batch.q[0][l] - q.w()), std::abs(batch.q[1][l] - q.x()),
                          std::abs(batch.q[2][l] - q.y()), std::abs(batch.q[3][l] - q.z())});
      }
    }
    EXPECT_GE(unconverged, 1) << simdPathName(path);  // the half turn at least
    EXPECT_LT(unconverged, count / 2) << simdPathName(path);
    EXPECT_LT(worst, 1e-12) << simdPathName(path);  // measured: 6.7e-16 (avx512: 8.9e-16)
  }
}

struct GroupOutput {
  double energy = 0.0;
  Eigen::MatrixXd P;
  std::vector<double> H;  // per element, (NN d)^2
};

GroupOutput evaluate(ConstraintGroup& g, const Eigen::MatrixXd& X) {
  GroupOutput out;
  out.P.resize(g.count() * g.cols, 3);
  out.energy = projectGroup(g, X, &out.P, 0, 1);
  const int block = g.nodes_per * 3 * g.nodes_per * 3;
  out.H.assign(static_cast<size_t>(g.count()) * block, 0.0);
  std::vector<int> all(g.count());
  for (int i = 0; i < g.count(); ++i) all[i] = i;
  hessianCorrections(g, X, all, 1, [&](int i, const double* Hv) {
    std::copy(Hv, Hv + block, out.H.begin() + static_cast<size_t>(i) * block);
  });
  return out;
}

// Each lane of the batched volume spectrum equals volumeSpectrum<3> (and spectralDerivative's
// pair coefficients): random signed stretches up to det 10 (half of them below half the
// product, where lanes take exactVolumeSpectrumLane), equality and band ranges, full and
// partial batches.
TEST(PdSimd, BatchedVolumeSpectrumEqualsTheScalarOneLaneByLane) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(std::log(0.05), std::log(5.0)), v(0.0, 1.0);
  const int kPairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (SimdPath path : batchedPaths()) {
    double worst = 0.0;
    int exact_lanes = 0;
    for (auto [lo, hi] : {std::pair{1.0, 1.0}, std::pair{0.9, 1.1}})
      for (int batch_index = 0; batch_index < 400; ++batch_index) {
        const int lanes = batch_index % 5 == 4 ? 3 : kSimdBatch;
        VolumeSpectrum3Batch b;
        b.lo = lo;
        b.hi = hi;
        Eigen::Vector3d s[kSimdBatch];
        for (int l = 0; l < lanes; ++l) {
          for (int k = 0; k < 3; ++k) s[l](k) = std::exp(u(rng));
          if (v(rng) < 0.3) s[l](1) = s[l](0);
          if (v(rng) < 0.1) s[l](2) = -s[l](2);  // inverted
          for (int k = 0; k < 3; ++k) b.s[k][l] = s[l](k);
        }
        volumeSpectrum3Batch(path, lanes, b);
        for (int l = 0; l < lanes; ++l) {
          const VolumeSpectrum<3> want = volumeSpectrum<3>(s[l], lo, hi, true);
          if (!want.active) continue;
          exact_lanes += !plusRootsAreExact(want.s.prod(), std::clamp(s[l].prod(), lo, hi));
          const double scale = want.Jh.cwiseAbs().maxCoeff() + want.h.cwiseAbs().maxCoeff();
          for (int k = 0; k < 3; ++k) {
            worst = std::max(worst, std::abs(b.h[k][l] - want.h(k)) / scale);
            worst = std::max(worst, std::abs(b.r[k][l] - want.r(k)) / scale);
            for (int j = 0; j < 3; ++j)
              worst = std::max(worst, std::abs(b.Jh[k * 3 + j][l] - want.Jh(k, j)) / scale);
            const int i = kPairs[k][0], j = kPairs[k][1];
            const double csym = pairSymmetric(want.s(i), want.s(j), want.r(i), want.r(j));
            worst = std::max(worst, std::abs(b.csym[k][l] - csym) / std::max(std::abs(csym), 1.0));
          }
        }
      }
    std::printf("%s: %d lanes below half the product, worst relative difference %.2e\n",
                simdPathName(path), exact_lanes, worst);
    EXPECT_GT(exact_lanes, 500) << simdPathName(path);
    EXPECT_LT(worst, 1e-12) << simdPathName(path);  // measured 0 (avx512: 1.1e-15)
  }
}

// Whole tet groups (strain + volume fused, as the plugin builds them; volume alone; strain
// alone; equality and band ranges), at two deformed states in turn so that the warm starts of the
// second come from the first: the batched paths give the element-by-element projections, energies
// and Hessian blocks.
TEST(PdSimd, BatchedTetKernelsEqualTheElementByElementOnes) {
  PathGuard guard;
  const Mesh mesh = makeBox(0.03, 0.03, 0.03, 0.01);  // 162 tets
  MaterialSettings material;
  material.youngs_modulus = 1e4;
  material.poisson_ratio = 0.4;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = mesh.nodeCount();
  std::vector<Eigen::MatrixXd> states;
  // A stretch of 2% (det F ~ 1.06, outside the band [0.97, 1.05]) and nodal noise of 3-5% of
  // the element size (some elements inside the band). Far stronger deformations (25%, det F
  // ~ 3 against the range's 1.05) put the volume projection's multiplier near its pole, where
  // the element-by-element kernel itself changes by 1e-10 relative when its warm start
  // changes in the last bit: no path can be compared to 1e-12 there.
  for (double amplitude : {3e-4, 5e-4}) {
    Eigen::MatrixXd X(n, 3);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) X(i, k) = mesh.rest(3 * i + k) * 1.02 + amplitude * u(rng);
    states.push_back(X);
  }
  for (const auto& [lo, hi] : {std::pair{1.0, 1.0}, std::pair{0.97, 1.05}})
    for (const char* terms : {"fused", "volume", "rotation"}) {
      material.volume_min = lo;
      material.volume_max = hi;
      ConstraintGroup group = buildMeshConstraints(mesh, material).groups.at(0);
      ASSERT_EQ(group.cols, 3);
      ASSERT_FALSE(group.volume_weight.empty());
      if (std::string(terms) != "fused") group.volume_weight.clear();
      if (std::string(terms) == "volume") group.kind = ProjectionKind::Volume;
      if (lo < hi) {  // the band case has elements on both sides of the band
        int inside = 0;
        for (int i = 0; i < group.count(); ++i) {
          const Eigen::Map<const Eigen::Matrix<double, 4, 3>> G(group.gOf(i));
          Eigen::Matrix<double, 4, 3> Xe;
          for (int a = 0; a < 4; ++a) Xe.row(a) = states[1].row(group.nodesOf(i)[a]);
          const double det = (Xe.transpose() * G).determinant();
          inside += det >= lo && det <= hi;
        }
        EXPECT_GT(inside, 0);
        EXPECT_LT(inside, group.count());
      }
      setElementSimdPath(SimdPath::Off);
      ConstraintGroup scalar = group;
      std::vector<GroupOutput> expected;
      for (const Eigen::MatrixXd& X : states) expected.push_back(evaluate(scalar, X));
      for (SimdPath path : batchedPaths()) {
        setElementSimdPath(path);
        ConstraintGroup batched = group;
        for (size_t s = 0; s < states.size(); ++s) {
          const GroupOutput got = evaluate(batched, states[s]);
          const GroupOutput& want = expected[s];
          const std::string what = std::string(simdPathName(path)) + " " + terms + " range " +
                                   std::to_string(lo) + " state " + std::to_string(s);
          EXPECT_GT(want.energy, 0.0) << what;
          EXPECT_NEAR(got.energy, want.energy, 1e-12 * want.energy) << what;
          EXPECT_LT((got.P - want.P).cwiseAbs().maxCoeff(), 1e-12) << what;
          double scale = 0.0, diff = 0.0;
          for (size_t k = 0; k < want.H.size(); ++k) {
            scale = std::max(scale, std::abs(want.H[k]));
            diff = std::max(diff, std::abs(got.H[k] - want.H[k]));
          }
          EXPECT_GT(scale, 0.0) << what;
          // measured: <= 1.4e-15 for P and the energy, 1.5e-15 for H (tet_hessian_batch)
          EXPECT_LT(diff, 1e-12 * scale) << what;
        }
      }
    }
}

}  // namespace
}  // namespace softafford::pd
