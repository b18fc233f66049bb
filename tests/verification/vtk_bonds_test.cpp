// bonds.pvd (docs/design/INTERFACE.md "Outputs"): read back with VTK's XML reader (the one ParaView uses), a frame
// has one line cell per bond between the particle centres, points at the particle positions of
// particles.pvd's frame, and cell arrays sigma_max, tau_max, normal_force and broken, whose count of
// broken bonds equals /bonds/broken at that time; an intact bond's sigma_max is its outer-fibre
// stress F_n/A + |M_b|·R_b/I ≥ F_n/A.
#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cmath>

#include "brash_test_support.h"

using namespace brash;

TEST(VtkBonds, FramesReadBackWithTheBondState) {
  const std::filesystem::path dir = test::fresh_dir("vtk_bonds");
  const test::CommandResult r =
      test::run_brash("run " + (test::scenes_dir() / "level_ice_pile.toml").string() +
                      " --set run.duration=0.8 --set output.vtk_interval=0.2 -o " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double n_bonds = test::read_double_attribute(dir / "history.h5", "n_bonds");
  const test::Dataset t = test::read_dataset(dir / "history.h5", "/time");
  const test::Dataset broken = test::read_dataset(dir / "history.h5", "/bonds/broken");
  ASSERT_TRUE(std::filesystem::exists(dir / "vtk" / "bonds.pvd"));
  for (int frame : {1, 3}) {
    char name[64];
    std::snprintf(name, sizeof name, "bonds_%05d.vtu", frame);
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName((dir / "vtk" / name).string().c_str());
    reader->Update();
    vtkUnstructuredGrid* g = reader->GetOutput();
    ASSERT_TRUE(std::filesystem::exists(dir / "vtk" / name)) << name;
    ASSERT_EQ(double(g->GetNumberOfCells()), n_bonds) << name;
    std::snprintf(name, sizeof name, "particles_%05d.vtu", frame);
    vtkNew<vtkXMLUnstructuredGridReader> pr;
    pr->SetFileName((dir / "vtk" / name).string().c_str());
    pr->Update();
    ASSERT_EQ(g->GetNumberOfPoints(), pr->GetOutput()->GetNumberOfPoints());
    vtkDataArray* b = g->GetCellData()->GetArray("broken");
    vtkDataArray* sigma = g->GetCellData()->GetArray("sigma_max");
    vtkDataArray* fn = g->GetCellData()->GetArray("normal_force");
    ASSERT_NE(b, nullptr);
    ASSERT_NE(sigma, nullptr);
    ASSERT_NE(fn, nullptr);
    ASSERT_NE(g->GetCellData()->GetArray("tau_max"), nullptr);
    double n_broken = 0.0;
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) {
      n_broken += b->GetTuple1(c);
      g->GetCellPoints(c, ids);
      ASSERT_EQ(ids->GetNumberOfIds(), 2);
      double pa[3], pb[3];
      g->GetPoint(ids->GetId(0), pa);
      g->GetPoint(ids->GetId(1), pb);
      const double len =
          std::sqrt(std::pow(pa[0] - pb[0], 2) + std::pow(pa[1] - pb[1], 2) + std::pow(pa[2] - pb[2], 2));
      if (b->GetTuple1(c) == 0.0) {
        EXPECT_NEAR(len, 2.0 * 0.05, 0.01) << "an intact bond joins two face neighbours (2R = 0.1 m)";
        const double area = M_PI * 0.05 * 0.05;
        EXPECT_GE(sigma->GetTuple1(c), fn->GetTuple1(c) / area - 1e-6 * std::abs(fn->GetTuple1(c) / area));
      }
    }
    // /bonds/broken at the frame's time (frames every 0.2 s).
    std::size_t row = 0;
    while (row + 1 < t.values.size() && t.values[row] < 0.2 * frame - 1e-9) ++row;
    EXPECT_EQ(n_broken, broken.values[row]) << "frame " << frame;
  }
}
