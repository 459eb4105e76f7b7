#include "valvesph/particle_gen/surface_io.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>

#include "valvesph/core/check.hpp"

namespace vsph::pgen {

TriMesh read_surface(const fs::path& path, double to_metres) {
  VSPH_CHECK(fs::is_regular_file(path), path.string() << ": surface file does not exist");
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  vtkSmartPointer<vtkPolyData> poly;
  if (ext == ".vtp") {
    vtkNew<vtkXMLPolyDataReader> r;
    r->SetFileName(path.string().c_str());
    r->Update();
    VSPH_CHECK(r->GetErrorCode() == 0 && r->GetOutput(), path.string() << ": not readable VTP");
    poly = r->GetOutput();
  } else if (ext == ".stl") {
    vtkNew<vtkSTLReader> r;
    r->SetFileName(path.string().c_str());
    r->MergingOn();
    r->Update();
    poly = r->GetOutput();
  } else {
    VSPH_FAIL(path.string() << ": unsupported surface format '" << ext << "' (use .vtp or .stl)");
  }
  VSPH_CHECK(poly && poly->GetNumberOfPolys() > 0, path.string() << ": surface has no polygons");
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputData(poly);
  tri->PassLinesOff();
  tri->PassVertsOff();
  tri->Update();
  vtkPolyData* t = tri->GetOutput();

  TriMesh m;
  m.name = path.stem().string();
  const vtkIdType np = t->GetNumberOfPoints();
  m.points.resize(np);
  for (vtkIdType i = 0; i < np; ++i) {
    double p[3];
    t->GetPoint(i, p);
    m.points[i] = Vec3(p[0], p[1], p[2]) * to_metres;
  }
  vtkCellArray* polys = t->GetPolys();
  polys->InitTraversal();
  vtkNew<vtkIdList> ids;
  while (polys->GetNextCell(ids)) {
    VSPH_CHECK(ids->GetNumberOfIds() == 3, path.string() << ": polygon is not a triangle");
    m.tris.push_back({int(ids->GetId(0)), int(ids->GetId(1)), int(ids->GetId(2))});
  }
  if (vtkDataArray* th = t->GetPointData()->GetArray("thickness_mm")) {
    m.point_thickness.resize(np);
    for (vtkIdType i = 0; i < np; ++i) {
      // Checked where it is used (thickness_source segmented): borders may carry 0.
      m.point_thickness[i] = th->GetTuple1(i) * 1e-3;
    }
  }
  // Cell data of polygons survive triangulation (each triangle inherits its polygon's value).
  if (vtkDataArray* rg = t->GetCellData()->GetArray("region")) {
    const vtkIdType nc = t->GetNumberOfCells();
    std::vector<int> all(nc);
    for (vtkIdType i = 0; i < nc; ++i) all[i] = static_cast<int>(rg->GetTuple1(i));
    // Only polygons were passed, so cells are exactly the triangles in order.
    VSPH_CHECK(static_cast<size_t>(nc) == m.tris.size(),
               path.string() << ": region array does not match the triangles");
    m.cell_region = std::move(all);
  }
  if (vtkDataArray* op = t->GetCellData()->GetArray("opening_id")) {
    VSPH_CHECK(static_cast<size_t>(t->GetNumberOfCells()) == m.tris.size(),
               path.string() << ": opening_id array does not match the triangles");
    m.cell_opening.resize(m.tris.size());
    for (size_t i = 0; i < m.tris.size(); ++i) m.cell_opening[i] = int(op->GetTuple1(vtkIdType(i)));
  }
  return m;
}

void write_surface_vtp(const fs::path& path, const TriMesh& m) {
  vtkNew<vtkPoints> pts;
  for (const auto& p : m.points) pts->InsertNextPoint(p.x() * 1e3, p.y() * 1e3, p.z() * 1e3);
  vtkNew<vtkCellArray> cells;
  for (const auto& t : m.tris) {
    vtkIdType ids[3] = {t[0], t[1], t[2]};
    cells->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetPolys(cells);
  if (!m.point_thickness.empty()) {
    vtkNew<vtkDoubleArray> th;
    th->SetName("thickness_mm");
    for (double v : m.point_thickness) th->InsertNextValue(v * 1e3);
    poly->GetPointData()->AddArray(th);
  }
  if (!m.cell_region.empty()) {
    vtkNew<vtkIntArray> rg;
    rg->SetName("region");
    for (int v : m.cell_region) rg->InsertNextValue(v);
    poly->GetCellData()->AddArray(rg);
  }
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetFileName(path.string().c_str());
  w->SetInputData(poly);
  VSPH_CHECK(w->Write() == 1, path.string() << ": cannot write VTP");
}

}  // namespace vsph::pgen
