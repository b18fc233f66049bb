#pragma once
// A scene as read from its TOML file, validated, with every default resolved (docs/design/INTERFACE.md).
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "brash/app/analysis/statistics.h"
#include "brash/coupling/integrator.h"
#include "brash/coupling/waterline_settings.h"
#include "brash/dem/bond.h"
#include "brash/dem/contact_params.h"
#include "brash/dem/material.h"
#include "brash/dem/types.h"
#include "brash/dem/water.h"

namespace brash::app {

struct RunSpec {
  double duration = 0.0;
  std::optional<double> dt;  // nullopt = "auto"
  double dt_safety = 0.2;
  std::optional<double> impact_speed;  // nullopt = 2 × largest speed, at least 0.1 m/s
  bool force_dt = false;
  std::int64_t seed = 1;
  double gravity = 9.81;
  int threads = 0;
  std::optional<double> neighbor_skin;  // nullopt = 0.2 × largest radius
};

struct OutputSpec {
  std::filesystem::path dir;
  double history_interval = 1e-3;
  double vtk_interval = 0.0;
  double checkpoint_interval = 0.0;
  double spin_up = 0.0;
  std::vector<std::int64_t> monitor_particles;
};

// [domain]: periodic axes of a box (x, y).
struct DomainSpec {
  std::array<bool, 2> periodic{false, false};
  std::array<double, 2> x{0.0, 0.0}, y{0.0, 0.0};  // m, the box along each periodic axis
  bool any() const { return periodic[0] || periodic[1]; }
};

// [statistics]: how the ice-load statistics find their peaks (docs/design/PHYSICS.md §4).
struct StatisticsSpec {
  double peak_threshold = kDefaultPeakThreshold;  // u / the window's largest interval average
};

// The kinds of ice body ([[ice]] kind): a broken floe field, a level sheet, listed spheres.
enum class IceKind { broken, level, spheres };
const char* to_string(IceKind k);
const std::vector<std::pair<std::string, IceKind>>& ice_kinds();

struct SphereSpec {
  dem::Vec3 position = dem::Vec3::Zero();
  dem::Vec3 velocity = dem::Vec3::Zero();
  dem::Vec3 angular_velocity = dem::Vec3::Zero();
  double radius = 0.0;
  bool fixed = false;
  std::string where;  // "file:line" for messages
};

struct IceSpec {
  IceKind kind = IceKind::spheres;
  int material = 0;
  std::vector<SphereSpec> spheres;  // kind = "spheres"
  // Generated ice (kind = "broken" | "level").
  double region_x[2] = {0.0, 0.0}, region_y[2] = {0.0, 0.0};
  double thickness = 0.0;
  int layers = 2;
  double concentration = 0.0;                                  // broken
  double floe_min = 0.0, floe_max = 0.0, floe_exponent = 0.0;  // broken
  std::optional<dem::Vec3> velocity;                           // nullopt = the current
  bool recycle = false;
  bool fit_front = false;               // front = "fit": the rows facing the cylinder reach its skin (level)
  double lattice_angle = 0.0;           // degrees: the level sheet's lattice turned about z
  bool hexagonal = false;               // packing = "hexagonal": the level sheet's cells hexagonal prisms
  std::optional<dem::Vec3> pusher;      // prescribed velocity of the upstream edge
  bool pusher_follows_current = false;  // pusher = { velocity = "current" }: *pusher is the current
  bool pusher_sides = false;            // the pusher also holds the two side edges (kinematic sides)
  bool bonded = true;                   // `bonds = false`: a loose lattice
  bool rigid_floes = false;             // floes = "rigid": each floe one rigid body (no bonds)
  dem::BondParams bonds;  // [ice.bonds], in the DEM's own terms (G from E and ν, the angle in rad)
  std::string where;      // file:line of the body
  bool generated() const { return kind != IceKind::spheres; }
};

struct WallSpec {
  dem::Vec3 point = dem::Vec3::Zero();  // at t = 0
  dem::Vec3 normal = dem::Vec3::UnitZ();
  int material = 0;
  dem::Vec3 velocity = dem::Vec3::Zero();
  bool follows_current = false;  // velocity = "current": filled once [water] is read
  double drive_force = 0.0;      // N; > 0: a plate of `mass` pushed by it, |velocity| its top speed
  double mass = 0.0;             // kg
  double far_length = 0.0;       // m; > 0: a far-field wall (far_field.length)
};

// [water]: the DEM's own settings, filled by the reader (gravity from run.gravity).
struct WaterSpec {
  bool present = false;
  dem::WaterSettings settings;
};

// The structure models (docs/design/ARCHITECTURE.md "Extension points"), by their scene word.
enum class StructureKind { rigid, modal, shell };
const char* to_string(StructureKind k);
const std::vector<std::pair<std::string, StructureKind>>& structure_kinds();

struct StructureSpec {
  bool present = false;
  StructureKind model = StructureKind::rigid;
  bool cylinder = false;  // generated mesh (else `mesh`)
  double cylinder_diameter = 0.0, cylinder_height = 0.0, cylinder_base_z = 0.0;
  int cylinder_elements = 0;
  std::filesystem::path mesh;  // resolved against the scene's folder
  int material = -1;
  double thickness = 0.0;
  struct Region {
    std::string group;
    double thickness = 0.0;
    int material = -1;
  };
  std::vector<Region> regions;
  std::vector<std::string> clamp;
  struct Spring {
    std::string group;
    std::array<double, 6> stiffness{};  // total of the group, shared equally by its nodes
  };
  std::vector<Spring> springs;
  struct PointMass {
    std::string group;
    double mass = 0.0;  // total, shared equally by the group's nodes
  };
  std::vector<PointMass> point_masses;
  bool added_mass = false;
  std::string mass = "consistent";
  std::optional<double> base_z;
  double damping_ratio = 0.0;
  std::optional<std::array<double, 2>> damping_frequencies;  // nullopt = "auto"
  int modes = 12;
  bool static_correction = true;
  int substeps = 10;
  coupling::Integrator integrator = coupling::Integrator::newmark;
  double hht_alpha = -0.05;
  bool two_sided = false;
  std::vector<std::pair<std::string, dem::Vec3>> monitor;
  // [structure.waterline]: z, band, sectors and the abrasion law (null: none), filled by the reader;
  // the outer radius and the ice temperature come from the mesh and the first ice body's material.
  coupling::WaterlineSettings waterline;
  std::string where;  // file:line of [structure]
};

// [calibration]: the scene's one `level` body becomes a virtual test specimen (brash/app/setup/calibration.h).
struct CalibrationSpec {
  bool present = false;
  std::string test;          // "bending" (three-point) | "notched_bending" | "compression" (uniaxial)
  double rate = 0.0;         // m/s, loader speed after the ramp
  double ramp_time = 0.0;    // s, smooth start of the loader
  double span = 0.0;         // m, bending and notched_bending: distance of the supports
  double notch_depth = 0.0;  // m, notched_bending: the pre-crack at mid-span, from the bottom face
  std::string where;
};

struct Scene {
  std::filesystem::path file;
  RunSpec run;
  OutputSpec output;
  StatisticsSpec statistics;
  DomainSpec domain;
  std::vector<dem::Material> materials;
  dem::ContactSettings contact;
  std::vector<dem::PairOverride> pairs;
  std::vector<IceSpec> ice;
  std::vector<WallSpec> walls;
  WaterSpec water;
  StructureSpec structure;
  CalibrationSpec calibration;
  std::string resolved_toml;             // the scene with every default filled in
  std::vector<std::string> unused_keys;  // keys that do not apply to the chosen kind/model

  // Listed spheres only; generated ice is counted when it is built (Simulation).
  std::size_t n_listed_particles() const {
    std::size_t n = 0;
    for (const IceSpec& b : ice) n += b.spheres.size();
    return n;
  }
};

// Reads, overrides (`--set KEY=VALUE`, applied in order) and validates a scene. Throws InputError.
Scene read_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides);
// The same from the scene's text; `file` names it in messages and anchors its relative paths.
Scene read_scene_text(const std::string& text, const std::filesystem::path& file,
                      const std::vector<std::string>& overrides);

// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace brash::app
