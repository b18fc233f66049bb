// Scene file reading and validation (INTERFACE.md "Scene files").
#include <algorithm>
#include <fstream>
#include <sstream>

#include "brash/dem/contact_law_registry.h"
#include "errors.h"
#include "scene.h"
#include "scene_overrides.h"
#include "table_reader.h"

namespace brash::app {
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
  const std::string name = r.string(key, std::nullopt);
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
                  {"density", "youngs_modulus", "poisson_ratio", "restitution", "friction", "temperature", "rigid"});
    dem::Material m;
    m.name = name;
    m.rigid = r.boolean("rigid", false);
    m.density = r.number("density", std::nullopt, positive());
    if (m.rigid && !r.has("youngs_modulus")) {
      m.youngs_modulus = 0.0;
    } else {
      m.youngs_modulus = r.number("youngs_modulus", std::nullopt, positive());
    }
    m.poisson_ratio = r.number("poisson_ratio", m.rigid ? std::optional<double>(0.0) : std::nullopt, {-1.0, 0.5, true, true});
    m.restitution = r.number("restitution", std::nullopt, {0.0, 1.0, true, false});
    m.friction = r.number("friction", std::nullopt, non_negative());
    m.temperature = r.number("temperature", -5.0, {-273.15, 0.0, false, false});
    r.finish(scene.unused_keys);
    scene.materials.push_back(m);
  }
}

void read_contact(Scene& scene, const toml::table& root, toml::table& resolved, const std::string& file) {
  static const toml::table empty;
  const toml::table* t = table_at(root, "contact", file);
  TableReader r(t ? *t : empty, file, "contact", child_table(resolved, "contact"),
                {"law", "linear_stiffness", "tangential_ratio", "rolling_friction", "rolling_damping", "pair"});
  const std::string law = r.string("law", "hertz", dem::law_keywords());
  scene.contact.law = *dem::law_from_keyword(law);
  if (scene.contact.law == dem::LawKind::linear) {
    scene.contact.linear_stiffness = r.number("linear_stiffness", 0.0, non_negative());
    scene.contact.tangential_ratio = r.number("tangential_ratio", 2.0 / 7.0, positive());
  } else {
    r.unused({"linear_stiffness", "tangential_ratio"});
  }
  scene.contact.rolling_friction = r.number("rolling_friction", 0.0, non_negative());
  scene.contact.rolling_damping = r.number("rolling_damping", 0.3, non_negative());
  toml::array pairs_out;
  if (const toml::array* pairs = array_of_tables(r.node("pair"), file, "contact.pair")) {
    for (std::size_t p = 0; p < pairs->size(); ++p) {
      const std::string path = "contact.pair." + std::to_string(p);
      TableReader pr(*pairs->get(p)->as_table(), file, path, push_table(pairs_out),
                     {"materials", "friction", "restitution"});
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
      pr.resolved().insert_or_assign("materials", toml::array{ma->get(0)->as_string()->get(), ma->get(1)->as_string()->get()});
      o.friction = pr.optional_number("friction", non_negative());
      o.restitution = pr.optional_number("restitution", {0.0, 1.0, true, false});
      pr.finish(scene.unused_keys);
      scene.pairs.push_back(o);
    }
  }
  r.resolved().insert_or_assign("pair", pairs_out);
  r.finish(scene.unused_keys);
}

void read_run(Scene& scene, const toml::table& root, toml::table& resolved, const std::string& file) {
  const toml::table* t = table_at(root, "run", file);
  if (!t) throw InputError(file + ": [run]: missing; at least run.duration is needed");
  TableReader r(*t, file, "run", child_table(resolved, "run"),
                {"duration", "dt", "dt_safety", "impact_speed", "force_dt", "seed", "gravity", "threads", "neighbor_skin"});
  RunSpec& run = scene.run;
  run.duration = r.number("duration", std::nullopt, positive());
  const toml::node* dt = r.node("dt");
  if (!dt || (dt->is_string() && dt->as_string()->get() == "auto")) {
    r.resolved().insert_or_assign("dt", "auto");
  } else {
    run.dt = r.number("dt", std::nullopt, positive());
  }
  run.dt_safety = r.number("dt_safety", 0.2, {0.0, 1.0, true, false});
  run.impact_speed = r.optional_number("impact_speed", positive());
  if (!run.impact_speed) r.resolved().insert_or_assign("impact_speed", "auto");
  run.force_dt = r.boolean("force_dt", false);
  run.seed = r.integer("seed", 1, 0, std::numeric_limits<std::int64_t>::max());
  run.gravity = r.number("gravity", 9.81, any_number());
  run.threads = int(r.integer("threads", 0, 0, 4096));
  run.neighbor_skin = r.optional_number("neighbor_skin", positive());
  if (!run.neighbor_skin) r.resolved().insert_or_assign("neighbor_skin", "auto");
  r.finish(scene.unused_keys);
}

void read_output(Scene& scene, const toml::table& root, toml::table& resolved, const std::string& file) {
  static const toml::table empty;
  const toml::table* t = table_at(root, "output", file);
  TableReader r(t ? *t : empty, file, "output", child_table(resolved, "output"),
                {"dir", "history_interval", "vtk_interval", "checkpoint_interval", "spin_up", "monitor_particles"});
  OutputSpec& out = scene.output;
  const std::string dir = r.string("dir", "runs/" + scene.file.stem().string());
  out.dir = std::filesystem::path(dir).is_absolute() ? std::filesystem::path(dir) : scene.file.parent_path() / dir;
  out.history_interval = r.number("history_interval", 1e-3, positive());
  out.vtk_interval = r.number("vtk_interval", 0.0, non_negative());
  out.checkpoint_interval = r.number("checkpoint_interval", 0.0, non_negative());
  out.spin_up = r.number("spin_up", 0.0, non_negative());
  out.monitor_particles = r.integer_list("monitor_particles");
  if (out.vtk_interval > 0.0) scene.unused_keys.push_back("output.vtk_interval (VTK output is not in this version yet)");
  if (out.checkpoint_interval > 0.0) scene.unused_keys.push_back("output.checkpoint_interval (checkpoints are not in this version yet)");
  r.finish(scene.unused_keys);
}

void read_ice(Scene& scene, const toml::table& root, toml::table& resolved, const std::string& file) {
  toml::array ice_out;
  const toml::array* bodies = array_of_tables(root.get("ice"), file, "ice");
  if (bodies) {
    for (std::size_t b = 0; b < bodies->size(); ++b) {
      const std::string path = "ice." + std::to_string(b);
      TableReader r(*bodies->get(b)->as_table(), file, path, push_table(ice_out),
                    {"kind", "material", "region", "thickness", "layers", "concentration", "floe_size",
                     "floe_size_exponent", "velocity", "recycle", "pusher", "bonds", "spheres"});
      IceSpec body;
      body.kind = r.string("kind", std::nullopt, {"broken", "level", "spheres"});
      if (body.kind != "spheres") {
        r.fail("kind", "kind = \"" + body.kind +
                           "\" (generated floes and sheets) is not available in this version of brash yet; "
                           "use kind = \"spheres\"");
      }
      body.material = material_index(scene, r, "material");
      r.unused({"region", "thickness", "layers", "concentration", "floe_size", "floe_size_exponent", "velocity",
                "recycle", "pusher", "bonds"});
      toml::array spheres_out;
      const toml::array* spheres = array_of_tables(r.node("spheres"), file, path + ".spheres");
      if (!spheres || spheres->empty()) r.fail("spheres", "expected at least one [[ice.spheres]] for kind = \"spheres\"");
      for (std::size_t s = 0; s < spheres->size(); ++s) {
        const std::string spath = path + ".spheres." + std::to_string(s);
        TableReader sr(*spheres->get(s)->as_table(), file, spath, push_table(spheres_out),
                       {"position", "radius", "velocity", "angular_velocity", "fixed"});
        SphereSpec sp;
        sp.where = sr.where("position");
        sp.position = sr.vec3("position", std::nullopt);
        sp.radius = sr.number("radius", std::nullopt, positive());
        sp.velocity = sr.vec3("velocity", dem::Vec3::Zero());
        sp.angular_velocity = sr.vec3("angular_velocity", dem::Vec3::Zero());
        sp.fixed = sr.boolean("fixed", false);
        sr.finish(scene.unused_keys);
        body.spheres.push_back(sp);
      }
      r.resolved().insert_or_assign("spheres", spheres_out);
      r.finish(scene.unused_keys);
      scene.ice.push_back(body);
    }
  }
  resolved.insert_or_assign("ice", ice_out);
  if (scene.n_particles() == 0) throw InputError(file + ": [[ice]]: the scene has no particles");
}

void read_walls(Scene& scene, const toml::table& root, toml::table& resolved, const std::string& file) {
  toml::array walls_out;
  if (const toml::array* walls = array_of_tables(root.get("wall"), file, "wall")) {
    for (std::size_t w = 0; w < walls->size(); ++w) {
      const std::string path = "wall." + std::to_string(w);
      TableReader r(*walls->get(w)->as_table(), file, path, push_table(walls_out), {"point", "normal", "material"});
      WallSpec spec;
      spec.point = r.vec3("point", std::nullopt);
      const dem::Vec3 n = r.vec3("normal", std::nullopt);
      if (!(n.norm() > 0.0)) r.fail("normal", "expected a non-zero vector");
      spec.normal = n.normalized();
      spec.material = material_index(scene, r, "material");
      r.finish(scene.unused_keys);
      scene.walls.push_back(spec);
    }
  }
  resolved.insert_or_assign("wall", walls_out);
}

}  // namespace

Scene read_scene(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  Scene scene;
  scene.file = path;
  const std::string file = path.string();
  if (!std::filesystem::exists(path)) throw InputError(file + ": no such scene file");
  toml::table root;
  try {
    root = toml::parse_file(file);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << file << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw InputError(os.str());
  }
  for (const std::string& o : overrides) apply_override(root, o);

  static const std::vector<std::string> top = {"run", "output", "water", "materials", "contact", "ice", "wall", "structure"};
  for (auto&& [k, v] : root) {
    const std::string key(k.str());
    if (std::find(top.begin(), top.end(), key) == top.end()) {
      std::string msg = file + ":" + std::to_string(k.source().begin.line) + ": " + key + ": unknown key";
      const std::string near = nearest_key(key, top);
      if (!near.empty()) msg += " (did you mean " + near + "?)";
      throw InputError(msg);
    }
  }
  if (root.contains("water")) {
    throw InputError(file + ": [water]: water (buoyancy and drag) is not available in this version of brash yet; "
                            "remove the table");
  }
  if (root.contains("structure")) {
    throw InputError(file + ": [structure]: structures are not available in this version of brash yet; "
                            "remove the table");
  }
  toml::table resolved;
  read_run(scene, root, resolved, file);
  read_output(scene, root, resolved, file);
  read_materials(scene, root, resolved, file);
  read_contact(scene, root, resolved, file);
  read_ice(scene, root, resolved, file);
  read_walls(scene, root, resolved, file);
  const std::int64_t n = std::int64_t(scene.n_particles());
  for (std::int64_t id : scene.output.monitor_particles) {
    if (id < 0 || id >= n) {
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
