#include "brash/app/output/vtk_writer.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <fstream>

#include "brash/app/errors.h"

namespace brash::app {

namespace {

void add_arrays(vtkDataSetAttributes* attr, const std::vector<PointArray>& arrays, vtkIdType n) {
  for (const PointArray& a : arrays) {
    vtkNew<vtkDoubleArray> arr;
    arr->SetName(a.name.c_str());
    arr->SetNumberOfComponents(a.components);
    arr->SetNumberOfTuples(n);
    for (std::size_t k = 0; k < a.values.size(); ++k) arr->SetValue(vtkIdType(k), a.values[k]);
    attr->AddArray(arr);
  }
}

// The grid's points from x, y, z triples.
void set_points(vtkUnstructuredGrid* grid, const std::vector<double>& xyz) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (std::size_t k = 0; k + 2 < xyz.size(); k += 3) points->InsertNextPoint(xyz[k], xyz[k + 1], xyz[k + 2]);
  grid->SetPoints(points);
}

void write_grid(const std::filesystem::path& file, vtkUnstructuredGrid* grid) {
  vtkObject::GlobalWarningDisplayOff();  // a failed write is reported once, by the exception below
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(file.string().c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1) throw OutputError(file.string() + ": cannot write the VTK file");
}

}  // namespace

void write_shell_vtu(const std::filesystem::path& file, const fem::TriangleMesh& mesh,
                     const std::vector<PointArray>& arrays, const std::vector<PointArray>& cell_arrays,
                     const std::vector<double>* displacement) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (std::size_t k = 0; k < mesh.nodes.size(); ++k) {
    Eigen::Vector3d p = mesh.nodes[k];
    if (displacement)
      p += Eigen::Vector3d((*displacement)[3 * k], (*displacement)[3 * k + 1], (*displacement)[3 * k + 2]);
    points->InsertNextPoint(p.x(), p.y(), p.z());
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  grid->Allocate(vtkIdType(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    grid->InsertNextCell(VTK_TRIANGLE, 3, ids);
  }
  add_arrays(grid->GetPointData(), arrays, vtkIdType(mesh.nodes.size()));
  add_arrays(grid->GetCellData(), cell_arrays, vtkIdType(mesh.triangles.size()));
  write_grid(file, grid);
}

void write_points_vtu(const std::filesystem::path& file, const std::vector<double>& xyz,
                      const std::vector<PointArray>& arrays) {
  const vtkIdType n = vtkIdType(xyz.size() / 3);
  vtkNew<vtkUnstructuredGrid> grid;
  set_points(grid, xyz);
  grid->Allocate(n);
  for (vtkIdType k = 0; k < n; ++k) grid->InsertNextCell(VTK_VERTEX, 1, &k);
  add_arrays(grid->GetPointData(), arrays, n);
  write_grid(file, grid);
}

void write_pvd(const std::filesystem::path& file,
               const std::vector<std::pair<double, std::string>>& entries) {
  std::ofstream out(file);
  if (!out) throw OutputError(file.string() + ": cannot write the VTK collection");
  out.precision(17);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <Collection>\n";
  for (const auto& [t, f] : entries)
    out << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << f << "\"/>\n";
  out << "  </Collection>\n</VTKFile>\n";
  out.close();
  if (out.fail()) throw OutputError(file.string() + ": writing the VTK collection failed");
}

void write_lines_vtu(const std::filesystem::path& file, const std::vector<double>& xyz,
                     const std::vector<std::array<int, 2>>& lines,
                     const std::vector<PointArray>& cell_arrays) {
  vtkNew<vtkUnstructuredGrid> grid;
  set_points(grid, xyz);
  grid->Allocate(vtkIdType(lines.size()));
  for (const auto& l : lines) {
    const vtkIdType ids[2] = {l[0], l[1]};
    grid->InsertNextCell(VTK_LINE, 2, ids);
  }
  add_arrays(grid->GetCellData(), cell_arrays, vtkIdType(lines.size()));
  write_grid(file, grid);
}

}  // namespace brash::app
