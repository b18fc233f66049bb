// Static shell benchmarks (docs/design/VERIFICATION.md "Shell: published benchmarks").
// - Square plate under uniform load q, side a, D = Et³/(12(1−ν²)): centre deflection
//   0.004062·qa⁴/D (hard simply supported) and 0.001265·qa⁴/D (clamped), Timoshenko &
//   Woinowsky-Krieger; within 1 % on a 16×16 mesh, the error falling with refinement. Mesh: each
//   square cell split by its diagonal from lower left to upper right (uniform pattern); nodal loads
//   qA/3 per triangle corner.
// - Pinched cylinder with rigid diaphragms (Belytschko et al. 1985): R = 300, L = 600, t = 3,
//   E = 3e6, ν = 0.3, unit loads; octant with symmetry; radial deflection under the load converging
//   toward 1.8248e-5 (8, 16, 32 elements per side), within 5 % on the finest, non-monotone steps ≤ 1 %.
#include <gtest/gtest.h>

#include <cmath>

#include "brash/fem/shell_model.h"
#include "brash/fem/static_solver.h"

using namespace brash::fem;

namespace {

// Structured grid of (n+1)² nodes mapped by `place(s, t)` for s, t in [0, 1], two triangles per cell.
template <class Place>
TriangleMesh grid(int n, Place place) {
  TriangleMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.nodes.push_back(place(double(i) / n, double(j) / n));
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

double square_plate(int n, bool clamped) {
  const double a = 1.0, t = 0.01, q = 1000.0;
  const ShellMaterial mat{2.1e11, 0.3, 7850.0};
  ShellModel model(grid(n, [&](double s, double r) { return Vec3(a * s, a * r, 0.0); }), t, mat);
  const auto& nodes = model.mesh().nodes;
  int centre = -1;
  for (int k = 0; k < int(nodes.size()); ++k) {
    const Vec3& p = nodes[k];
    if (std::abs(p.x() - 0.5) < 1e-9 && std::abs(p.y() - 0.5) < 1e-9) centre = k;
    const bool ex = std::abs(p.x()) < 1e-9 || std::abs(p.x() - a) < 1e-9;
    const bool ey = std::abs(p.y()) < 1e-9 || std::abs(p.y() - a) < 1e-9;
    if (!(ex || ey)) continue;
    for (int d : {0, 1, 2, 5}) model.fix(k, d);  // w; in-plane and drilling (decoupled in a flat plate)
    if (clamped) {
      model.fix(k, 3);
      model.fix(k, 4);
    } else {
      // Hard support: the rotation about the edge normal is held (the edge x = const has normal x:
      // θ_x = ∂w/∂y = 0 along it; the edge y = const: θ_y = −∂w/∂x = 0).
      if (ex) model.fix(k, 3);
      if (ey) model.fix(k, 4);
    }
  }
  model.assemble(MassKind::lumped);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(model.n_dof());
  for (const auto& tri : model.mesh().triangles) {
    const double area = 0.5 * (nodes[tri[1]] - nodes[tri[0]]).cross(nodes[tri[2]] - nodes[tri[0]]).norm();
    for (int c : tri) f(6 * c + 2) += q * area / 3.0;
  }
  StaticSolver solver(model.stiffness());
  const Eigen::VectorXd u = model.expand_to_full(solver.solve(model.restrict_to_free(f)));
  const double D = mat.youngs_modulus * t * t * t / (12.0 * (1 - 0.09));
  return u(6 * centre + 2) / (q * a * a * a * a / D);
}

}  // namespace

TEST(ShellStatic, SquarePlateSimplySupported) {
  const double ref = 0.004062;
  double prev_err = 1e9;
  for (int n : {4, 8, 16}) {
    const double c = square_plate(n, false);
    const double err = std::abs(c - ref) / ref;
    std::printf("simply supported %2d×%-2d: w·D/(qa⁴) = %.6f (error %.3f %%)\n", n, n, c, 100 * err);
    EXPECT_LT(err, prev_err * 1.0001) << "error must fall with refinement";
    prev_err = err;
    if (n == 16) {
      EXPECT_LT(err, 0.01);
    }
  }
}

TEST(ShellStatic, SquarePlateClamped) {
  const double ref = 0.001265;
  double prev_err = 1e9;
  for (int n : {4, 8, 16}) {
    const double c = square_plate(n, true);
    const double err = std::abs(c - ref) / ref;
    std::printf("clamped          %2d×%-2d: w·D/(qa⁴) = %.6f (error %.3f %%)\n", n, n, c, 100 * err);
    EXPECT_LT(err, prev_err * 1.0001) << "error must fall with refinement";
    prev_err = err;
    if (n == 16) {
      EXPECT_LT(err, 0.01);
    }
  }
}

namespace {
double pinched_cylinder(int n) {
  const double R = 300.0, L = 600.0, t = 3.0;
  const ShellMaterial mat{3.0e6, 0.3, 1.0};
  // Octant: φ ∈ [0, π/2], z ∈ [0, L/2]; z = 0 the diaphragm, z = L/2 the mid-length symmetry plane.
  ShellModel model(grid(n,
                        [&](double s, double r) {
                          const double phi = 0.5 * M_PI * s;
                          return Vec3(R * std::cos(phi), R * std::sin(phi), 0.5 * L * r);
                        }),
                   t, mat);
  const auto& nodes = model.mesh().nodes;
  int load = -1;
  for (int k = 0; k < int(nodes.size()); ++k) {
    const Vec3& p = nodes[k];
    if (std::abs(p.z()) < 1e-9) {  // rigid diaphragm: radial, circumferential and axial-rotation fixed
      model.fix(k, 0);
      model.fix(k, 1);
      model.fix(k, 5);
    }
    if (std::abs(p.z() - 0.5 * L) < 1e-9) {  // symmetry plane z = L/2
      model.fix(k, 2);
      model.fix(k, 3);
      model.fix(k, 4);
    }
    if (std::abs(p.y()) < 1e-9) {  // symmetry plane y = 0
      model.fix(k, 1);
      model.fix(k, 3);
      model.fix(k, 5);
    }
    if (std::abs(p.x()) < 1e-9) {  // symmetry plane x = 0
      model.fix(k, 0);
      model.fix(k, 4);
      model.fix(k, 5);
    }
    if (std::abs(p.y()) < 1e-9 && std::abs(p.z() - 0.5 * L) < 1e-9) load = k;
  }
  model.assemble(MassKind::lumped);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(model.n_dof());
  f(6 * load + 0) = -0.25;  // a quarter of the unit load, radially inward
  StaticSolver solver(model.stiffness());
  const Eigen::VectorXd u = model.expand_to_full(solver.solve(model.restrict_to_free(f)));
  return -u(6 * load + 0);
}
}  // namespace

TEST(ShellStatic, PinchedCylinderConverges) {
  const double ref = 1.8248e-5;
  double prev = 0.0;
  for (int n : {8, 16, 32}) {
    const double w = pinched_cylinder(n);
    std::printf("pinched cylinder %2d per side: w = %.5e (%.2f %% of the reference)\n", n, w, 100 * w / ref);
    if (prev > 0.0 && std::abs(w - ref) > std::abs(prev - ref)) {
      EXPECT_LT(std::abs(w - prev) / ref, 0.01) << "a non-monotone step larger than 1 %";
    }
    prev = w;
  }
  EXPECT_NEAR(prev, ref, 0.05 * ref);
}
