// `brash modal`: natural frequencies and mode shapes of the structure (docs/design/INTERFACE.md).
#include <cstdio>
#include <iostream>

#include "brash/app/cli/commands.h"
#include "brash/app/errors.h"
#include "brash/app/output/h5.h"
#include "brash/app/output/vtk_writer.h"
#include "brash/app/setup/structure_builder.h"

namespace brash::app {

int modal_command(const CommonOptions& options) {
  // 1. Scene and structure.
  Scene scene = read_scene(options.scene, options.overrides);
  if (options.output_dir) scene.output.dir = *options.output_dir;
  for (const std::string& k : scene.unused_keys) std::cerr << "brash: warning: unused key " << k << "\n";
  if (!scene.structure.present)
    throw InputError(scene.file.string() + ": [structure]: missing; `brash modal` needs a structure");
  const BuiltStructure sm = assemble_structure(scene);
  const fem::ShellModel& m = *sm.model;

  // 2. Modes.
  const ModalResult r = structure_modes(scene, m);
  const int n = int(r.frequency.size());
  std::printf("structure: %zu nodes, %zu triangles, %d DOF (%d free), model %s, mass %s\n",
              m.mesh().nodes.size(), m.mesh().triangles.size(), m.n_dof(), m.n_free(),
              to_string(scene.structure.model), scene.structure.mass.c_str());
  if (scene.structure.model != StructureKind::modal) {
    std::printf("damping: Rayleigh, ζ = %.4g at %.6g Hz and %.6g Hz (C = %.6g·M + %.6g·K)\n",
                scene.structure.damping_ratio, r.f_a, r.f_b, r.rayleigh.mass_factor,
                r.rayleigh.stiffness_factor);
  } else {
    std::printf("damping: modal, ζ = %.4g in every mode\n", scene.structure.damping_ratio);
  }
  std::printf("%6s %16s %16s %12s\n", "mode", "frequency (Hz)", "period (s)", "damping");
  for (int k = 0; k < n; ++k)
    std::printf("%6d %16.8g %16.8g %12.6g\n", k + 1, r.frequency(k),
                r.frequency(k) > 0 ? 1.0 / r.frequency(k) : 0.0, r.damping_ratio(k));

  // 3. modes.h5 and the VTK series.
  std::error_code ec;
  std::filesystem::create_directories(scene.output.dir / "vtk", ec);
  if (ec)
    throw InputError(scene.output.dir.string() + ": output.dir: cannot create the directory (" +
                     ec.message() + ")");
  const std::size_t nn = m.mesh().nodes.size();
  std::vector<double> shapes(std::size_t(n) * nn * 6, 0.0);
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd full = m.expand_to_full(r.modes.shapes.col(k));
    for (std::size_t d = 0; d < nn * 6; ++d) shapes[std::size_t(k) * nn * 6 + d] = full(Eigen::Index(d));
  }
  const auto h5 = scene.output.dir / "modes.h5";
  try {
    h5::File f = h5::File::create(h5);
    auto write = [&](const char* name, const std::vector<hsize_t>& dims, const double* data,
                     const char* units) {
      f.write(name, dims, data).set_attribute("units", std::string(units));
    };
    write("/frequency", {hsize_t(n)}, r.frequency.data(), "Hz");
    write("/damping_ratio", {hsize_t(n)}, r.damping_ratio.data(), "1");
    write("/shapes", {hsize_t(n), hsize_t(nn), 6}, shapes.data(),
          "mass-normalized (u, v, w in m·kg^-1/2; rotations in rad·kg^-1/2)");
    std::vector<double> xyz;
    for (const auto& p : m.mesh().nodes) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    write("/nodes", {hsize_t(nn), 3}, xyz.data(), "m");
    f.close();
  } catch (const h5::Error& e) {
    throw OutputError(e.what());
  }
  std::vector<std::pair<double, std::string>> series;
  for (int k = 0; k < n; ++k) {
    PointArray disp{"displacement", 3, {}}, rot{"rotation", 3, {}};
    for (std::size_t a = 0; a < nn; ++a)
      for (int c = 0; c < 3; ++c) {
        disp.values.push_back(shapes[std::size_t(k) * nn * 6 + 6 * a + c]);
        rot.values.push_back(shapes[std::size_t(k) * nn * 6 + 6 * a + 3 + c]);
      }
    char name[64];
    std::snprintf(name, sizeof name, "modes_%04d.vtu", k + 1);
    write_shell_vtu(scene.output.dir / "vtk" / name, m.mesh(), {disp, rot});
    series.emplace_back(double(k + 1), name);
  }
  write_pvd(scene.output.dir / "vtk" / "modes.pvd", series);
  std::printf("wrote %s and %s (%d modes; ParaView: time step = mode number, warp by `displacement`)\n",
              h5.string().c_str(), (scene.output.dir / "vtk" / "modes.pvd").string().c_str(), n);
  return 0;
}

}  // namespace brash::app
