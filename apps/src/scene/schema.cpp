#include "brash/app/scene/schema.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "brash/app/analysis/statistics.h"
#include "brash/dem/contact_law_registry.h"

namespace brash::app {

std::string Range::text() const {
  std::ostringstream os;
  os.precision(6);
  if (lo <= -1e308 && hi >= 1e308) return "any number";
  if (hi >= 1e308) {
    os << (lo_open ? "> " : "≥ ") << lo;
    return os.str();
  }
  os << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
  return os.str();
}

namespace schema {
namespace {

const double kInf = std::numeric_limits<double>::infinity();
const char* const kGenerated = "kind = broken, level";
const char* const kFlexible = "model = modal, shell";

Key num(std::string name, Default def, Range range, std::string doc, std::string applies = "") {
  Key k{std::move(name), "number", std::move(def), range, {}, {}, {}, std::move(applies), std::move(doc)};
  return k;
}
Key integer(std::string name, Default def, std::int64_t lo, std::int64_t hi, std::string doc,
            std::string applies = "") {
  Key k{std::move(name), "integer", std::move(def), {}, lo, hi, {}, std::move(applies), std::move(doc)};
  return k;
}
Key flag(std::string name, bool def, std::string doc, std::string applies = "") {
  Key k{std::move(name), "boolean", def, {}, {}, {}, {}, std::move(applies), std::move(doc)};
  return k;
}
Key word(std::string name, Default def, std::vector<std::string> choices, std::string doc,
         std::string applies = "") {
  Key k{std::move(name),    "string",           std::move(def), {}, {}, {},
        std::move(choices), std::move(applies), std::move(doc)};
  return k;
}
Key other(std::string name, std::string type, Default def, std::string doc, std::string applies = "") {
  Key k{std::move(name), std::move(type), std::move(def), {}, {}, {}, {}, std::move(applies), std::move(doc)};
  return k;
}

void add_top_and_run(std::vector<Section>& s) {
  s.push_back(
      {"",
       "The tables of a scene",
       "",
       {
           other("run", "table", Computed{"all defaults"}, "duration, time step, seed, threads"),
           other("output", "table", Computed{"all defaults"}, "where and how often the run writes"),
           other("statistics", "table", Computed{"all defaults"}, "how the ice-load statistics find peaks"),
           other("domain", "table", Computed{"none: open"}, "periodic boundaries"),
           other("materials", "table of tables", Required{}, "one `[materials.NAME]` per material"),
           other("contact", "table", Computed{"all defaults"}, "the contact law and per-pair overrides"),
           other("ice", "array of tables", Computed{"none"}, "the ice bodies, `[[ice]]`, in scene order"),
           other("wall", "array of tables", Computed{"none"}, "immovable planes, `[[wall]]`"),
           other("water", "table", Computed{"none: no water"}, "buoyancy, drag and the current"),
           other("structure", "table", Computed{"none: no structure"}, "the structure the ice acts on"),
           other("calibration", "table", Computed{"none"}, "turns a level body into a test specimen"),
       }});
  s.push_back({"run",
               "`[run]`",
               "",
               {
                   num("duration", Computed{"required by `brash run`"}, positive(), "s of simulated time"),
                   num("dt", Computed{"\"auto\""}, positive(),
                       "s, or \"auto\" = min(dt_safety × dt_crit, t_c/20) (docs/design/PHYSICS.md §1.4)"),
                   num("dt_safety", 0.2, {0.0, 1.0, true, false}, "the fraction of dt_crit \"auto\" takes"),
                   num("impact_speed", Computed{"auto: 2 × largest initial speed, ≥ 0.1 m/s"}, positive(),
                       "m/s; sets the contact stiffness of the time-step estimate"),
                   flag("force_dt", false, "accept a dt above dt_crit (also `--force-dt`)"),
                   integer("seed", std::int64_t(1), 0, std::numeric_limits<std::int64_t>::max(),
                           "the generators' random seed"),
                   num("gravity", 9.81, any_number(), "m/s² along −z; verification scenes set 0"),
                   integer("threads", std::int64_t(0), 0, 4096, "0 = all cores (`--threads` overrides)"),
                   num("neighbor_skin", Computed{"auto: 0.2 × largest radius"}, positive(),
                       "m, the Verlet list's skin"),
               }});
  s.push_back(
      {"output",
       "`[output]`",
       "The run writes DIR/history.h5, DIR/summary.json, DIR/vtk/ and DIR/checkpoint.h5 "
       "(docs/commands.md).",
       {
           other("dir", "string", Computed{"runs/<scene name>"},
                 "relative to the scene file's folder; `-o DIR` overrides"),
           num("history_interval", 1e-3, positive(),
               "s between history samples (rounded to whole steps; `check` prints the result)"),
           num("vtk_interval", 0.0, non_negative(),
               "s between VTK frames in DIR/vtk/ (particles, bonds, structure, contacts); 0: none"),
           num("checkpoint_interval", 0.0, non_negative(),
               "s of wall time between checkpoints DIR/checkpoint.h5; 0: only on signals and instabilities"),
           num("spin_up", 0.0, non_negative(), "s excluded from the ice-load statistics"),
           other("monitor_particles", "[integer]", Computed{"[]"},
                 "particle ids recorded in /particles/*; an id that does not exist is an error"),
       }});
}

// [domain] and [statistics].
void add_domain_statistics(std::vector<Section>& s) {
  s.push_back(
      {"domain",
       "`[domain]`",
       "A box with periodic faces: particles and rigid floes leaving one face re-enter at the other "
       "(wrapped at each neighbour rebuild), contacts meet across the faces at the minimum image, "
       "the structure stays fixed inside. Bonds join their far sphere's minimum image. For a broken-ice "
       "field: a channel of ice with no edges (region = the box); a level sheet whose region spans the "
       "box along a periodic axis closes across its faces (a whole number of cells 2R across, square "
       "lattice). Not with `recycle`, nor an `[ice.pusher]` along a periodic axis.",
       {
           Key{"periodic",
               "[string]",
               Computed{"[]"},
               {},
               {},
               {},
               {"x", "y"},
               "",
               "the periodic axes, \"x\" and/or \"y\""},
           other("x", "[x0, x1]", Computed{"required when x is periodic"}, "m, the box along x"),
           other("y", "[y0, y1]", Computed{"required when y is periodic"}, "m, the box along y"),
       }});
  s.push_back(
      {"statistics",
       "`[statistics]`",
       "The ice-load statistics of `summary.json`, `brash stats` and `brash study` (docs/design/PHYSICS.md "
       "§4): peaks are the excursions of the interval-average load above the threshold; mean = mean "
       "of the peaks, significant = mean of their highest third; time_mean = the time average.",
       {
           num("peak_threshold", kDefaultPeakThreshold, {0.0, 1.0, true, true},
               "u as a fraction of the analysis window's largest interval average (per component)"),
       }});
}

// The parameters of every contact law (laws/law_list.h), each where its laws apply.
void add_law_parameters(Section& contact) {
  for (const std::string& word : dem::law_keywords()) {
    for (const dem::LawParameter& p : dem::law_parameters(*dem::law_from_keyword(word))) {
      const std::string name(p.name);
      if (Key* k = const_cast<Key*>(contact.find(name))) {
        k->applies += ", " + word;
        continue;
      }
      const Default def = std::isnan(p.fallback) ? Default(Required{}) : Default(p.fallback);
      contact.keys.push_back(
          num(name, def, Range{p.lower, std::isinf(p.upper) ? 1e308 : p.upper, p.lower_open, p.upper_open},
              std::string(p.doc), "law = " + word));
    }
  }
}

void add_materials_contact(std::vector<Section>& s) {
  s.push_back(
      {"materials.NAME",
       "`[materials.NAME]` (any number)",
       "",
       {
           num("density", Required{}, positive(), "kg/m³"),
           num("youngs_modulus", Computed{"required (none for `rigid`)"}, positive(), "Pa"),
           num("poisson_ratio", Computed{"required (0 for `rigid`)"}, {-1.0, 0.5, true, true}, ""),
           num("restitution", Required{}, {0.0, 1.0, true, false}, "normal coefficient of restitution"),
           num("friction", Required{}, non_negative(), "Coulomb friction coefficient"),
           num("temperature", -5.0, {-273.15, 0.0, false, false}, "°C (the abrasion law's T)"),
           num("crushing_pressure", kInf, positive(),
               "Pa; local crushing: a contact's normal force is capped at p_c·A (crushing_area) and the overlap beyond "
               "is plastic (the smaller p_c of a pair; docs/failure-laws.md \"Local crushing\"); inf = elastic"),
           word(
               "crushing_area", std::string("face"), {"face", "contact"},
               "the area p_c acts on: the face of the cell a sphere stands for, (2R)², or the contact's πR*δ "
               "(Thornton's elastic–plastic sphere)",
               "crushing_pressure < inf"),
           num("ductile_pressure", kInf, positive(),
               "Pa, > crushing_pressure; rate-dependent crushing against the structure: the failed zone creeps, "
               "fails brittly at this pressure and crushes on at crushing_pressure (docs/failure-laws.md "
               "\"Rate-dependent crushing\"); inf = no rate law",
               "crushing_pressure < inf"),
           num("transition_speed", Required{}, positive(),
               "m/s; the closure speed at which the failed zone creeps at ductile_pressure (4·D·ε̇_t)",
               "ductile_pressure < inf"),
           num("creep_exponent", 3.0, {1.0, 10.0, false, false}, "n of the creep law (Glen 1955)",
               "ductile_pressure < inf"),
           flag("rigid", false, "no compliance in contacts; only walls may be rigid"),
       }});
  s.push_back(
      {"contact",
       "`[contact]`",
       "",
       {
           word("law", std::string("hertz"), dem::law_keywords(), "the normal and tangential contact law"),
           num("rolling_friction", 0.0, non_negative(), "μ_r of Ai et al. (2011) model C; 0 = off"),
           num("rolling_damping", 0.3, non_negative(), "η_r"),
           flag("cell_rolling", true,
                "lattice cells (not of rigid floes) resist rolling against each other, walls and the "
                "structure as the cubes or prisms they stand for: the moment is limited at F_n·R and "
                "its spring is the face's, k_n·R²/3 (model C with μ_r·R* = R and the spring of Jiang "
                "et al. 2005; docs/physics-choices.md "
                "\"Rolling resistance of lattice cells\"); false: rolling_friction for them too"),
           other("pair", "array of tables", Computed{"[]"}, "per-pair overrides, `[[contact.pair]]` below"),
       }});
  add_law_parameters(s.back());
  s.push_back(
      {"contact.pair.N",
       "`[[contact.pair]]`",
       "",
       {
           other("materials", "[string, string]", Required{}, "the two material names"),
           num("friction", Computed{"the geometric mean of the materials'"}, non_negative(), ""),
           num("restitution", Computed{"the geometric mean of the materials'"}, {0.0, 1.0, true, false}, ""),
       }});
}

void add_ice(std::vector<Section>& s) {
  s.push_back(
      {"ice.N",
       "`[[ice]]`",
       "Ice bodies, any number, in scene order; `kind` decides which keys apply (the others are listed "
       "as unused). Particle ids are 0, 1, … in scene order: listed spheres in list order, generated "
       "spheres in generation order (floes, cells, layers bottom up); recycled ice gets ids above all "
       "earlier ones. A listed sphere has mass ρ·4/3·πR³ and inertia 2/5·m·R²; a generated sphere "
       "stands for a lattice cell (2R)³ (docs/design/PHYSICS.md §1), mass ρ·(2R)³, inertia 2/3·m·R². "
       "Generated fields are Voronoi tessellations of dart-thrown seeds, shrunk to the concentration; "
       "cells that would overlap the structure or a wall are left out. With `[water]` the ice starts "
       "at its floating equilibrium (bottom at z_w − (ρ_i/ρ_w)·h), without it at mid-thickness z = 0.",
       {
           word("kind", Required{}, {"broken", "level", "spheres"},
                "a floe field, a level sheet, or listed spheres"),
           other("material", "string", Required{}, "a name from [materials]"),
           other("region", "table", Required{},
                 "{ x = [x0, x1], y = [y0, y1] } (m); the lattice is anchored at (x0, y0)", kGenerated),
           num("thickness", Required{}, positive(), "m; R = thickness / (2 × layers)", kGenerated),
           integer("layers", std::int64_t(2), 1, 1000, "spheres through the thickness", kGenerated),
           num("concentration", Required{}, {0.0, 1.0, true, true},
               "lattice cell area / region area; `check` prints it and the floe-polygon fraction",
               "kind = broken"),
           other("floe_size", "[d_min, d_max]", Required{},
                 "floe equivalent-area diameters (m); d_min ≥ two lattice cells", "kind = broken"),
           num("floe_size_exponent", 0.0, non_negative(),
               "0: diameters uniform on [d_min, d_max]; > 0: N(>d) ∝ d^−exponent", "kind = broken"),
           word(
               "floes", std::string("bonded"), {"bonded", "rigid"},
               "\"bonded\": floes of bonded spheres that can break; \"rigid\": each floe one rigid body of "
               "its spheres (no bonds, no pairs within a floe; docs/ice-bodies.md \"Rigid floes\"); listed spheres: "
               "\"rigid\" makes the block's spheres one rigid body (they may overlap)",
               "kind = broken, spheres"),
           other("velocity", "[vx, vy, vz] or \"current\"", Computed{"\"current\""},
                 "m/s; \"current\" is zero without [water]", kGenerated),
           word("front", std::string("lattice"), {"lattice", "fit"},
                "\"lattice\": the sheet's cells stay on the lattice, so a curved structure meets its front "
                "with gaps of up to a cell; \"fit\": each row facing the cylinder is drawn out along the "
                "drift so its front cell stands 0.025 R off the skin, the shift fading over 10 cells "
                "(docs/physics-choices.md \"Fitted front\")",
                "kind = level"),
           num("lattice_angle", 0.0, {-45.0, 45.0, false, false},
               "degrees: the sheet's lattice turned about z through the region's centre, its cells those "
               "of the turned lattice whose centres lie in the region (a square lattice repeats every "
               "90°); 0 with front = \"fit\", [ice.pusher] or [calibration] (docs/ice-bodies.md "
               "\"Turned lattice\")",
               "kind = level"),
           word("packing", std::string("cubic"), {"cubic", "hexagonal"},
                "the sheet's cells: \"cubic\", a simple-cubic lattice (cubes of edge 2R, four neighbours in "
                "the layer); \"hexagonal\", hexagonal prisms on a triangular lattice (six neighbours 2R "
                "away at 60° steps), whose in-plane stiffness is the same in every direction; \"cubic\" with "
                "front = \"fit\", recycle or [calibration] (docs/ice-bodies.md \"Hexagonal packing\")",
                "kind = level"),
           flag("recycle", false,
                "a window: ice leaving downstream (along x) comes back upstream as new floes of the same "
                "statistics; excludes `pusher`",
                kGenerated),
           other("pusher", "table", Computed{"none"},
                 "{ velocity = [vx, vy, vz] or \"current\" }: the upstream column of cells moves at it "
                 "(its work is /energy/external_work)",
                 kGenerated),
           other("bonds", "table or false", Computed{"bonded, the [ice.bonds] defaults"},
                 "`false`: a loose lattice; bonds join the six face neighbours of each floe's cells",
                 kGenerated),
           other("spheres", "array of tables", Required{}, "the listed spheres, `[[ice.spheres]]`",
                 "kind = spheres"),
       }});
}

void add_ice_region_pusher(std::vector<Section>& s) {
  s.push_back({"ice.N.region",
               "`[ice.region]`",
               "",
               {
                   other("x", "[x0, x1]", Required{}, "m, x0 < x1"),
                   other("y", "[y0, y1]", Required{}, "m, y0 < y1"),
               }});
  s.push_back(
      {"ice.N.pusher",
       "`[ice.pusher]`",
       "",
       {
           other("velocity", "[vx, vy, vz] or \"current\"", Required{},
                 "m/s; \"current\": the water current (one `--set water.current=…` drives ice and pusher)"),
           flag(
               "sides", false,
               "also the cells within one cell of the two edges along the push: the kinematic sides of a sheet "
               "much wider than the domain (level ice)"),
       }});
}

void add_ice_details(std::vector<Section>& s) {
  s.push_back(
      {"ice.N.bonds",
       "`[ice.bonds]`",
       "Breakable parallel bonds (docs/design/PHYSICS.md §1.2); docs/calibration.md gives the "
       "macroscopic modulus and strengths they produce. The strain-rate dependence "
       "(docs/physics-choices.md §31) multiplies c and σ_c,b by (max(|ε̇|, 10⁻³ε̇_t)/ε̇_t)^m below ε̇_t "
       "and by `brittle_ratio` above it.",
       {
           num("youngs_modulus", Computed{"the material's"}, positive(), "Pa"),
           num("poisson_ratio", Computed{"the material's"}, {-1.0, 0.5, true, true}, ""),
           num("tensile_strength", kInf, positive(), "Pa; inf = unlimited"),
           num("cohesion", kInf, positive(), "Pa; inf = unlimited"),
           num("compressive_strength", kInf, positive(),
               "Pa; crushing of the bond (docs/physics-choices.md §29)"),
           num("plastic_shortening", 0.0, {0.0, 1.0, false, false},
               "ε_p: 0 = a bond breaks at compressive_strength; above, it yields there and carries it over a "
               "plastic shortening of ε_p·L₀ before it breaks (docs/failure-laws.md \"Plastic bonds\")"),
           num("fracture_energy", 0.0, non_negative(),
               "G_f, J/m²: 0 = a bond breaks at tensile_strength; above, it softens from there linearly "
               "to zero in its energy-equivalent strain, so that breaking it takes G_f·A whatever the "
               "sphere size and the mix of stretch and bending (docs/failure-laws.md \"Softening "
               "bonds\")"),
           num("moment_factor", 1.0, {0.0, 1.0, false, false},
               "β: the share of the bending and twisting moments in the failure stresses, σ = F_n/A + "
               "β·|M_b|·R_b/I, τ = |F_s|/A + β·|M_t|·R_b/J (PFC's moment-contribution factor; "
               "docs/failure-laws.md \"Bending in the failure test\")"),
           num("friction_angle", 0.0, {0.0, 90.0, false, true}, "degrees"),
           num("radius_ratio", 1.0, {0.0, 1.0, true, false}, "bond radius / sphere radius"),
           num("damping_ratio", 0.1, non_negative(), ""),
           num("strain_rate_transition", 0.0, non_negative(),
               "ε̇_t, 1/s; 0 = off; needs a finite cohesion or compressive_strength"),
           num("strain_rate_exponent", 0.22, {0.0, 1.0, true, true}, "m", "strain_rate_transition > 0"),
           num("brittle_ratio", 0.5, {0.0, 1.0, true, false}, "", "strain_rate_transition > 0"),
           num("strain_rate_time", 0.01, positive(), "s, the filter of the bond's axial strain rate",
               "strain_rate_transition > 0"),
       }});
  s.push_back({"ice.N.spheres.N",
               "`[[ice.spheres]]`",
               "",
               {
                   other("position", "[x, y, z]", Required{}, "m"),
                   num("radius", Required{}, positive(), "m"),
                   other("velocity", "[x, y, z]", dem::Vec3(dem::Vec3::Zero()), "m/s"),
                   other("angular_velocity", "[x, y, z]", dem::Vec3(dem::Vec3::Zero()), "rad/s"),
                   flag("fixed", false, "all six degrees of freedom held; the sphere moves at its velocity"),
               }});
}

void add_walls_water(std::vector<Section>& s) {
  s.push_back({"wall.N",
               "`[[wall]]`",
               "Plane half-spaces, immovable unless given a velocity.",
               {
                   other("point", "[x, y, z]", Required{}, "m, at t = 0"),
                   other("normal", "[x, y, z]", Required{}, "towards the particles' side; normalized"),
                   other("material", "string", Required{}, "a name from [materials]"),
                   other("velocity", "[vx, vy, vz] or \"current\"", dem::Vec3(dem::Vec3::Zero()),
                         "m/s: the wall moves without turning (point + velocity·t), a plate that pushes "
                         "(its work is /energy/external_work); \"current\": the water current"),
                   num("drive_force", Computed{"none: the wall keeps its velocity"}, positive(),
                       "N: the wall is a plate of `mass` pushed along its velocity by this force against "
                       "the particles' push, its speed within ±|velocity| (docs/ice-bodies.md "
                       "\"Driven walls\")"),
                   num("mass", Computed{"none"}, positive(), "kg, of a driven wall (with drive_force)"),
                   other("far_field", "table", Computed{"none"},
                         "{ length }: the plate stands for that much more of the bonded sheet behind it, "
                         "pushed at |velocity| at its far end; waves leave through it (docs/ice-bodies.md "
                         "\"Far-field walls\")"),
               }});
  s.push_back(
      {"wall.N.far_field",
       "`[wall.far_field]`",
       "",
       {
           num("length", Required{}, positive(),
               "m, L: the plate's speed is |velocity| + (F̄ − F)/Z, F̄ its push low-passed over τ = L/c, "
               "Z and c the impedance and wave speed of the sheet's bonds behind it"),
       }});
  s.push_back(
      {"water",
       "`[water]`",
       "Buoyancy uses run.gravity. docs/design/PHYSICS.md §1.3 and docs/physics-choices.md §24–§28 "
       "give the models; `brash modal` uses density, level and added_mass_coefficient for the "
       "structure's added mass.",
       {
           num("density", 1025.0, positive(), "kg/m³"),
           num("level", 0.0, any_number(), "m"),
           other("current", "[x, y, z]", dem::Vec3(dem::Vec3::Zero()), "m/s"),
           num("drag_coefficient", 0.5, non_negative(), "C_d, free spheres"),
           num("rotational_drag_coefficient", 0.0, non_negative(), "C_ω"),
           num("form_drag_coefficient", 1.0, non_negative(), "C_f, lattice spheres, exposed faces"),
           num("skin_drag_coefficient", 0.005, non_negative(), "C_s, lattice spheres, exposed bottom faces"),
           num("added_mass_coefficient", 0.0, non_negative(), "C_a on ρ_w·V_sub"),
       }});
}

void add_structure(std::vector<Section>& s) {
  s.push_back(
      {"structure",
       "`[structure]`",
       "Read by `brash run`, `brash modal` and `brash check`. The model decides which keys apply "
       "(docs/design/ARCHITECTURE.md \"Extension points\"): `rigid` carries loads only, `modal` a few "
       "modes, `shell` the full mesh.",
       {
           word("model", std::string("rigid"), {"rigid", "modal", "shell"}, "the structure model"),
           other("cylinder", "table", Computed{"— (give cylinder or mesh)"},
                 "{ diameter (outer), height, base_z, elements }: a generated mid-surface mesh with groups "
                 "base, top, wall"),
           other("mesh", "string", Computed{"—"},
                 "a gmsh .msh mid-surface mesh, relative to the scene; excludes cylinder"),
           other("material", "string", Required{}, "a [materials] name; not rigid for the FEM"),
           num("thickness", Required{}, positive(), "m"),
           other("regions", "array of tables", Computed{"[]"},
                 "{ group, thickness, material } per surface group", kFlexible),
           other("clamp", "[string]", Computed{"[]"}, "groups whose nodes are held in all 6 DOF", kFlexible),
           other("springs", "array of tables", Computed{"[]"},
                 "{ group, stiffness = [kx, ky, kz, krx, kry, krz] }, totals shared by the group's nodes",
                 kFlexible),
           other("point_masses", "array of tables", Computed{"[]"},
                 "{ group, mass }, total shared by the group's nodes", kFlexible),
           flag("added_mass", false, "hydrodynamic added mass below water.level (needs [water])", kFlexible),
           word("mass", std::string("consistent"), {"consistent", "lumped"}, "the mass matrix", kFlexible),
           num("base_z", Computed{"the cylinder's base, or the lowest z of group base"}, any_number(),
               "m, the reference for moments"),
           num("damping_ratio", 0.0, {0.0, 1.0, false, true}, "", kFlexible),
           other("damping_frequencies", "[f_a, f_b] or \"auto\"", Computed{"\"auto\""},
                 "Hz; auto: f₁ and the first mode of another shape", kFlexible),
           integer("modes", std::int64_t(12), 1, 10000, "modes of the modal model and of `brash modal`"),
           flag("static_correction", true, "the modal model's static correction", "model = modal"),
           integer(
               "substeps", std::int64_t(10), 1, 1000000,
               "DEM steps per structure step, lowered to the coupling limit (docs/physics-choices.md §30, §32)",
               kFlexible),
           word("integrator", std::string("newmark"), {"newmark", "hht", "central"}, "", "model = shell"),
           num("hht_alpha", -0.05, {-1.0 / 3.0, 0.0, false, false}, "", "model = shell"),
           flag("two_sided", false,
                "contact on both skins; otherwise a particle behind the outer skin stops the run"),
           other("monitor", "table", Computed{"{}"},
                 "name = [x, y, z]: the nearest mesh nodes, recorded in /structure/*"),
           other("waterline", "table", Computed{"z = water level, band 0.2, 36 sectors, no abrasion"},
                 "the /waterline/* datasets (docs/design/PHYSICS.md §4), below"),
       }});
}

void add_structure_parts(std::vector<Section>& s) {
  s.push_back({"structure.cylinder",
               "`[structure.cylinder]`",
               "",
               {
                   num("diameter", Required{}, positive(), "m, outer; more than structure.thickness"),
                   num("height", Required{}, positive(), "m"),
                   num("base_z", Required{}, any_number(), "m"),
                   integer("elements", Required{}, 16, 50000000, "about this many triangles"),
               }});
  s.push_back({"structure.regions.N",
               "`structure.regions`",
               "",
               {
                   other("group", "string", Required{}, "a surface group of the mesh"),
                   num("thickness", Computed{"structure.thickness"}, positive(), "m"),
                   other("material", "string", Computed{"structure.material"}, ""),
               }});
  s.push_back({"structure.springs.N",
               "`structure.springs`",
               "",
               {
                   other("group", "string", Required{}, "a group of the mesh"),
                   other("stiffness", "[6 numbers ≥ 0]", Required{}, "N/m, N·m/rad"),
               }});
  s.push_back({"structure.point_masses.N",
               "`structure.point_masses`",
               "",
               {
                   other("group", "string", Required{}, "a group of the mesh"),
                   num("mass", Required{}, non_negative(), "kg"),
               }});
  s.push_back({"structure.monitor",
               "`[structure.monitor]`",
               "",
               {
                   other("NAME", "[x, y, z]", Required{}, "m: the mesh node nearest the point is monitored"),
               },
               true});
  s.push_back(
      {"structure.waterline",
       "`[structure.waterline]`",
       "Per sector of equal angle (centres (k + ½)·360°/s from +x) of the outer skin within "
       "|z − z_w| ≤ band/2: the interval-mean pressure, the accumulated excursion of ice sliding past "
       "and the accumulated abrasion depth. abrasion_law = \"linear\": rate = a + b·p + c·T in mm of "
       "concrete per km of ice sliding (p in MPa, T the first ice material's temperature), the form of "
       "Møen et al. 2015 (Cold Reg. Sci. Technol. 110:202–214); the coefficients are the user's.",
       {
           num("z", Computed{"water.level (0 without [water])"}, any_number(), "m, the band's centre"),
           num("band", 0.2, positive(), "m"),
           integer("sectors", std::int64_t(36), 1, 100000, ""),
           word("abrasion_law", std::string("none"), {"none", "linear"}, ""),
           other("abrasion_coefficients", "[a, b, c]", Required{}, "", "abrasion_law = linear"),
       }});
  s.push_back(
      {"calibration",
       "`[calibration]` (calibration scenes only)",
       "Turns the scene's single `kind = \"level\"` body into a test specimen (no [water], [structure] "
       "or pusher; set run.gravity = 0). The run writes /calibration/* and stops once the load has "
       "fallen below half its peak after a bond broke; see docs/calibration.md.",
       {
           word("test", Required{}, {"bending", "notched_bending", "compression"},
                "three-point bending along x, the same with a pre-crack at mid-span (fracture "
                "toughness and work of fracture), or uniaxial compression (bottom layer held, top "
                "moved)"),
           num("rate", Required{}, positive(), "m/s, the loader's speed"),
           num("ramp_time", 0.1, non_negative(), "s, a smooth (1 − cos) start"),
           num("span", Required{}, positive(), "m", "test = bending, notched_bending"),
           num("notch_depth", Required{}, positive(),
               "m, the pre-crack's depth from the bottom face, in whole layers (bonds across "
               "mid-span cut)",
               "test = notched_bending"),
       }});
}

std::vector<Section> make_sections() {
  std::vector<Section> s;
  add_top_and_run(s);
  add_domain_statistics(s);
  add_materials_contact(s);
  add_ice(s);
  add_ice_region_pusher(s);
  add_ice_details(s);
  add_walls_water(s);
  add_structure(s);
  add_structure_parts(s);
  return s;
}

std::string format_number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

std::string default_text(const Default& d) {
  struct {
    std::string operator()(const Required&) const { return "required"; }
    std::string operator()(const Computed& c) const { return c.text; }
    std::string operator()(double v) const { return format_number(v); }
    std::string operator()(std::int64_t v) const { return std::to_string(v); }
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(const std::string& v) const { return "\"" + v + "\""; }
    std::string operator()(const dem::Vec3& v) const {
      return "[" + format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) + "]";
    }
  } f;
  return std::visit(f, d);
}

std::string range_text(const Key& k) {
  if (!k.choices.empty()) {
    std::string s;
    for (const std::string& c : k.choices) s += (s.empty() ? "" : ", ") + ("\"" + c + "\"");
    return s;
  }
  if (k.type == "number") return k.range.text();
  if (k.type == "integer") {
    const bool unbounded_hi = k.hi == std::numeric_limits<std::int64_t>::max();
    return unbounded_hi ? "≥ " + std::to_string(k.lo)
                        : "[" + std::to_string(k.lo) + ", " + std::to_string(k.hi) + "]";
  }
  return "";
}

std::string cell(std::string s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

const Key* Section::find(const std::string& name) const {
  for (const Key& k : keys)
    if (k.name == name) return &k;
  return nullptr;
}

std::vector<std::string> Section::names() const {
  std::vector<std::string> n;
  for (const Key& k : keys) n.push_back(k.name);
  return n;
}

const std::vector<Section>& sections() {
  static const std::vector<Section> s = make_sections();
  return s;
}

const Section& section(const std::string& path) {
  for (const Section& s : sections())
    if (s.path == path) return s;
  throw std::logic_error("scene schema: no section " + path);
}

namespace {

// The page a section belongs on: the ice bodies' and the structure's tables have their own.
std::string page_of(const std::string& section) {
  for (const char* p : {"ice", "structure"}) {
    const std::string prefix(p);
    if (section == prefix || section.rfind(prefix + ".", 0) == 0) return prefix;
  }
  return "scenes";
}

}  // namespace

std::string markdown(const std::string& page) {
  const std::string file = page == "scenes" ? "docs/scenes.md" : "docs/scenes-" + page + ".md";
  std::ostringstream os;
  os << (page == "scenes" ? "# Scene keys\n\n"
         : page == "ice"  ? "# Scene keys: the ice bodies (`[[ice]]`)\n\n"
                          : "# Scene keys: the structure (`[structure]`)\n\n")
     << "<!-- Generated by `brash schema" << (page == "scenes" ? "" : " --page " + page)
     << "` from apps/src/scene/schema.cpp; a test fails when this page\n"
        "     differs from it. Edit the schema, then run `build/apps/brash schema"
     << (page == "scenes" ? "" : " --page " + page) << " > " << file << "`. -->\n\n";
  if (page == "scenes") {
    os << "A scene is a TOML file (docs/design/INTERFACE.md is the contract). These pages list every key\n"
          "brash reads: its type, default, range and where it applies; the ice bodies' keys are in\n"
          "docs/scenes-ice.md, the structure's in docs/scenes-structure.md. `brash check SCENE.toml`\n"
          "prints the scene with every default filled in. Unknown keys are errors with the nearest valid\n"
          "key suggested; keys that do not apply to the chosen `kind`, `model` or `law` are listed as\n"
          "unused. Any key can be overridden on the command line: `--set run.dt=1e-5`,\n"
          "`--set ice.0.spheres.1.radius=0.02` (the index of a one-element array of tables may be left\n"
          "out). The commands and their outputs are in docs/commands.md.\n";
  } else {
    os << "The keys of " << (page == "ice" ? "`[[ice]]` and its tables" : "`[structure]` and its tables")
       << "; the other tables and how keys are read and overridden are in docs/scenes.md.\n";
  }
  for (const Section& s : sections()) {
    if (page_of(s.path) != page) continue;  // the top-level section ("") is on docs/scenes.md
    os << "\n## " << s.title << "\n\n";
    if (!s.doc.empty()) os << s.doc << "\n\n";
    os << "| key | type | default | range | applies to | meaning |\n|---|---|---|---|---|---|\n";
    for (const Key& k : s.keys) {
      os << "| `" << k.name << "` | " << cell(k.type) << " | " << cell(default_text(k.def)) << " | "
         << cell(range_text(k)) << " | " << cell(k.applies.empty() ? "all" : k.applies) << " | "
         << cell(k.doc) << " |\n";
    }
  }
  return os.str();
}

}  // namespace schema
}  // namespace brash::app
