#pragma once
// Checkpoint state as named arrays (docs/design/ARCHITECTURE.md "Extension points"): a module lists its state
// once, in one function that both saves and loads, through this interface; the program maps it
// onto a file (apps/src/output/checkpoint.cpp, HDF5) or memory. dem and coupling stay free of I/O.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "brash/dem/types.h"

namespace brash::dem {

class StateArchive {
 public:
  virtual ~StateArchive() = default;
  // True when values are read from the archive into the state, false when the state is written.
  virtual bool loading() const = 0;
  // Writes or reads (resizing) the array `name`. A missing array on load throws std::runtime_error.
  virtual void doubles(const std::string& name, std::vector<double>& values) = 0;
  virtual void integers(const std::string& name, std::vector<std::int64_t>& values) = 0;

  // Typed helpers over the two primitives (exact: integers stay integers, doubles keep their bits).
  void value(const std::string& name, double& v);
  void value(const std::string& name, std::int64_t& v);
  void value(const std::string& name, int& v);
  void value(const std::string& name, bool& v);
  void value(const std::string& name, Vec3& v);
  void array(const std::string& name, std::vector<double>& v) { doubles(name, v); }
  void array(const std::string& name, std::vector<std::int64_t>& v) { integers(name, v); }
  void array(const std::string& name, std::vector<int>& v);
  void array(const std::string& name, std::vector<std::uint8_t>& v);
  void array(const std::string& name, std::vector<Vec3>& v);
  void array(const std::string& name, std::vector<Quat>& v);
  void array(const std::string& name, Eigen::VectorXd& v);
  void array(const std::string& name, std::vector<std::uint64_t>& v);
};

}  // namespace brash::dem
