#pragma once
// Basic vector types of the DEM module.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace brash::dem {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using ParticleId = std::int64_t;

}  // namespace brash::dem
