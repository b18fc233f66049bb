#pragma once
// Flat facet shell triangle, 6 DOF per node (docs/design/PHYSICS.md §2):
//   membrane: OPT, the optimal ANDES membrane triangle with drilling rotations
//             (Felippa 2003, Comput. Methods Appl. Mech. Engrg. 192:2125–2168);
//   bending:  DKT, the discrete Kirchhoff triangle (Batoz, Bathe & Ho 1980, IJNME 15:1771–1812).
//
//        3                 local frame: e1 along 1→2, e3 = normal (right hand, 1-2-3
//        |\                counter-clockwise seen from +e3), e2 = e3 × e1.
//        | \               DOF per node a (local and global): 6a + {0: u, 1: v, 2: w,
//        |  \                                                3: θx, 4: θy, 5: θz}
//        1---2             membrane DOF (u, v, θz); bending DOF (w, θx, θy) with θx = ∂w/∂y,
//                          θy = −∂w/∂x (right-hand rotations about the local axes).
//
// Mass: "consistent" = linear interpolation of u, v and w over the triangle (the three-node
// consistent mass ρhA/12·(1 + δ_ab) for each translation; the transverse interpolation is linear, not
// the cubic of the stiffness) with rotary inertia ρh³/12·A/3 lumped at the nodes; "lumped" = ρhA/3 per
// translation and the same rotary inertia (drilling included), diagonal in any frame.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace brash::fem {

using Vec3 = Eigen::Vector3d;
using Mat18 = Eigen::Matrix<double, 18, 18>;
using Mat9 = Eigen::Matrix<double, 9, 9>;

struct ShellMaterial {
  double youngs_modulus = 0.0;
  double poisson_ratio = 0.0;
  double density = 0.0;
};

enum class MassKind { consistent, lumped };

// Local frame of a triangle: rows of R are e1, e2, e3; xy are the local 2-D corner coordinates.
struct TriangleFrame {
  Eigen::Matrix3d R;
  std::array<double, 3> x{}, y{};
  double area = 0.0;
};
TriangleFrame triangle_frame(const std::array<Vec3, 3>& corners);

// OPT membrane stiffness (9×9, DOF per node u, v, θz) of a triangle in its plane.
Mat9 opt_membrane_stiffness(const std::array<double, 3>& x, const std::array<double, 3>& y, double thickness,
                            const ShellMaterial& m);
// DKT bending stiffness (9×9, DOF per node w, θx, θy).
Mat9 dkt_bending_stiffness(const std::array<double, 3>& x, const std::array<double, 3>& y, double thickness,
                           const ShellMaterial& m);
// DKT curvature–displacement matrix (3×9) at area coordinates (ξ = L2, η = L3):
// κ = {βx,x, βy,y, βx,y + βy,x} with βx = −∂w/∂x, βy = −∂w/∂y.
Eigen::Matrix<double, 3, 9> dkt_curvature_matrix(const std::array<double, 3>& x,
                                                 const std::array<double, 3>& y, double xi, double eta);
// OPT mean membrane strain (3×9, {εx, εy, γxy}) — the basic part of the strain field.
Eigen::Matrix<double, 3, 9> opt_mean_strain_matrix(const std::array<double, 3>& x,
                                                   const std::array<double, 3>& y);

struct ShellMatrices {
  Mat18 stiffness;
  Mat18 mass;
};

// Stiffness and mass in global axes, pure functions of the corners, thickness and material.
ShellMatrices shell_triangle(const std::array<Vec3, 3>& corners, double thickness, const ShellMaterial& m,
                             MassKind mass);

// Membrane forces (N/m: Nx, Ny, Nxy) and bending moments (N·m/m: Mx, My, Mxy) at the centroid, in
// the element's local frame, from the 18 global DOF of its nodes.
struct ShellResultants {
  Eigen::Vector3d membrane;
  Eigen::Vector3d bending;
};
ShellResultants shell_resultants(const std::array<Vec3, 3>& corners, double thickness, const ShellMaterial& m,
                                 const Eigen::Matrix<double, 18, 1>& u_global);

}  // namespace brash::fem
