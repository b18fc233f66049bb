#include "vtk_writer.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <fstream>

#include "errors.h"

namespace brash::app {

void write_shell_vtu(const std::filesystem::path& file, const fem::TriangleMesh& mesh,
                     const std::vector<PointArray>& arrays) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& p : mesh.nodes) points->InsertNextPoint(p.x(), p.y(), p.z());
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  grid->Allocate(vtkIdType(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    grid->InsertNextCell(VTK_TRIANGLE, 3, ids);
  }
  for (const PointArray& a : arrays) {
    vtkNew<vtkDoubleArray> arr;
    arr->SetName(a.name.c_str());
    arr->SetNumberOfComponents(a.components);
    arr->SetNumberOfTuples(vtkIdType(mesh.nodes.size()));
    for (std::size_t k = 0; k < a.values.size(); ++k) arr->SetValue(vtkIdType(k), a.values[k]);
    grid->GetPointData()->AddArray(arr);
  }
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(file.string().c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1) throw InputError(file.string() + ": cannot write the VTK file");
}

void write_pvd(const std::filesystem::path& file, const std::vector<std::pair<double, std::string>>& entries) {
  std::ofstream out(file);
  if (!out) throw InputError(file.string() + ": cannot write the VTK collection");
  out.precision(17);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <Collection>\n";
  for (const auto& [t, f] : entries) out << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << f << "\"/>\n";
  out << "  </Collection>\n</VTKFile>\n";
}

}  // namespace brash::app
