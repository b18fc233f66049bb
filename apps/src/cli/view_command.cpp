// `brash view RUN_DIR [--png FILE] [--time T]`: a ParaView Python state beside a run (RUN_DIR/view.py)
// that opens its VTK series, and with --png a frame rendered headless through ParaView's pvpython.
#include <toml++/toml.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "brash/app/cli/commands.h"
#include "brash/app/errors.h"
#include "brash/app/output/h5.h"

namespace brash::app {
namespace {

// The water level of the run's scene (history.h5's resolved scene), if it had [water].
std::optional<double> water_level(const std::filesystem::path& run) {
  const std::filesystem::path h = run / "history.h5";
  if (!std::filesystem::exists(h)) return std::nullopt;
  try {
    const h5::File f = h5::File::open(h);
    if (!f.has_attribute("scene")) return std::nullopt;
    const toml::table scene = toml::parse(f.string_attribute("scene"));
    if (!scene.contains("water")) return std::nullopt;
    return scene["water"]["level"].value_or(0.0);
  } catch (const std::exception&) {
    return std::nullopt;  // an unreadable history: the view still opens the VTK series
  }
}

std::string py_str(const std::filesystem::path& p) {
  std::string s = "r'";
  for (char c : p.string()) s += c == '\'' ? std::string("\\'") : std::string(1, c);
  return s + "'";
}

// The state: every series the run wrote, with the displays a user starts from.
std::string state_script(const std::filesystem::path& vtk, std::optional<double> level) {
  auto has = [&](const char* f) { return std::filesystem::exists(vtk / f); };
  std::ostringstream py;
  py << "# ParaView state written by `brash view` (docs/commands.md). Open it in ParaView (File > Load State,\n"
        "# Python state) or run `pvpython view.py [--png FILE] [--time T]`.\n"
        "import os, sys\n"
        "from paraview.simple import *\n"
        "vtk = "
     << py_str(vtk) << "\n"
     << "view = GetActiveViewOrCreate('RenderView')\n"
        "def series(name):\n"
        "    return PVDReader(registrationName=name, FileName=os.path.join(vtk, name + '.pvd'))\n"
        "def bar(display, array, title, where):\n"
        "    b = GetScalarBar(GetColorTransferFunction(array), view)\n"
        "    b.Title, b.ComponentTitle, b.WindowLocation = title, '', where\n"
        "    b.TitleFontSize, b.LabelFontSize, b.ScalarBarLength = 14, 12, 0.3\n"
        "    display.SetScalarBarVisibility(view, True)\n"
        "coloured = []\n"
        "# Particles: spheres of their radius, coloured by speed.\n"
        "particles = series('particles')\n"
        "glyph = Glyph(registrationName='spheres', Input=particles, GlyphType='Sphere')\n"
        "glyph.ScaleArray = ['POINTS', 'radius']\n"
        "glyph.ScaleFactor = 2.0\n"
        "glyph.GlyphMode = 'All Points'\n"
        "gd = Show(glyph, view)\n"
        "ColorBy(gd, ('POINTS', 'velocity', 'Magnitude'))\n"
        "bar(gd, 'velocity', 'speed (m/s)', 'Upper Left Corner')\n"
        "coloured.append(gd)\n";
  if (has("bonds.pvd"))
    py << "# Bonds: the intact ones (broken = 0), coloured by their largest normal stress.\n"
          "bonds = series('bonds')\n"
          "intact = Threshold(registrationName='intact bonds', Input=bonds, Scalars=['CELLS', 'broken'])\n"
          "intact.LowerThreshold = 0.0\n"
          "intact.UpperThreshold = 0.5\n"
          "bd = Show(intact, view)\n"
          "ColorBy(bd, ('CELLS', 'sigma_max'))\n";
  if (has("structure.pvd"))
    py << "# The structure warped by its displacement, coloured by the contact pressure.\n"
          "structure = series('structure')\n"
          "warped = WarpByVector(registrationName='structure warped', Input=structure)\n"
          "warped.Vectors = ['POINTS', 'displacement']\n"
          "sd = Show(warped, view)\n"
          "ColorBy(sd, ('CELLS', 'contact_pressure'))\n"
          "bar(sd, 'contact_pressure', 'contact pressure (Pa)', 'Upper Right Corner')\n"
          "coloured.append(sd)\n"
          "contacts = series('contacts')\n"
          "cd = Show(contacts, view)\n"
          "cd.SetRepresentationType('Points')\n"
          "cd.PointSize = 4.0\n"
          "ColorBy(cd, ('POINTS', 'force', 'Magnitude'))\n";
  if (has("bodies.pvd")) py << "bodies = series('bodies')  # rigid floes: centres and frames (hidden)\n";
  if (level)
    py << "# The water plane at z = " << *level << " m over the particles' extent.\n"
       << "b = particles.GetDataInformation().GetBounds()\n"
          "plane = Plane(registrationName='water', Origin=[b[0] - 1, b[2] - 1, "
       << *level << "], Point1=[b[1] + 1, b[2] - 1, " << *level << "], Point2=[b[0] - 1, b[3] + 1, " << *level
       << "])\n"
          "wd = Show(plane, view)\n"
          "wd.DiffuseColor = [0.2, 0.4, 0.8]\n"
          "wd.Opacity = 0.3\n";
  py << "# The time series wired: every frame of the run on the animation's time line.\n"
        "scene = GetAnimationScene()\n"
        "scene.UpdateAnimationUsingDataTimeSteps()\n"
        "times = particles.TimestepValues or [0.0]\n"
        "args = sys.argv[1:]\n"
        "t = float(args[args.index('--time') + 1]) if '--time' in args else times[-1]\n"
        "scene.AnimationTime = t\n"
        "for d in coloured:\n"
        "    d.RescaleTransferFunctionToDataRange(False, True)\n"
        "view.CameraPosition = [0.0, -1.0, 1.0]\n"
        "view.CameraViewUp = [0.0, 0.0, 1.0]\n"
        "view.ResetCamera()\n"
        "Render()\n"
        "if '--png' in args:\n"
        "    SaveScreenshot(args[args.index('--png') + 1], view, ImageResolution=[1280, 720])\n";
  return py.str();
}

// pvpython: $BRASH_PVPYTHON, else on PATH.
std::optional<std::string> find_pvpython() {
  if (const char* env = std::getenv("BRASH_PVPYTHON"); env && *env) return std::string(env);
  if (std::system("command -v pvpython >/dev/null 2>&1") == 0) return std::string("pvpython");
  return std::nullopt;
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

int view_command(const ViewOptions& o) {
  const std::filesystem::path vtk = std::filesystem::absolute(o.run_dir / "vtk");
  if (!std::filesystem::exists(vtk / "particles.pvd"))
    throw InputError((o.run_dir / "vtk" / "particles.pvd").string() +
                     ": no VTK series in this run directory (run the scene with output.vtk_interval > 0)");
  const std::filesystem::path state = o.run_dir / "view.py";
  {
    std::ofstream f(state);
    f << state_script(vtk, water_level(o.run_dir));
    if (!f) throw OutputError(state.string() + ": cannot write the ParaView state");
  }
  std::cout << "brash: wrote " << state.string() << " (ParaView: File > Load State; or pvpython "
            << state.string() << ")\n";
  if (!o.png) return 0;
  const std::optional<std::string> pv = find_pvpython();
  if (!pv) {
    std::cerr << "brash: error: --png needs ParaView's pvpython (not on PATH, BRASH_PVPYTHON unset); "
                 "install ParaView (apt-get install --no-install-recommends paraview keeps brash's VTK, "
                 "or ParaView's own binaries) and rerun; the state "
              << state.string() << " is written\n";
    return 5;
  }
  std::string cmd = quoted(*pv) + " --force-offscreen-rendering " + quoted(state.string()) + " --png " +
                    quoted(std::filesystem::absolute(*o.png).string());
  if (o.time) cmd += " --time " + std::to_string(*o.time);
  if (std::system(cmd.c_str()) != 0 || !std::filesystem::exists(*o.png))
    throw OutputError(o.png->string() + ": pvpython did not render the frame (" + cmd + ")");
  std::cout << "brash: rendered " << o.png->string() << "\n";
  return 0;
}

}  // namespace brash::app
