#include "brash/dem/state_archive.h"

namespace brash::dem {
namespace {

// Integer-valued state through the integer primitive: T ↔ int64.
template <class T>
void integer_array(StateArchive& ar, const std::string& name, std::vector<T>& v) {
  std::vector<std::int64_t> tmp;
  if (!ar.loading()) tmp.assign(v.begin(), v.end());
  ar.integers(name, tmp);
  if (ar.loading()) {
    v.resize(tmp.size());
    for (std::size_t k = 0; k < tmp.size(); ++k) v[k] = T(tmp[k]);
  }
}

// Fixed-width double records: `width` doubles per element.
template <class T, class Get, class Set>
void record_array(StateArchive& ar, const std::string& name, std::vector<T>& v, int width, Get get, Set set) {
  std::vector<double> tmp;
  if (!ar.loading()) {
    tmp.resize(v.size() * std::size_t(width));
    for (std::size_t k = 0; k < v.size(); ++k) get(v[k], &tmp[k * std::size_t(width)]);
  }
  ar.doubles(name, tmp);
  if (ar.loading()) {
    v.resize(tmp.size() / std::size_t(width));
    for (std::size_t k = 0; k < v.size(); ++k) set(v[k], &tmp[k * std::size_t(width)]);
  }
}

}  // namespace

void StateArchive::value(const std::string& name, double& v) {
  std::vector<double> tmp{v};
  doubles(name, tmp);
  if (loading()) v = tmp.at(0);
}
void StateArchive::value(const std::string& name, std::int64_t& v) {
  std::vector<std::int64_t> tmp{v};
  integers(name, tmp);
  if (loading()) v = tmp.at(0);
}
void StateArchive::value(const std::string& name, int& v) {
  std::int64_t t = v;
  value(name, t);
  v = int(t);
}
void StateArchive::value(const std::string& name, bool& v) {
  std::int64_t t = v ? 1 : 0;
  value(name, t);
  v = t != 0;
}
void StateArchive::value(const std::string& name, Vec3& v) {
  std::vector<double> tmp{v.x(), v.y(), v.z()};
  doubles(name, tmp);
  if (loading()) v = Vec3(tmp.at(0), tmp.at(1), tmp.at(2));
}
void StateArchive::array(const std::string& name, std::vector<int>& v) { integer_array(*this, name, v); }
void StateArchive::array(const std::string& name, std::vector<std::uint8_t>& v) {
  integer_array(*this, name, v);
}
void StateArchive::array(const std::string& name, std::vector<std::uint64_t>& v) {
  // Bit patterns (masks, keys) through int64 unchanged.
  std::vector<std::int64_t> tmp(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) tmp[k] = std::int64_t(v[k]);
  integers(name, tmp);
  if (loading()) {
    v.resize(tmp.size());
    for (std::size_t k = 0; k < tmp.size(); ++k) v[k] = std::uint64_t(tmp[k]);
  }
}
void StateArchive::array(const std::string& name, std::vector<Vec3>& v) {
  record_array(
      *this, name, v, 3, [](const Vec3& a, double* d) { d[0] = a.x(), d[1] = a.y(), d[2] = a.z(); },
      [](Vec3& a, const double* d) { a = Vec3(d[0], d[1], d[2]); });
}
void StateArchive::array(const std::string& name, std::vector<Quat>& v) {
  record_array(
      *this, name, v, 4,
      [](const Quat& a, double* d) { d[0] = a.w(), d[1] = a.x(), d[2] = a.y(), d[3] = a.z(); },
      [](Quat& a, const double* d) { a = Quat(d[0], d[1], d[2], d[3]); });
}
void StateArchive::array(const std::string& name, Eigen::VectorXd& v) {
  std::vector<double> tmp(v.data(), v.data() + v.size());
  doubles(name, tmp);
  if (loading()) v = Eigen::Map<const Eigen::VectorXd>(tmp.data(), Eigen::Index(tmp.size()));
}

}  // namespace brash::dem
