// The history readers of brash_test_support.h, through the project's HDF5 layer (brash_h5).
#include <cmath>

#include "brash/app/output/h5.h"
#include "brash_test_support.h"

#include <gtest/gtest.h>

#include <cstring>

namespace brash::test {

Dataset read_dataset(const std::filesystem::path& file, const std::string& name) {
  const h5::File f = h5::File::open(file);
  const h5::Dataset ds = f.dataset(name);
  Dataset d;
  for (hsize_t e : ds.shape()) d.dims.push_back(e);
  d.values = ds.read_doubles();
  if (ds.has_attribute("units")) d.units = ds.string_attribute("units");
  return d;
}

bool is_float_dataset(const std::filesystem::path& file, const std::string& name) {
  return h5::File::open(file).dataset(name).is_float();
}

bool has_dataset(const std::filesystem::path& file, const std::string& name) {
  try {
    return h5::File::open(file).exists(name);
  } catch (const h5::Error&) {
    return false;
  }
}

std::vector<std::string> dataset_names(const std::filesystem::path& file) {
  std::vector<std::string> names;
  for (const std::string& n : h5::File::open(file).datasets("/")) names.push_back("/" + n);
  return names;
}

double read_double_attribute(const std::filesystem::path& file, const std::string& name) {
  return h5::File::open(file).double_attribute(name);
}

std::string first_non_finite(const std::filesystem::path& h5) {
  for (const std::string& name : dataset_names(h5)) {
    if (!is_float_dataset(h5, name)) continue;
    for (double v : read_dataset(h5, name).values)
      if (!std::isfinite(v)) return name;
  }
  return "";
}

void expect_same_history(const std::filesystem::path& dir_a, const std::filesystem::path& dir_b) {
  const std::filesystem::path a = dir_a / "history.h5", b = dir_b / "history.h5";
  const std::vector<std::string> names = dataset_names(a);
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names, dataset_names(b));
  for (const std::string& n : names) {
    if (!is_float_dataset(a, n)) continue;
    const Dataset x = read_dataset(a, n), y = read_dataset(b, n);
    ASSERT_EQ(x.dims, y.dims) << n;
    ASSERT_EQ(x.values.size(), y.values.size()) << n;
    std::size_t differ = 0;
    for (std::size_t k = 0; k < x.values.size(); ++k)
      if (std::memcmp(&x.values[k], &y.values[k], sizeof(double)) != 0) ++differ;
    EXPECT_EQ(differ, 0u) << n << ": " << differ << " of " << x.values.size() << " values differ";
  }
}

}  // namespace brash::test
