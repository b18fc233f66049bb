// Flat shell triangle: OPT membrane + DKT bending (see shell_element.h for sources and numbering).
#include "brash/fem/shell_element.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace brash::fem {
namespace {

Eigen::Matrix3d plane_stress(const ShellMaterial& m) {
  const double c = m.youngs_modulus / (1.0 - m.poisson_ratio * m.poisson_ratio);
  Eigen::Matrix3d d;
  d << c, c * m.poisson_ratio, 0, c * m.poisson_ratio, c, 0, 0, 0, c * 0.5 * (1.0 - m.poisson_ratio);
  return d;
}

// Side projections x_ij = x_i − x_j (1-based corner names as in the papers).
struct Sides {
  double x12, x23, x31, y12, y23, y31;
  Sides(const std::array<double, 3>& x, const std::array<double, 3>& y)
      : x12(x[0] - x[1]),
        x23(x[1] - x[2]),
        x31(x[2] - x[0]),
        y12(y[0] - y[1]),
        y23(y[1] - y[2]),
        y31(y[2] - y[0]) {}
};

}  // namespace

TriangleFrame triangle_frame(const std::array<Vec3, 3>& c) {
  TriangleFrame f;
  const Vec3 a = c[1] - c[0], b = c[2] - c[0];
  const Vec3 e1 = a.normalized();
  const Vec3 e3 = a.cross(b).normalized();
  const Vec3 e2 = e3.cross(e1);
  f.R.row(0) = e1;
  f.R.row(1) = e2;
  f.R.row(2) = e3;
  for (int k = 0; k < 3; ++k) {
    f.x[k] = (c[k] - c[0]).dot(e1);
    f.y[k] = (c[k] - c[0]).dot(e2);
  }
  f.area = 0.5 * a.cross(b).norm();
  return f;
}

Eigen::Matrix<double, 3, 9> opt_mean_strain_matrix(const std::array<double, 3>& x,
                                                   const std::array<double, 3>& y) {
  // Felippa (2003) eq. (22): B = Lᵀ/V with the drilling parameter α_b = 3/2 (OPT).
  const Sides s(x, y);
  const double x21 = -s.x12, x32 = -s.x23, x13 = -s.x31, y21 = -s.y12, y32 = -s.y23, y13 = -s.y31;
  const double A2 = y21 * x13 - x21 * y13;  // 2A
  const double ab = 1.5;
  Eigen::Matrix<double, 3, 9> B;
  B << s.y23, 0, s.y23 * (y13 - y21) * ab / 6, s.y31, 0, s.y31 * (y21 - y32) * ab / 6, s.y12, 0,
      s.y12 * (y32 - y13) * ab / 6,  //
      0, x32, x32 * (s.x31 - s.x12) * ab / 6, 0, x13, x13 * (s.x12 - s.x23) * ab / 6, 0, x21,
      x21 * (s.x23 - s.x31) * ab / 6,  //
      x32, s.y23, (s.x31 * y13 - s.x12 * y21) * ab / 3, x13, s.y31, (s.x12 * y21 - s.x23 * y32) * ab / 3, x21,
      s.y12, (s.x23 * y32 - s.x31 * y13) * ab / 3;
  return B / A2;
}

Mat9 opt_membrane_stiffness(const std::array<double, 3>& x, const std::array<double, 3>& y, double h,
                            const ShellMaterial& m) {
  const Sides s(x, y);
  const double x21 = -s.x12, x32 = -s.x23, x13 = -s.x31, y21 = -s.y12, y32 = -s.y23, y13 = -s.y31;
  const double A = 0.5 * (y21 * x13 - x21 * y13);
  const Eigen::Matrix3d D = plane_stress(m);
  // Basic stiffness K_b = V·Bᵀ D B, V = A h.
  const Eigen::Matrix<double, 3, 9> B = opt_mean_strain_matrix(x, y);
  Mat9 K = (A * h) * B.transpose() * D * B;

  // Higher-order stiffness (Felippa 2003 eqs. 12, 16, 29, 32): K_h = T_θuᵀ K_θ T_θu,
  // K_θ = (3/4) β0 V (Q4ᵀ E_nat Q4 + Q5ᵀ E_nat Q5 + Q6ᵀ E_nat Q6), E_nat = Teᵀ E Te,
  // Q4 = (Q1+Q2)/2, Q5 = (Q2+Q3)/2, Q6 = (Q3+Q1)/2; OPT: β1…β9 = 1, 2, 1, 0, 1, −1, −1, −1, −2 and
  // β0 = max((1 − 4ν²)/2, 0.01).
  const double b[9] = {1, 2, 1, 0, 1, -1, -1, -1, -2};
  const double nu = m.poisson_ratio;
  const double beta0 = std::max(0.5 * (1.0 - 4.0 * nu * nu), 0.01);
  Eigen::Matrix<double, 3, 9> T = Eigen::Matrix<double, 3, 9>::Zero();
  for (int r = 0; r < 3; ++r) {
    T(r, 0) = x32;
    T(r, 1) = y32;
    T(r, 3) = x13;
    T(r, 4) = y13;
    T(r, 6) = x21;
    T(r, 7) = y21;
  }
  T /= 4.0 * A;
  T(0, 2) = 1.0;
  T(1, 5) = 1.0;
  T(2, 8) = 1.0;
  const double L21 = x21 * x21 + y21 * y21, L32 = x32 * x32 + y32 * y32, L13 = x13 * x13 + y13 * y13;
  Eigen::Matrix3d Te;
  Te.col(0) << s.y23 * y13 * L21, s.x23 * x13 * L21, (s.y23 * s.x31 + x32 * y13) * L21;
  Te.col(1) << s.y31 * y21 * L32, s.x31 * x21 * L32, (s.y31 * s.x12 + x13 * y21) * L32;
  Te.col(2) << s.y12 * y32 * L13, s.x12 * x32 * L13, (s.y12 * s.x23 + x21 * y32) * L13;
  Te /= 4.0 * A * A;
  const double rs[3] = {2.0 * A / (3.0 * L21), 2.0 * A / (3.0 * L32), 2.0 * A / (3.0 * L13)};
  auto q = [&](const int(&idx)[9]) {
    Eigen::Matrix3d Q;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) Q(r, c) = rs[r] * b[idx[3 * r + c] - 1];
    return Q;
  };
  const int i1[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  const int i2[9] = {9, 7, 8, 3, 1, 2, 6, 4, 5};
  const int i3[9] = {5, 6, 4, 8, 9, 7, 2, 3, 1};
  const Eigen::Matrix3d Q1 = q(i1), Q2 = q(i2), Q3 = q(i3);
  const Eigen::Matrix3d Q4 = 0.5 * (Q1 + Q2), Q5 = 0.5 * (Q2 + Q3), Q6 = 0.5 * (Q3 + Q1);
  const Eigen::Matrix3d Enat = Te.transpose() * D * Te;
  const Eigen::Matrix3d Kth =
      (0.75 * beta0 * A * h) *
      (Q4.transpose() * Enat * Q4 + Q5.transpose() * Enat * Q5 + Q6.transpose() * Enat * Q6);
  K += T.transpose() * Kth * T;
  return 0.5 * (K + K.transpose());
}

Eigen::Matrix<double, 3, 9> dkt_curvature_matrix(const std::array<double, 3>& x,
                                                 const std::array<double, 3>& y, double xi, double eta) {
  // Batoz, Bathe & Ho (1980), with k = 4, 5, 6 for the sides ij = 23, 31, 12.
  const Sides s(x, y);
  const double xs[3] = {s.x23, s.x31, s.x12}, ys[3] = {s.y23, s.y31, s.y12};
  double P[7], q[7], r[7], t[7];
  for (int k = 0; k < 3; ++k) {
    const double l2 = xs[k] * xs[k] + ys[k] * ys[k];
    P[4 + k] = -6.0 * xs[k] / l2;
    q[4 + k] = 3.0 * xs[k] * ys[k] / l2;
    r[4 + k] = 3.0 * ys[k] * ys[k] / l2;
    t[4 + k] = -6.0 * ys[k] / l2;
  }
  const double a = 1.0 - 2.0 * xi, c = 1.0 - 2.0 * eta;
  double Hxx[9] = {P[6] * a + (P[5] - P[6]) * eta,
                   q[6] * a - (q[5] + q[6]) * eta,
                   -4.0 + 6.0 * (xi + eta) + r[6] * a - eta * (r[5] + r[6]),
                   -P[6] * a + eta * (P[4] + P[6]),
                   q[6] * a - eta * (q[6] - q[4]),
                   -2.0 + 6.0 * xi + r[6] * a + eta * (r[4] - r[6]),
                   -eta * (P[5] + P[4]),
                   eta * (q[4] - q[5]),
                   -eta * (r[5] - r[4])};
  double Hyx[9] = {t[6] * a + eta * (t[5] - t[6]),
                   1.0 + r[6] * a - eta * (r[5] + r[6]),
                   -q[6] * a + eta * (q[5] + q[6]),
                   -t[6] * a + eta * (t[4] + t[6]),
                   -1.0 + r[6] * a + eta * (r[4] - r[6]),
                   -q[6] * a - eta * (q[4] - q[6]),
                   -eta * (t[4] + t[5]),
                   eta * (r[4] - r[5]),
                   -eta * (q[4] - q[5])};
  double Hxe[9] = {-P[5] * c - xi * (P[6] - P[5]),
                   q[5] * c - xi * (q[5] + q[6]),
                   -4.0 + 6.0 * (xi + eta) + r[5] * c - xi * (r[5] + r[6]),
                   xi * (P[4] + P[6]),
                   xi * (q[4] - q[6]),
                   -xi * (r[6] - r[4]),
                   P[5] * c - xi * (P[4] + P[5]),
                   q[5] * c + xi * (q[4] - q[5]),
                   -2.0 + 6.0 * eta + r[5] * c + xi * (r[4] - r[5])};
  double Hye[9] = {-t[5] * c - xi * (t[6] - t[5]),
                   1.0 + r[5] * c - xi * (r[5] + r[6]),
                   -q[5] * c + xi * (q[5] + q[6]),
                   xi * (t[4] + t[6]),
                   xi * (r[4] - r[6]),
                   -xi * (q[4] - q[6]),
                   t[5] * c - xi * (t[4] + t[5]),
                   -1.0 + r[5] * c + xi * (r[4] - r[5]),
                   -q[5] * c - xi * (q[4] - q[5])};
  const double A2 = s.x31 * s.y12 - s.x12 * s.y31;
  Eigen::Matrix<double, 3, 9> B;
  for (int j = 0; j < 9; ++j) {
    B(0, j) = s.y31 * Hxx[j] + s.y12 * Hxe[j];
    B(1, j) = -s.x31 * Hyx[j] - s.x12 * Hye[j];
    B(2, j) = -s.x31 * Hxx[j] - s.x12 * Hxe[j] + s.y31 * Hyx[j] + s.y12 * Hye[j];
  }
  return B / A2;
}

Mat9 dkt_bending_stiffness(const std::array<double, 3>& x, const std::array<double, 3>& y, double h,
                           const ShellMaterial& m) {
  const double A = 0.5 * ((x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]));
  const Eigen::Matrix3d D = plane_stress(m) * (h * h * h / 12.0);
  // The curvature is linear in (ξ, η): the three-point rule at (1/6, 1/6), (2/3, 1/6), (1/6, 2/3)
  // integrates BᵀDB exactly.
  const double pts[3][2] = {{1.0 / 6, 1.0 / 6}, {2.0 / 3, 1.0 / 6}, {1.0 / 6, 2.0 / 3}};
  Mat9 K = Mat9::Zero();
  for (const auto& p : pts) {
    const Eigen::Matrix<double, 3, 9> B = dkt_curvature_matrix(x, y, p[0], p[1]);
    K += (A / 3.0) * B.transpose() * D * B;
  }
  return 0.5 * (K + K.transpose());
}

ShellMatrices shell_triangle(const std::array<Vec3, 3>& corners, double h, const ShellMaterial& m,
                             MassKind kind) {
  const TriangleFrame f = triangle_frame(corners);
  const Mat9 Km = opt_membrane_stiffness(f.x, f.y, h, m);
  const Mat9 Kb = dkt_bending_stiffness(f.x, f.y, h, m);
  static constexpr int mem[3] = {0, 1, 5}, ben[3] = {2, 3, 4};
  Mat18 Kl = Mat18::Zero();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          Kl(6 * a + mem[i], 6 * b + mem[j]) += Km(3 * a + i, 3 * b + j);
          Kl(6 * a + ben[i], 6 * b + ben[j]) += Kb(3 * a + i, 3 * b + j);
        }
  Mat18 T = Mat18::Zero();
  for (int k = 0; k < 6; ++k) T.block<3, 3>(3 * k, 3 * k) = f.R;
  ShellMatrices out;
  out.stiffness = T.transpose() * Kl * T;
  out.stiffness = 0.5 * (out.stiffness + out.stiffness.transpose()).eval();

  // Mass (rotation invariant blocks, so the same in local and global axes).
  const double mt = m.density * h * f.area;
  const double ir = m.density * h * h * h / 12.0 * f.area / 3.0;
  out.mass.setZero();
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      const double mab =
          kind == MassKind::consistent ? mt / 12.0 * (a == b ? 2.0 : 1.0) : (a == b ? mt / 3.0 : 0.0);
      for (int c = 0; c < 3; ++c) out.mass(6 * a + c, 6 * b + c) = mab;
    }
    for (int c = 3; c < 6; ++c) out.mass(6 * a + c, 6 * a + c) = ir;
  }
  return out;
}

ShellResultants shell_resultants(const std::array<Vec3, 3>& corners, double h, const ShellMaterial& m,
                                 const Eigen::Matrix<double, 18, 1>& ug) {
  const TriangleFrame f = triangle_frame(corners);
  Eigen::Matrix<double, 9, 1> um, ub;
  for (int a = 0; a < 3; ++a) {
    const Vec3 t = f.R * ug.segment<3>(6 * a);
    const Vec3 r = f.R * ug.segment<3>(6 * a + 3);
    um.segment<3>(3 * a) << t.x(), t.y(), r.z();
    ub.segment<3>(3 * a) << t.z(), r.x(), r.y();
  }
  const Eigen::Matrix3d D = plane_stress(m);
  ShellResultants out;
  out.membrane = h * D * (opt_mean_strain_matrix(f.x, f.y) * um);
  out.bending = (h * h * h / 12.0) * D * (dkt_curvature_matrix(f.x, f.y, 1.0 / 3.0, 1.0 / 3.0) * ub);
  return out;
}

}  // namespace brash::fem
