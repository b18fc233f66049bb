#include "brash/app/output/checkpoint.h"

#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "brash/app/errors.h"
#include "brash/app/output/h5.h"

namespace brash::app {
namespace {

template <class T>
void exchange(bool loading, std::map<std::string, std::vector<T>>& store, const std::string& name,
              std::vector<T>& v) {
  if (!loading) {
    store[name] = v;
    return;
  }
  const auto it = store.find(name);
  if (it == store.end())
    throw std::runtime_error("checkpoint: no state '" + name + "' (written by another version?)");
  v = it->second;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += x + "\n";
  return s;
}

}  // namespace

void MemoryArchive::doubles(const std::string& name, std::vector<double>& values) {
  exchange(loading_, doubles_, name, values);
}
void MemoryArchive::integers(const std::string& name, std::vector<std::int64_t>& values) {
  exchange(loading_, integers_, name, values);
}

void write_checkpoint(const std::filesystem::path& file, const RunIdentity& id, const MemoryArchive& state) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  try {
    h5::File f = h5::File::create(tmp);
    f.set_attribute("format", std::string("brash checkpoint 1"));
    f.set_attribute("scene_file", id.scene.string());
    f.set_attribute("overrides", join(id.overrides));
    f.set_attribute("output_dir", id.output_dir.string());
    f.set_attribute("resolved_scene", id.resolved_scene);
    f.set_attribute("force_dt", std::int64_t(id.force_dt ? 1 : 0));
    f.set_attribute("time", id.time);
    f.set_attribute("step", id.step);
    f.set_attribute("wall_time", id.wall_time);
    for (const auto& [name, v] : state.doubles_) f.write("/state/" + name, v);
    for (const auto& [name, v] : state.integers_) f.write("/state/" + name, v);
    f.close();
  } catch (const h5::Error& e) {
    throw OutputError(std::string(e.what()) +
                      " (writing the checkpoint; the previous one, if any, is intact)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec)
    throw OutputError(file.string() + ": cannot rename the checkpoint into place (" + ec.message() + ")");
}

namespace {

// The run's identity: the file's attributes (throws h5::Error where one is missing).
void read_identity(const h5::File& f, RunIdentity& id) {
  if (f.string_attribute("format") != "brash checkpoint 1") throw std::runtime_error("unknown format");
  id.scene = f.string_attribute("scene_file");
  std::istringstream ov(f.string_attribute("overrides"));
  id.overrides.clear();
  for (std::string line; std::getline(ov, line);)
    if (!line.empty()) id.overrides.push_back(line);
  id.output_dir = f.string_attribute("output_dir");
  id.resolved_scene = f.string_attribute("resolved_scene");
  id.force_dt = f.int_attribute("force_dt") != 0;
  id.time = f.double_attribute("time");
  id.step = f.int_attribute("step");
  // Checkpoints written before the attribute existed: the earlier parts' wall time is unknown.
  id.wall_time = f.has_attribute("wall_time") ? f.double_attribute("wall_time") : std::nan("");
}

h5::File open_checkpoint(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw InputError(file.string() + ": no such checkpoint file");
  try {
    return h5::File::open(file);
  } catch (const h5::Error&) {
    throw InputError(file.string() + ": not a readable HDF5 checkpoint");
  }
}

}  // namespace

RunIdentity read_checkpoint_identity(const std::filesystem::path& file) {
  const h5::File f = open_checkpoint(file);
  RunIdentity id;
  try {
    read_identity(f, id);
  } catch (const std::exception& e) {
    throw InputError(file.string() + ": not a brash checkpoint (" + e.what() + ")");
  }
  return id;
}

MemoryArchive read_checkpoint(const std::filesystem::path& file, RunIdentity& id) {
  const h5::File f = open_checkpoint(file);
  MemoryArchive a;
  try {
    read_identity(f, id);
    if (!f.exists("/state")) throw std::runtime_error("group /state missing");
    for (const std::string& name : f.datasets("/state")) {
      const h5::Dataset d = f.dataset("/state/" + name);
      if (d.is_float())
        a.doubles_[name] = d.read_doubles();
      else
        a.integers_[name] = d.read_integers();
    }
  } catch (const std::exception& e) {
    throw InputError(file.string() + ": not a brash checkpoint (" + e.what() + ")");
  }
  a.set_loading(true);
  return a;
}

}  // namespace brash::app
