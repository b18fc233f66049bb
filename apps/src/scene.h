#pragma once
// A scene as read from its TOML file, validated, with every default resolved (INTERFACE.md).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "brash/dem/contact_params.h"
#include "brash/dem/material.h"
#include "brash/dem/types.h"

namespace brash::app {

struct RunSpec {
  double duration = 0.0;
  std::optional<double> dt;            // nullopt = "auto"
  double dt_safety = 0.2;
  std::optional<double> impact_speed;  // nullopt = 2 × largest speed, at least 0.1 m/s
  bool force_dt = false;
  std::int64_t seed = 1;
  double gravity = 9.81;
  int threads = 0;
  std::optional<double> neighbor_skin; // nullopt = 0.2 × largest radius
};

struct OutputSpec {
  std::filesystem::path dir;
  double history_interval = 1e-3;
  double vtk_interval = 0.0;
  double checkpoint_interval = 0.0;
  double spin_up = 0.0;
  std::vector<std::int64_t> monitor_particles;
};

struct SphereSpec {
  dem::Vec3 position = dem::Vec3::Zero();
  dem::Vec3 velocity = dem::Vec3::Zero();
  dem::Vec3 angular_velocity = dem::Vec3::Zero();
  double radius = 0.0;
  bool fixed = false;
  std::string where;  // "file:line" for messages
};

struct IceSpec {
  std::string kind;
  int material = 0;
  std::vector<SphereSpec> spheres;
};

struct WallSpec {
  dem::Vec3 point = dem::Vec3::Zero();
  dem::Vec3 normal = dem::Vec3::UnitZ();
  int material = 0;
};

struct Scene {
  std::filesystem::path file;
  RunSpec run;
  OutputSpec output;
  std::vector<dem::Material> materials;
  dem::ContactSettings contact;
  std::vector<dem::PairOverride> pairs;
  std::vector<IceSpec> ice;
  std::vector<WallSpec> walls;
  std::string resolved_toml;            // the scene with every default filled in
  std::vector<std::string> unused_keys; // keys that do not apply to the chosen kind/model

  std::size_t n_particles() const {
    std::size_t n = 0;
    for (const IceSpec& b : ice) n += b.spheres.size();
    return n;
  }
};

// Reads, overrides (`--set KEY=VALUE`, applied in order) and validates a scene. Throws InputError.
Scene read_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides);

// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace brash::app
