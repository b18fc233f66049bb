// history.h5 written through HistoryWriter reads back with the HDF5 library: values, shapes, units.
#include <gtest/gtest.h>

#include "brash/app/output/history_writer.h"
#include "brash_test_support.h"

using namespace brash;

TEST(HistoryWriter, RowsUnitsAndAttributesReadBack) {
  const auto dir = test::fresh_dir("history_writer");
  const auto file = dir / "history.h5";
  {
    app::RootAttributes a;
    a.version = "test";
    a.scene = "[run]\nduration = 1.0\n";
    a.dt = 1e-3;
    a.n_particles = 2;
    app::HistoryWriter w;
    const app::SeriesId time = w.add({"/time", "s", {}});
    const app::SeriesId position = w.add({"/particles/position", "m", {2, 3}});
    w.add_fixed("/particles/id", "1", std::vector<std::int64_t>{4, 9});
    w.create(file, a);
    for (int r = 0; r < 2500; ++r) {
      const double t = 1e-3 * (r + 1);
      double pos[6];
      for (int k = 0; k < 6; ++k) pos[k] = r * 10.0 + k;
      w.append(time, &t);
      w.append(position, pos);
      w.end_sample();
      if (r == 1000) w.flush();
    }
    w.close(12.5);
  }
  const test::Dataset t = test::read_dataset(file, "/time");
  ASSERT_EQ(t.dims, std::vector<std::uint64_t>{2500});
  EXPECT_EQ(t.units, "s");
  EXPECT_DOUBLE_EQ(t.values[2499], 2.5);
  const test::Dataset p = test::read_dataset(file, "/particles/position");
  ASSERT_EQ(p.dims, (std::vector<std::uint64_t>{2500, 2, 3}));
  EXPECT_DOUBLE_EQ(p.values[6 * 1234 + 5], 12345.0);
  EXPECT_EQ(test::read_dataset(file, "/particles/id").values, (std::vector<double>{4, 9}));
  EXPECT_DOUBLE_EQ(test::read_double_attribute(file, "wall_time"), 12.5);
  EXPECT_DOUBLE_EQ(test::read_double_attribute(file, "dt"), 1e-3);
}
