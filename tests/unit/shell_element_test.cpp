// Identities of the flat shell triangle (OPT + DKT): symmetry, positive semi-definiteness, exactly
// six zero-energy modes, and the patch tests (constant membrane strain, constant curvature) on
// distorted meshes.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "brash/fem/shell_element.h"

using namespace brash::fem;

namespace {
const ShellMaterial kSteel{2.1e11, 0.3, 7850.0};

int zero_modes(const Eigen::MatrixXd& K, double rel = 1e-9) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(K);
  const double top = es.eigenvalues().cwiseAbs().maxCoeff();
  int z = 0;
  for (int k = 0; k < K.rows(); ++k) {
    EXPECT_GT(es.eigenvalues()(k), -1e-10 * top) << "negative eigenvalue";
    if (std::abs(es.eigenvalues()(k)) < rel * top) ++z;
  }
  return z;
}
}  // namespace

TEST(ShellElement, FreeElementHasSixZeroEnergyModes) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::array<Vec3, 3> c{Vec3(u(rng), u(rng), u(rng)), Vec3(u(rng), u(rng), u(rng)),
                          Vec3(u(rng), u(rng), u(rng))};
    const ShellMatrices m = shell_triangle(c, 0.05, kSteel, MassKind::consistent);
    EXPECT_LT((m.stiffness - m.stiffness.transpose()).norm(), 1e-12 * m.stiffness.norm());
    EXPECT_EQ(zero_modes(m.stiffness), 6) << "trial " << trial;
    // Rigid translation and rotation give zero force: K·u_rigid = 0.
    const Vec3 t(u(rng), u(rng), u(rng)), w(u(rng), u(rng), u(rng));
    Eigen::Matrix<double, 18, 1> ur;
    for (int a = 0; a < 3; ++a) {
      ur.segment<3>(6 * a) = t + w.cross(c[a]);
      ur.segment<3>(6 * a + 3) = w;
    }
    EXPECT_LT((m.stiffness * ur).norm(), 1e-9 * m.stiffness.norm() * ur.norm());
    // Mass: symmetric positive definite, total translational mass ρhA per direction.
    const double area = 0.5 * (c[1] - c[0]).cross(c[2] - c[0]).norm();
    Eigen::Matrix<double, 18, 1> ex = Eigen::Matrix<double, 18, 1>::Zero();
    for (int a = 0; a < 3; ++a) ex(6 * a) = 1.0;
    EXPECT_NEAR(ex.dot(m.mass * ex), kSteel.density * 0.05 * area, 1e-9 * kSteel.density * 0.05 * area);
  }
}

namespace {
// A distorted patch: a square [0,1]² with one interior node moved off-centre, split into triangles.
struct Patch {
  std::vector<Eigen::Vector2d> p;
  std::vector<std::array<int, 3>> t;
};
Patch distorted_patch() {
  Patch s;
  s.p = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.37, 0.28}, {0.71, 0.41}, {0.62, 0.79}, {0.24, 0.66}};
  s.t = {{0, 1, 4}, {1, 5, 4}, {1, 2, 5}, {2, 6, 5}, {2, 3, 6},
         {3, 7, 6}, {3, 0, 7}, {0, 4, 7}, {4, 5, 7}, {5, 6, 7}};
  return s;
}
}  // namespace

// Membrane patch test: nodal displacements of a linear field u = a + B x (with the drilling
// rotation equal to the field's rotation) give exactly the constant strain in every element.
TEST(ShellElement, MembranePatchTestOnDistortedMesh) {
  const Patch s = distorted_patch();
  const double exx = 1e-3, eyy = -4e-4, gxy = 6e-4, rot = 2e-4;
  for (const auto& tri : s.t) {
    std::array<double, 3> x, y;
    Eigen::Matrix<double, 9, 1> u;
    for (int a = 0; a < 3; ++a) {
      x[a] = s.p[tri[a]].x();
      y[a] = s.p[tri[a]].y();
      u(3 * a) = exx * x[a] + (0.5 * gxy - rot) * y[a];
      u(3 * a + 1) = (0.5 * gxy + rot) * x[a] + eyy * y[a];
      u(3 * a + 2) = rot;
    }
    const Eigen::Vector3d eps = opt_mean_strain_matrix(x, y) * u;
    EXPECT_NEAR(eps(0), exx, 1e-15);
    EXPECT_NEAR(eps(1), eyy, 1e-15);
    EXPECT_NEAR(eps(2), gxy, 1e-15);
    // And the higher-order stiffness sees no deformation: K u = K_basic u.
    const Mat9 K = opt_membrane_stiffness(x, y, 0.01, kSteel);
    const Eigen::Matrix<double, 3, 9> B = opt_mean_strain_matrix(x, y);
    const double A = 0.5 * ((x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]));
    const double c = kSteel.youngs_modulus / (1 - 0.09);
    Eigen::Matrix3d D;
    D << c, 0.3 * c, 0, 0.3 * c, c, 0, 0, 0, 0.35 * c;
    const Eigen::Matrix<double, 9, 1> fb = A * 0.01 * B.transpose() * D * eps;
    EXPECT_LT((K * u - fb).norm(), 1e-9 * fb.norm());
  }
}

// Bending patch test: a quadratic deflection w = ½(κx x² + κy y²) + κxy xy/… with θx = ∂w/∂y,
// θy = −∂w/∂x at the nodes gives the constant curvature at every point of every element.
TEST(ShellElement, ConstantCurvaturePatchTestOnDistortedMesh) {
  const Patch s = distorted_patch();
  const double kx = 0.3, ky = -0.2, kxy = 0.15;  // w = ½kx x² + ½ky y² + ½kxy x y
  for (const auto& tri : s.t) {
    std::array<double, 3> x, y;
    Eigen::Matrix<double, 9, 1> u;
    for (int a = 0; a < 3; ++a) {
      x[a] = s.p[tri[a]].x();
      y[a] = s.p[tri[a]].y();
      const double wx = kx * x[a] + 0.5 * kxy * y[a], wy = ky * y[a] + 0.5 * kxy * x[a];
      u(3 * a) = 0.5 * kx * x[a] * x[a] + 0.5 * ky * y[a] * y[a] + 0.5 * kxy * x[a] * y[a];
      u(3 * a + 1) = wy;
      u(3 * a + 2) = -wx;
    }
    // βx = −w,x, βy = −w,y: κ = {βx,x, βy,y, βx,y + βy,x} = {−kx, −ky, −kxy}.
    for (const auto& pt : {std::array<double, 2>{0.2, 0.3}, std::array<double, 2>{0.6, 0.1},
                           std::array<double, 2>{1.0 / 3, 1.0 / 3}}) {
      const Eigen::Vector3d k = dkt_curvature_matrix(x, y, pt[0], pt[1]) * u;
      EXPECT_NEAR(k(0), -kx, 1e-12);
      EXPECT_NEAR(k(1), -ky, 1e-12);
      EXPECT_NEAR(k(2), -kxy, 1e-12);
    }
  }
}
