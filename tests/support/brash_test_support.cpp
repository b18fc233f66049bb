#include "brash_test_support.h"

#include <sys/wait.h>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace brash::test {

CommandResult run_brash(const std::string& args) {
  return run_command(std::string(BRASH_EXECUTABLE) + " " + args);
}

CommandResult run_command(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  CommandResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + cmd);
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(BRASH_TEST_WORK_DIR) / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

std::filesystem::path write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
  return path;
}

std::string sphere_on_floor_scene(double duration, double history_interval, double vtk_interval,
                                  double start_z) {
  std::ostringstream os;
  os << "[run]\nduration = " << duration << "\ndt = 1e-5\ngravity = 9.81\n"
     << "[output]\nhistory_interval = " << history_interval
     << "\nmonitor_particles = [0]\nvtk_interval = " << vtk_interval << "\n"
     << R"([materials.ice]
density = 910.0
youngs_modulus = 1e8
poisson_ratio = 0.33
restitution = 0.3
friction = 0.3
[[wall]]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
material = "ice"
[[ice]]
kind = "spheres"
material = "ice"
[[ice.spheres]]
position = [0.0, 0.0, )"
     << start_z << "]\nradius = 0.05\n";
  return os.str();
}

double summary_number(const std::filesystem::path& dir, const std::string& key) {
  std::ifstream in(dir / "summary.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t k = text.find("\"" + key + "\": ");
  return k == std::string::npos ? std::nan("") : std::strtod(text.c_str() + k + key.size() + 4, nullptr);
}

std::filesystem::path scenes_dir() { return std::filesystem::path(BRASH_SOURCE_DIR) / "apps" / "scenes"; }

double crossing_time(const std::vector<double>& t, const std::vector<double>& y, std::size_t k) {
  const double s = y[k - 1] / (y[k - 1] - y[k]);
  return t[k - 1] + s * (t[k] - t[k - 1]);
}

double printed_dt_crit(const std::string& out) {
  const std::size_t at = out.find("dt_crit");
  if (at == std::string::npos) return std::nan("");
  const std::size_t num = out.find_first_of("0123456789", at);
  return num == std::string::npos ? std::nan("") : std::stod(out.substr(num));
}

}  // namespace brash::test
