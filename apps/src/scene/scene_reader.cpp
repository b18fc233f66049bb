// Scene file reading and validation (docs/design/INTERFACE.md "Scene files").
#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>

#include "brash/app/errors.h"
#include "brash/app/scene/scene.h"
#include "brash/app/scene/scene_overrides.h"
#include "brash/app/scene/schema.h"
#include "brash/app/scene/table_reader.h"
#include "brash/dem/contact_law_registry.h"

namespace brash::app {

const std::vector<std::pair<std::string, StructureKind>>& structure_kinds() {
  static const std::vector<std::pair<std::string, StructureKind>> kinds = {
      {"rigid", StructureKind::rigid}, {"modal", StructureKind::modal}, {"shell", StructureKind::shell}};
  return kinds;
}

const std::vector<std::pair<std::string, IceKind>>& ice_kinds() {
  static const std::vector<std::pair<std::string, IceKind>> kinds = {
      {"broken", IceKind::broken}, {"level", IceKind::level}, {"spheres", IceKind::spheres}};
  return kinds;
}

const char* to_string(IceKind k) {
  for (const auto& [word, kind] : ice_kinds())
    if (kind == k) return word.c_str();
  return "?";
}

const char* to_string(StructureKind k) {
  for (const auto& [word, kind] : structure_kinds())
    if (kind == k) return word.c_str();
  return "?";
}

namespace {

toml::table& child_table(toml::table& parent, const std::string& key) {
  parent.insert_or_assign(key, toml::table{});
  return *parent.get(key)->as_table();
}

toml::table& push_table(toml::array& arr) {
  arr.push_back(toml::table{});
  return *arr.back().as_table();
}

const toml::table* table_at(const toml::table& root, const std::string& key, const std::string& file) {
  const toml::node* n = root.get(key);
  if (!n) return nullptr;
  if (!n->is_table()) {
    throw InputError(file + ":" + std::to_string(n->source().begin.line) + ": " + key + ": expected a table");
  }
  return n->as_table();
}

const toml::array* array_of_tables(const toml::node* n, const std::string& file, const std::string& path) {
  if (!n) return nullptr;
  const toml::array* a = n->as_array();
  if (!a || !(a->empty() || a->is_array_of_tables())) {
    throw InputError(file + ":" + std::to_string(n->source().begin.line) + ": " + path +
                     ": expected an array of tables ([[" + path + "]])");
  }
  return a;
}

int material_index(const Scene& scene, TableReader& r, const std::string& key) {
  std::vector<std::string> names;
  for (const dem::Material& m : scene.materials) names.push_back(m.name);
  const std::string name = r.string(key);
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return int(i);
  std::string msg = "no material named \"" + name + "\" in [materials]";
  const std::string near = nearest_key(name, names);
  if (!near.empty()) msg += " (did you mean \"" + near + "\"?)";
  r.fail(key, msg);
}

void read_materials(Scene& scene, const toml::table& root, toml::table& resolved, const std::string& file) {
  const toml::table* mats = table_at(root, "materials", file);
  if (!mats || mats->empty()) throw InputError(file + ": [materials]: at least one material is needed");
  toml::table& out = child_table(resolved, "materials");
  for (auto&& [k, v] : *mats) {
    const std::string name(k.str());
    if (!v.is_table()) throw InputError(file + ": materials." + name + ": expected a table");
    TableReader r(*v.as_table(), file, "materials." + name, child_table(out, name),
                  schema::section("materials.NAME"));
    dem::Material m;
    m.name = name;
    m.rigid = r.boolean("rigid");
    m.density = r.number("density");
    if (m.rigid && !r.has("youngs_modulus")) {
      m.youngs_modulus = 0.0;
    } else {
      m.youngs_modulus = r.required_number("youngs_modulus");
    }
    m.poisson_ratio = m.rigid ? r.number("poisson_ratio", 0.0) : r.required_number("poisson_ratio");
    m.restitution = r.number("restitution");
    m.friction = r.number("friction");
    m.temperature = r.number("temperature");
    m.crushing_pressure = r.number("crushing_pressure");
    if (std::isfinite(m.crushing_pressure)) {
      m.crushing_face = r.string("crushing_area") == "face";
      m.ductile_pressure = r.number("ductile_pressure");
      if (std::isfinite(m.ductile_pressure)) {
        if (!(m.ductile_pressure > m.crushing_pressure))
          r.fail("ductile_pressure", "expected a pressure above crushing_pressure (" +
                                         std::to_string(m.crushing_pressure) + " Pa), the brittle branch");
        m.transition_speed = r.required_number("transition_speed");
        m.creep_exponent = r.number("creep_exponent");
      } else {
        r.unused({"transition_speed", "creep_exponent"});
      }
    } else {
      r.unused({"crushing_area", "ductile_pressure", "transition_speed", "creep_exponent"});
    }
    r.finish(scene.unused_keys);
    scene.materials.push_back(m);
  }
}

void read_contact(Scene& scene, const toml::table& root, toml::table& resolved, const std::string& file) {
  static const toml::table empty;
  const toml::table* t = table_at(root, "contact", file);
  TableReader r(t ? *t : empty, file, "contact", child_table(resolved, "contact"),
                schema::section("contact"));
  const std::string law = r.string("law");
  scene.contact.law = *dem::law_from_keyword(law);
  r.applies("law", law);
  for (const dem::LawParameter& p : dem::law_parameters(scene.contact.law)) {
    const std::string key(p.name);
    scene.contact.parameters[key] = std::isnan(p.fallback) ? r.required_number(key) : r.number(key);
  }
  scene.contact.rolling_friction = r.number("rolling_friction");
  scene.contact.rolling_damping = r.number("rolling_damping");
  scene.contact.cell_rolling = r.boolean("cell_rolling");
  toml::array pairs_out;
  if (const toml::array* pairs = array_of_tables(r.node("pair"), file, "contact.pair")) {
    for (std::size_t p = 0; p < pairs->size(); ++p) {
      const std::string path = "contact.pair." + std::to_string(p);
      TableReader pr(*pairs->get(p)->as_table(), file, path, push_table(pairs_out),
                     schema::section("contact.pair.N"));
      const toml::node* mats = pr.node("materials");
      const toml::array* ma = mats ? mats->as_array() : nullptr;
      if (!ma || ma->size() != 2 || !ma->get(0)->is_string() || !ma->get(1)->is_string()) {
        pr.fail("materials", "expected two material names, as materials = [\"ice\", \"steel\"]");
      }
      dem::PairOverride o;
      for (int s = 0; s < 2; ++s) {
        const std::string name = ma->get(s)->as_string()->get();
        int idx = -1;
        for (std::size_t m = 0; m < scene.materials.size(); ++m)
          if (scene.materials[m].name == name) idx = int(m);
        if (idx < 0) pr.fail("materials", "no material named \"" + name + "\" in [materials]");
        (s == 0 ? o.material_a : o.material_b) = idx;
      }
      pr.resolved().insert_or_assign(
          "materials", toml::array{ma->get(0)->as_string()->get(), ma->get(1)->as_string()->get()});
      o.friction = pr.optional_number("friction");
      o.restitution = pr.optional_number("restitution");
      pr.finish(scene.unused_keys);
      scene.pairs.push_back(o);
    }
  }
  r.resolved().insert_or_assign("pair", pairs_out);
  r.finish(scene.unused_keys);
}

void read_run(Scene& scene, const toml::table& root, toml::table& resolved, const std::string& file) {
  static const toml::table empty;
  const toml::table* t = table_at(root, "run", file);
  TableReader r(t ? *t : empty, file, "run", child_table(resolved, "run"), schema::section("run"));
  RunSpec& run = scene.run;
  // Required by `brash run` (checked there); a modal-analysis scene needs none.
  run.duration = r.optional_number("duration").value_or(0.0);
  const toml::node* dt = r.node("dt");
  if (!dt || (dt->is_string() && dt->as_string()->get() == "auto")) {
    r.resolved().insert_or_assign("dt", "auto");
  } else {
    run.dt = r.required_number("dt");
  }
  run.dt_safety = r.number("dt_safety");
  run.impact_speed = r.optional_number("impact_speed");
  if (!run.impact_speed) r.resolved().insert_or_assign("impact_speed", "auto");
  run.force_dt = r.boolean("force_dt");
  run.seed = r.integer("seed");
  run.gravity = r.number("gravity");
  run.threads = int(r.integer("threads"));
  run.neighbor_skin = r.optional_number("neighbor_skin");
  if (!run.neighbor_skin) r.resolved().insert_or_assign("neighbor_skin", "auto");
  r.finish(scene.unused_keys);
}

void read_output(Scene& scene, const toml::table& root, toml::table& resolved, const std::string& file) {
  static const toml::table empty;
  const toml::table* t = table_at(root, "output", file);
  TableReader r(t ? *t : empty, file, "output", child_table(resolved, "output"), schema::section("output"));
  OutputSpec& out = scene.output;
  const std::string dir = r.string("dir", "runs/" + scene.file.stem().string());
  out.dir =
      std::filesystem::path(dir).is_absolute() ? std::filesystem::path(dir) : scene.file.parent_path() / dir;
  out.history_interval = r.number("history_interval");
  out.vtk_interval = r.number("vtk_interval");
  out.checkpoint_interval = r.number("checkpoint_interval");
  out.spin_up = r.number("spin_up");
  out.monitor_particles = r.integer_list("monitor_particles");
  r.finish(scene.unused_keys);
}

void read_domain(Scene& scene, const toml::table& root, toml::table& resolved, const std::string& file) {
  static const toml::table empty;
  const toml::table* t = table_at(root, "domain", file);
  TableReader r(t ? *t : empty, file, "domain", child_table(resolved, "domain"), schema::section("domain"));
  DomainSpec& d = scene.domain;
  for (const std::string& axis : r.string_list("periodic")) d.periodic[axis == "x" ? 0 : 1] = true;
  for (int a = 0; a < 2; ++a) {
    const char* key = a == 0 ? "x" : "y";
    if (!d.periodic[std::size_t(a)]) {
      if (r.has(key)) r.unused({key});
      continue;
    }
    if (!r.has(key))
      r.fail(key, std::string("expected the box's bounds [low, high] (m): ") + key + " is periodic");
    const std::array<double, 2> v = r.number_pair(key, "the box's bounds [low, high] (m)");
    if (!(v[1] > v[0])) r.fail(key, "expected [low, high] with high > low");
    (a == 0 ? d.x : d.y) = v;
  }
  r.finish(scene.unused_keys);
}

void read_statistics(Scene& scene, const toml::table& root, toml::table& resolved, const std::string& file) {
  static const toml::table empty;
  const toml::table* t = table_at(root, "statistics", file);
  TableReader r(t ? *t : empty, file, "statistics", child_table(resolved, "statistics"),
                schema::section("statistics"));
  scene.statistics.peak_threshold = r.number("peak_threshold");
  r.finish(scene.unused_keys);
}

// ice.N.region: { x = [x0, x1], y = [y0, y1] }.
void read_region(TableReader& r, IceSpec& body) {
  const toml::node* n = r.node("region");
  if (!n || !n->is_table()) r.fail("region", "expected a table { x = [x0, x1], y = [y0, y1] } (m)");
  TableReader rr(*n->as_table(), r.file(), r.key_path("region"), child_table(r.resolved(), "region"),
                 schema::section("ice.N.region"));
  for (const char* axis : {"x", "y"}) {
    const std::array<double, 2> v = rr.number_pair(axis, "two numbers [low, high] (m)");
    if (!(v[1] > v[0])) rr.fail(axis, "expected [low, high] with high > low");
    double* out = axis[0] == 'x' ? body.region_x : body.region_y;
    out[0] = v[0];
    out[1] = v[1];
  }
  std::vector<std::string> unused;
  rr.finish(unused);
}

// `velocity = [vx, vy, vz]` or `velocity = "current"` (true: the current, filled once [water] is read).
bool read_velocity_or_current(TableReader& r, dem::Vec3& v) {
  if (const toml::node* n = r.node("velocity"); n && n->is_string()) {
    if (n->value<std::string>().value() != "current")
      r.fail("velocity", "expected \"current\" or [vx, vy, vz] (m/s)");
    v = dem::Vec3::Zero();
    r.resolved().insert_or_assign("velocity", "current");
    return true;
  }
  v = r.vec3("velocity");
  return false;
}

// ice.N.pusher: { velocity = [vx, vy, vz] or "current", sides = false }.
void read_pusher(TableReader& r, IceSpec& body, std::vector<std::string>& unused_keys) {
  if (const toml::node* n = r.node("pusher")) {
    if (!n->is_table())
      r.fail("pusher", "expected a table { velocity = [vx, vy, vz] } or { velocity = \"current\" }");
    TableReader pr(*n->as_table(), r.file(), r.key_path("pusher"), child_table(r.resolved(), "pusher"),
                   schema::section("ice.N.pusher"));
    dem::Vec3 v;
    body.pusher_follows_current = read_velocity_or_current(pr, v);
    body.pusher = v;
    body.pusher_sides = pr.boolean("sides");
    pr.finish(unused_keys);
  }
}

// ice.N.bonds: a table, or false for a loose lattice.
void read_bonds(Scene& scene, TableReader& r, IceSpec& body) {
  const dem::Material& mat = scene.materials[body.material];
  static const toml::table empty;
  dem::BondParams& b = body.bonds;
  const toml::node* bn = r.node("bonds");
  if (bn && bn->is_boolean()) {
    body.bonded = bn->value<bool>().value();
    if (body.bonded) bn = nullptr;  // `bonds = true`: the defaults
    r.resolved().insert_or_assign("bonds", body.bonded);
  } else if (bn && !bn->is_table()) {
    r.fail("bonds", "expected a table [ice.bonds] or bonds = false");
  }
  if (body.bonded) {
    TableReader br(bn ? *bn->as_table() : empty, r.file(), r.key_path("bonds"),
                   child_table(r.resolved(), "bonds"), schema::section("ice.N.bonds"));
    // The DEM's own parameters: G from E and ν, the friction angle in radians.
    b.youngs_modulus = br.number("youngs_modulus", mat.youngs_modulus);
    const double poisson_ratio = br.number("poisson_ratio", mat.poisson_ratio);
    b.shear_modulus = b.youngs_modulus / (2.0 * (1.0 + poisson_ratio));
    b.tensile_strength = br.number("tensile_strength");  // inf: unlimited
    b.cohesion = br.number("cohesion");
    b.compressive_strength = br.number("compressive_strength");
    b.plastic_shortening = br.number("plastic_shortening");
    b.fracture_energy = br.number("fracture_energy");
    b.moment_factor = br.number("moment_factor");
    if (b.fracture_energy > 0.0 && !std::isfinite(b.tensile_strength))
      br.fail("fracture_energy", "makes a bond soften past tensile_strength, which is unlimited");
    if (b.plastic_shortening > 0.0 && !std::isfinite(b.compressive_strength))
      br.fail("plastic_shortening", "makes a bond yield at compressive_strength, which is unlimited");
    b.friction_angle = br.number("friction_angle") * M_PI / 180.0;
    b.radius_ratio = br.number("radius_ratio");
    b.damping_ratio = br.number("damping_ratio");
    b.rate_transition = br.number("strain_rate_transition");
    if (b.rate_transition > 0.0) {
      b.rate_exponent = br.number("strain_rate_exponent");
      b.brittle_ratio = br.number("brittle_ratio");
      b.rate_time = br.number("strain_rate_time");
      if (!std::isfinite(b.cohesion) && !std::isfinite(b.compressive_strength))
        br.fail("strain_rate_transition", "scales cohesion and compressive_strength, and both are unlimited");
    } else {
      br.unused({"strain_rate_exponent", "brittle_ratio", "strain_rate_time"});
    }
    br.finish(scene.unused_keys);
  }
}

// The keys of a generated body (`kind` = "broken" | "level"; docs/design/INTERFACE.md [[ice]],
// docs/design/PHYSICS.md §1.2).
void read_generated_ice(Scene& scene, TableReader& r, IceSpec& body) {
  read_region(r, body);
  body.thickness = r.number("thickness");
  body.layers = int(r.integer("layers"));
  if (body.kind == IceKind::broken) {
    body.concentration = r.number("concentration");
    const std::array<double, 2> d =
        r.number_pair("floe_size", "[d_min, d_max], floe equivalent-area diameters in m");
    body.floe_min = d[0];
    body.floe_max = d[1];
    if (!(body.floe_min > 0.0 && body.floe_max >= body.floe_min))
      r.fail("floe_size", "expected 0 < d_min ≤ d_max");
    const double cell = body.thickness / body.layers;
    if (body.floe_min < 2.0 * cell)
      r.fail("floe_size", "d_min = " + std::to_string(body.floe_min) +
                              " m is below two lattice cells (2 × thickness/layers = " +
                              std::to_string(2.0 * cell) + " m); raise it or use more layers");
    body.floe_exponent = r.number("floe_size_exponent");
  }
  if (body.kind == IceKind::broken) body.rigid_floes = r.string("floes") == "rigid";
  if (const toml::node* n = r.node("velocity"); n && n->is_string()) {
    if (n->value<std::string>().value() != "current")
      r.fail("velocity", "expected \"current\" or [vx, vy, vz] (m/s)");
    r.resolved().insert_or_assign("velocity", "current");
  } else if (n) {
    body.velocity = r.vec3("velocity");
  } else {
    r.resolved().insert_or_assign("velocity", "current");
  }
  body.recycle = r.boolean("recycle");
  if (body.kind == IceKind::level) {
    body.fit_front = r.string("front") == "fit";
    body.lattice_angle = r.number("lattice_angle");
    if (body.lattice_angle != 0.0 && body.fit_front)
      r.fail("lattice_angle",
             "0 with front = \"fit\" (the fitted front draws the lattice's rows out along x)");
    body.hexagonal = r.string("packing") == "hexagonal";
    if (body.hexagonal && body.fit_front)
      r.fail("packing",
             "\"cubic\" with front = \"fit\" (the fitted front draws the square lattice's rows out)");
    if (body.hexagonal && body.recycle)
      r.fail("packing", "\"cubic\" with recycle = true (the recycler refills with the square lattice)");
  }
  read_pusher(r, body, scene.unused_keys);
  if (body.lattice_angle != 0.0 && body.recycle)
    r.fail("lattice_angle", "0 with recycle = true (the recycler refills with the unturned lattice)");
  if (body.lattice_angle != 0.0 && body.pusher)
    r.fail("lattice_angle",
           "0 with [ice.pusher] (it holds the lattice's upstream column); a plate pusher ([[wall]] with "
           "velocity = \"current\") drives a turned sheet");
  if (body.rigid_floes) {  // a rigid floe has no bonds
    body.bonded = false;
    r.unused({"bonds"});
  } else {
    read_bonds(scene, r, body);
  }
}

void read_ice(Scene& scene, const toml::table& root, toml::table& resolved, const std::string& file) {
  toml::array ice_out;
  const toml::array* bodies = array_of_tables(root.get("ice"), file, "ice");
  if (bodies) {
    for (std::size_t b = 0; b < bodies->size(); ++b) {
      const std::string path = "ice." + std::to_string(b);
      TableReader r(*bodies->get(b)->as_table(), file, path, push_table(ice_out), schema::section("ice.N"));
      IceSpec body;
      body.where = r.where("kind");
      body.kind = r.choice("kind", ice_kinds());
      r.applies("kind", to_string(body.kind));
      body.material = material_index(scene, r, "material");
      if (body.generated()) {
        read_generated_ice(scene, r, body);
        r.finish(scene.unused_keys);
        scene.ice.push_back(body);
        continue;
      }
      body.rigid_floes = r.string("floes") == "rigid";
      toml::array spheres_out;
      const toml::array* spheres = array_of_tables(r.node("spheres"), file, path + ".spheres");
      if (!spheres || spheres->empty())
        r.fail("spheres", "expected at least one [[ice.spheres]] for kind = \"spheres\"");
      for (std::size_t s = 0; s < spheres->size(); ++s) {
        const std::string spath = path + ".spheres." + std::to_string(s);
        TableReader sr(*spheres->get(s)->as_table(), file, spath, push_table(spheres_out),
                       schema::section("ice.N.spheres.N"));
        SphereSpec sp;
        sp.where = sr.where("position");
        sp.position = sr.vec3("position");
        sp.radius = sr.number("radius");
        sp.velocity = sr.vec3("velocity");
        sp.angular_velocity = sr.vec3("angular_velocity");
        sp.fixed = sr.boolean("fixed");
        sr.finish(scene.unused_keys);
        body.spheres.push_back(sp);
      }
      r.resolved().insert_or_assign("spheres", spheres_out);
      r.finish(scene.unused_keys);
      scene.ice.push_back(body);
    }
  }
  resolved.insert_or_assign("ice", ice_out);
}

void read_walls(Scene& scene, const toml::table& root, toml::table& resolved, const std::string& file) {
  toml::array walls_out;
  if (const toml::array* walls = array_of_tables(root.get("wall"), file, "wall")) {
    for (std::size_t w = 0; w < walls->size(); ++w) {
      const std::string path = "wall." + std::to_string(w);
      TableReader r(*walls->get(w)->as_table(), file, path, push_table(walls_out), schema::section("wall.N"));
      WallSpec spec;
      spec.point = r.vec3("point");
      const dem::Vec3 n = r.vec3("normal");
      if (!(n.norm() > 0.0)) r.fail("normal", "expected a non-zero vector");
      spec.normal = n.normalized();
      spec.material = material_index(scene, r, "material");
      if (r.node("velocity")) spec.follows_current = read_velocity_or_current(r, spec.velocity);
      if (r.node("drive_force")) {
        spec.drive_force = r.number("drive_force");
        if (!r.node("velocity"))
          r.fail("drive_force", "a velocity as well (the driven plate's top speed and direction)");
        if (!r.node("mass")) r.fail("drive_force", "a mass as well (kg, the driven plate's)");
        spec.mass = r.number("mass");
      } else if (r.node("mass")) {
        r.fail("mass", "drive_force as well (a wall without it moves at its velocity whatever its mass)");
      }
      if (const toml::node* f = r.node("far_field")) {
        if (!f->is_table()) r.fail("far_field", "expected a table { length = L }");
        if (r.node("drive_force"))
          r.fail("far_field",
                 "no drive_force with it (a far-field plate's push comes from the sheet beyond)");
        if (!r.node("velocity"))
          r.fail("far_field", "a velocity as well (the far sheet's, e.g. velocity = \"current\")");
        TableReader fr(*f->as_table(), r.file(), r.key_path("far_field"),
                       child_table(r.resolved(), "far_field"), schema::section("wall.N.far_field"));
        spec.far_length = fr.number("length");
        fr.finish(scene.unused_keys);
      }
      r.finish(scene.unused_keys);
      scene.walls.push_back(spec);
    }
  }
  resolved.insert_or_assign("wall", walls_out);
}

void read_water(Scene& scene, const toml::table& root, toml::table& resolved, const std::string& file) {
  const toml::table* t = table_at(root, "water", file);
  if (!t) return;
  TableReader r(*t, file, "water", child_table(resolved, "water"), schema::section("water"));
  scene.water.present = true;
  dem::WaterSettings& w = scene.water.settings;
  w.density = r.number("density");
  w.level = r.number("level");
  w.current = r.vec3("current");
  w.drag = r.number("drag_coefficient");
  w.rotational_drag = r.number("rotational_drag_coefficient");
  w.form_drag = r.number("form_drag_coefficient");
  w.skin_drag = r.number("skin_drag_coefficient");
  w.added_mass = r.number("added_mass_coefficient");
  r.finish(scene.unused_keys);
}

std::vector<std::string> string_list(TableReader& r, const std::string& key) {
  std::vector<std::string> out;
  const toml::node* n = r.node(key);
  toml::array resolved;
  if (n) {
    const toml::array* a = n->as_array();
    if (!a) r.fail(key, "expected an array of group names");
    for (const toml::node& e : *a) {
      if (!e.is_string()) r.fail(key, "expected an array of group names");
      out.push_back(e.as_string()->get());
      resolved.push_back(out.back());
    }
  }
  r.resolved().insert_or_assign(key, resolved);
  return out;
}

// structure.cylinder or structure.mesh.
void read_structure_geometry(Scene& scene, TableReader& r, const toml::node* cyl, const std::string& file) {
  StructureSpec& st = scene.structure;
  if (cyl) {
    r.node("cylinder");
    if (!cyl->is_table()) r.fail("cylinder", "expected a table { diameter, height, base_z, elements }");
    TableReader cr(*cyl->as_table(), file, "structure.cylinder", child_table(r.resolved(), "cylinder"),
                   schema::section("structure.cylinder"));
    st.cylinder = true;
    st.cylinder_diameter = cr.number("diameter");
    st.cylinder_height = cr.number("height");
    st.cylinder_base_z = cr.number("base_z");
    st.cylinder_elements = int(cr.integer("elements"));
    if (!(st.thickness < st.cylinder_diameter)) cr.fail("diameter", "expected more than structure.thickness");
    cr.finish(scene.unused_keys);
  } else {
    const std::string m = r.string("mesh");
    st.mesh =
        std::filesystem::path(m).is_absolute() ? std::filesystem::path(m) : scene.file.parent_path() / m;
  }
}

// structure.regions, clamp, springs, point_masses.
void read_structure_groups(Scene& scene, TableReader& r, const std::string& file) {
  StructureSpec& st = scene.structure;
  toml::array regions_out;
  if (const toml::node* n = r.node("regions")) {
    const toml::array* a = n->as_array();
    if (!a) r.fail("regions", "expected an array of { group, thickness, material }");
    for (std::size_t k = 0; k < a->size(); ++k) {
      if (!a->get(k)->is_table()) r.fail("regions", "expected an array of { group, thickness, material }");
      TableReader rr(*a->get(k)->as_table(), file, "structure.regions." + std::to_string(k),
                     push_table(regions_out), schema::section("structure.regions.N"));
      StructureSpec::Region reg;
      reg.group = rr.string("group");
      reg.thickness = rr.number("thickness", st.thickness);
      reg.material = rr.has("material") ? material_index(scene, rr, "material") : st.material;
      rr.finish(scene.unused_keys);
      st.regions.push_back(reg);
    }
  }
  r.resolved().insert_or_assign("regions", regions_out);
  st.clamp = string_list(r, "clamp");
  toml::array springs_out;
  if (const toml::node* n = r.node("springs")) {
    const toml::array* a = n->as_array();
    if (!a) r.fail("springs", "expected an array of { group, stiffness = [6 values] }");
    for (std::size_t k = 0; k < a->size(); ++k) {
      if (!a->get(k)->is_table()) r.fail("springs", "expected an array of { group, stiffness }");
      TableReader sr(*a->get(k)->as_table(), file, "structure.springs." + std::to_string(k),
                     push_table(springs_out), schema::section("structure.springs.N"));
      StructureSpec::Spring sp;
      sp.group = sr.string("group");
      const toml::node* kn = sr.node("stiffness");
      const toml::array* ka = kn ? kn->as_array() : nullptr;
      if (!ka || ka->size() != 6)
        sr.fail("stiffness", "expected six stiffnesses [kx, ky, kz, krx, kry, krz] (N/m, N·m/rad)");
      toml::array kout;
      for (int d = 0; d < 6; ++d) {
        const toml::node* e = ka->get(std::size_t(d));
        const double v = e->is_floating_point() ? e->as_floating_point()->get()
                         : e->is_integer()      ? double(e->as_integer()->get())
                                                : -1.0;
        if (!(v >= 0.0)) sr.fail("stiffness", "expected six numbers ≥ 0");
        sp.stiffness[d] = v;
        kout.push_back(v);
      }
      sr.resolved().insert_or_assign("stiffness", kout);
      sr.finish(scene.unused_keys);
      st.springs.push_back(sp);
    }
  }
  r.resolved().insert_or_assign("springs", springs_out);
  toml::array masses_out;
  if (const toml::node* n = r.node("point_masses")) {
    const toml::array* a = n->as_array();
    if (!a) r.fail("point_masses", "expected an array of { group, mass }");
    for (std::size_t k = 0; k < a->size(); ++k) {
      if (!a->get(k)->is_table()) r.fail("point_masses", "expected an array of { group, mass }");
      TableReader pr(*a->get(k)->as_table(), file, "structure.point_masses." + std::to_string(k),
                     push_table(masses_out), schema::section("structure.point_masses.N"));
      StructureSpec::PointMass pm;
      pm.group = pr.string("group");
      pm.mass = pr.number("mass");
      pr.finish(scene.unused_keys);
      st.point_masses.push_back(pm);
    }
  }
  r.resolved().insert_or_assign("point_masses", masses_out);
}

// The mass, damping, modes, substeps and integrator.
void read_structure_dynamics(Scene& scene, TableReader& r) {
  StructureSpec& st = scene.structure;
  st.added_mass = r.boolean("added_mass");
  if (st.added_mass && !scene.water.present)
    r.fail("added_mass", "needs a [water] table (its density and level)");
  st.mass = r.string("mass");
  st.base_z = r.optional_number("base_z");
  st.damping_ratio = r.number("damping_ratio");
  if (const toml::node* n = r.node("damping_frequencies");
      n && !(n->is_string() && n->as_string()->get() == "auto")) {
    const toml::array* a = n->as_array();
    if (!a || a->size() != 2)
      r.fail("damping_frequencies", "expected \"auto\" or two frequencies [f_a, f_b] in Hz");
    std::array<double, 2> f{};
    for (int k = 0; k < 2; ++k) {
      const toml::node* e = a->get(std::size_t(k));
      f[k] = e->is_floating_point() ? e->as_floating_point()->get()
             : e->is_integer()      ? double(e->as_integer()->get())
                                    : -1.0;
      if (!(f[k] > 0.0)) r.fail("damping_frequencies", "expected two frequencies > 0 Hz");
    }
    st.damping_frequencies = f;
    r.resolved().insert_or_assign("damping_frequencies", toml::array{f[0], f[1]});
  } else {
    r.resolved().insert_or_assign("damping_frequencies", "auto");
  }
  st.modes = int(r.integer("modes"));
  st.static_correction = r.boolean("static_correction");
  st.substeps = int(r.integer("substeps"));
  st.integrator = r.choice<coupling::Integrator>("integrator", {{"newmark", coupling::Integrator::newmark},
                                                                {"hht", coupling::Integrator::hht},
                                                                {"central", coupling::Integrator::central}});
  st.hht_alpha = r.number("hht_alpha");
  st.two_sided = r.boolean("two_sided");
}

// structure.monitor: name = [x, y, z].
void read_structure_monitor(Scene& scene, TableReader& r, const std::string& file) {
  StructureSpec& st = scene.structure;
  toml::table mon_out;
  if (const toml::node* n = r.node("monitor")) {
    if (!n->is_table()) r.fail("monitor", "expected a table of name = [x, y, z]");
    TableReader mr(*n->as_table(), file, "structure.monitor", mon_out, schema::section("structure.monitor"));
    for (auto&& [k, v] : *n->as_table()) {
      const std::string name(k.str());
      st.monitor.emplace_back(name, mr.vec3(name));
    }
  }
  r.resolved().insert_or_assign("monitor", mon_out);
}

// structure.waterline: the /waterline/* band and the abrasion law.
void read_structure_waterline(Scene& scene, TableReader& r, const std::string& file) {
  StructureSpec& st = scene.structure;
  static const toml::table empty;
  const toml::node* n = r.node("waterline");
  if (n && !n->is_table()) r.fail("waterline", "expected a table { z, band, sectors, abrasion_law }");
  TableReader wr(n ? *n->as_table() : empty, file, "structure.waterline",
                 child_table(r.resolved(), "waterline"), schema::section("structure.waterline"));
  coupling::WaterlineSettings& ws = st.waterline;
  ws.z = wr.number("z", scene.water.present ? scene.water.settings.level : 0.0);
  ws.band = wr.number("band");
  ws.sectors = int(wr.integer("sectors"));
  const std::string law = wr.string("abrasion_law");
  if (law == "linear") {
    std::array<double, 3> c{};
    const toml::node* cn = wr.node("abrasion_coefficients");
    const toml::array* a = cn ? cn->as_array() : nullptr;
    if (!a || a->size() != 3) {
      wr.fail("abrasion_coefficients",
              "expected [a, b, c]: rate = a + b·p + c·T in mm of abrasion per km of ice "
              "sliding, p in MPa, T in °C (abrasion_law = \"linear\")");
    }
    toml::array out;
    for (std::size_t k = 0; k < 3; ++k) {
      const std::optional<double> v = a->get(k)->value<double>();
      if (!v || !std::isfinite(*v))
        wr.fail("abrasion_coefficients", "expected three finite numbers [a, b, c]");
      c[k] = *v;
      out.push_back(*v);
    }
    wr.resolved().insert_or_assign("abrasion_coefficients", out);
    // rate = a + b·p + c·T in mm of abrasion per km of ice sliding, p in MPa: mm/km → m/m.
    ws.law = std::make_shared<coupling::AbrasionLaw>(coupling::AbrasionLaw{
        "linear", [c](double p, double T) { return 1e-6 * (c[0] + c[1] * p / 1e6 + c[2] * T); }});
  }
  wr.applies("abrasion_law", law);
  wr.finish(scene.unused_keys);
}

void read_structure(Scene& scene, const toml::table& root, toml::table& resolved, const std::string& file) {
  const toml::table* t = table_at(root, "structure", file);
  if (!t) return;
  StructureSpec& st = scene.structure;
  st.present = true;
  TableReader r(*t, file, "structure", child_table(resolved, "structure"), schema::section("structure"));
  st.where = r.where("model");
  st.model = r.choice("model", structure_kinds());
  r.applies("model", to_string(st.model));
  const toml::node* cyl = t->get("cylinder");
  const toml::node* mesh = t->get("mesh");
  if (cyl && mesh) r.fail("mesh", "`cylinder` and `mesh` exclude each other; give one");
  if (!cyl && !mesh)
    r.fail("cylinder", "missing; give `cylinder = { diameter, height, base_z, elements }` or `mesh`");
  st.material = material_index(scene, r, "material");
  st.thickness = r.number("thickness");
  read_structure_geometry(scene, r, cyl, file);
  read_structure_groups(scene, r, file);
  read_structure_dynamics(scene, r);
  read_structure_monitor(scene, r, file);
  read_structure_waterline(scene, r, file);
  r.finish(scene.unused_keys);
}

void read_calibration(Scene& scene, const toml::table& root, toml::table& resolved, const std::string& file) {
  const toml::table* t = table_at(root, "calibration", file);
  if (!t) return;
  TableReader r(*t, file, "calibration", child_table(resolved, "calibration"),
                schema::section("calibration"));
  CalibrationSpec& c = scene.calibration;
  c.present = true;
  c.where = r.where("test");
  c.test = r.string("test");
  c.rate = r.number("rate");
  c.ramp_time = r.number("ramp_time");
  r.applies("test", c.test);
  if (c.test == "bending" || c.test == "notched_bending") c.span = r.number("span");
  if (c.test == "notched_bending") c.notch_depth = r.number("notch_depth");
  r.finish(scene.unused_keys);
  if (scene.ice.size() != 1 || scene.ice[0].kind != IceKind::level) {
    throw InputError(c.where +
                     ": [calibration] needs exactly one [[ice]] body of kind = \"level\" (the specimen)");
  }
  if (scene.water.present || scene.structure.present) {
    throw InputError(c.where + ": [calibration] runs a specimen on its own; remove [water] and [structure]");
  }
  if (scene.ice[0].pusher) throw InputError(c.where + ": [calibration]: the specimen may not have a pusher");
  if (scene.ice[0].lattice_angle != 0.0)
    throw InputError(c.where +
                     ": [calibration]: the specimen's lattice is not turned (ice.0.lattice_angle = 0)");
  if (scene.ice[0].hexagonal)
    throw InputError(c.where +
                     ": [calibration]: the specimens are square-lattice beams and cylinders (ice.0.packing = "
                     "\"cubic\"); docs/ice-bodies.md \"Hexagonal packing\" gives the hexagonal sheet's "
                     "modulus and strength from the same bonds");
}

}  // namespace

Scene read_scene(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  const std::string file = path.string();
  if (!std::filesystem::exists(path)) throw InputError(file + ": no such scene file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file + ": cannot read the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return read_scene_text(text.str(), path, overrides);
}

Scene read_scene_text(const std::string& text, const std::filesystem::path& path,
                      const std::vector<std::string>& overrides) {
  Scene scene;
  scene.file = path;
  const std::string file = path.string();
  toml::table root;
  try {
    root = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << file << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw InputError(os.str());
  }
  for (const std::string& o : overrides) apply_override(root, o);

  const std::vector<std::string> top = schema::section("").names();
  for (auto&& [k, v] : root) {
    const std::string key(k.str());
    if (std::find(top.begin(), top.end(), key) == top.end()) {
      std::string msg = file + ":" + std::to_string(k.source().begin.line) + ": " + key + ": unknown key";
      const std::string near = nearest_key(key, top);
      if (!near.empty()) msg += " (did you mean " + near + "?)";
      throw InputError(msg);
    }
  }
  toml::table resolved;
  read_run(scene, root, resolved, file);
  read_output(scene, root, resolved, file);
  read_statistics(scene, root, resolved, file);
  read_domain(scene, root, resolved, file);
  read_materials(scene, root, resolved, file);
  read_contact(scene, root, resolved, file);
  read_ice(scene, root, resolved, file);
  read_walls(scene, root, resolved, file);
  read_water(scene, root, resolved, file);
  for (IceSpec& body : scene.ice) {
    if (!body.pusher_follows_current) continue;
    if (!scene.water.present)
      throw InputError(body.where + ": pusher velocity = \"current\" needs a [water] table with a current");
    body.pusher = scene.water.settings.current;
  }
  for (std::size_t w = 0; w < scene.walls.size(); ++w) {
    if (!scene.walls[w].follows_current) continue;
    if (!scene.water.present)
      throw InputError(file + ": wall." + std::to_string(w) +
                       ".velocity = \"current\" needs a [water] table with a current");
    scene.walls[w].velocity = scene.water.settings.current;
  }
  read_structure(scene, root, resolved, file);
  read_calibration(scene, root, resolved, file);
  for (const IceSpec& b :
       scene.ice)  // a rigid floe moves as its body: the per-sphere added mass has no place
    if (b.rigid_floes && scene.water.present && scene.water.settings.added_mass > 0.0)
      throw InputError(
          b.where +
          ": floes = \"rigid\" does not take water.added_mass_coefficient > 0 (the "
          "added mass acts per sphere, a rigid floe moves as one body); set it to 0 or use bonded floes");
  if (scene.domain.any()) {  // periodic faces: nothing may span one, nothing may need an open edge
    for (const IceSpec& b : scene.ice) {
      if (b.recycle) throw InputError(b.where + ": recycle = true and domain.periodic exclude each other");
      if (b.pusher) {  // it pushes along one axis; the sheet may close across the other
        const dem::Vec3& v = *b.pusher;
        const int axis = std::abs(v.y()) > std::abs(v.x()) ? 1 : 0;
        if (scene.domain.periodic[std::size_t(axis)])
          throw InputError(b.where + ": a pusher along " + (axis == 0 ? "x" : "y") +
                           " and domain.periodic = \"" + (axis == 0 ? "x" : "y") + "\" exclude each other");
        if (b.pusher_sides && scene.domain.periodic[std::size_t(1 - axis)])
          throw InputError(b.where +
                           ": pusher sides = true and domain.periodic across the push exclude each other "
                           "(the sheet closes across the periodic faces)");
      }
    }
  }
  // With listed spheres only the ids are known now (generated ice: checked once it is built).
  const bool listed_only =
      std::all_of(scene.ice.begin(), scene.ice.end(), [](const IceSpec& b) { return !b.generated(); });
  const std::int64_t n = std::int64_t(scene.n_listed_particles());
  for (std::int64_t id : scene.output.monitor_particles) {
    if (listed_only && (id < 0 || id >= n)) {
      throw InputError(file + ": output.monitor_particles: no particle with id " + std::to_string(id) +
                       " (ids run from 0 to " + std::to_string(n - 1) + ")");
    }
  }
  std::ostringstream os;
  os << resolved;
  scene.resolved_toml = os.str();
  return scene;
}

}  // namespace brash::app
