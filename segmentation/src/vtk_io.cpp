// The one translation unit that includes VTK: the pipeline's surface reader and writer, and
// the label surface.
#include "valvesph/segmentation/vtk_io.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCleanPolyData.h>
#include <vtkDataArray.h>
#include <vtkDiscreteFlyingEdges3D.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkOBJReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataConnectivityFilter.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkWindowedSincPolyDataFilter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>

#include "valvesph/core/check.hpp"

namespace vsph::seg {
namespace {

template <class T>
using Ptr = vtkSmartPointer<T>;

std::string lower_ext(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

TriMesh to_mesh(vtkPolyData* pd) {
  TriMesh m;
  m.points.resize(pd->GetNumberOfPoints());
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i) {
    double x[3];
    pd->GetPoint(i, x);
    m.points[i] = Vector3d(x[0], x[1], x[2]);
  }
  vtkCellArray* polys = pd->GetPolys();
  polys->InitTraversal();
  vtkIdType n;
  const vtkIdType* ids;
  while (polys->GetNextCell(n, ids))
    if (n == 3)
      m.tris.push_back(
          {static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2])});
  // Single-component fields travel along: point fields as double, cell fields as int.
  for (int a = 0; a < pd->GetPointData()->GetNumberOfArrays(); ++a) {
    vtkDataArray* arr = pd->GetPointData()->GetArray(a);
    if (!arr || !arr->GetName() || arr->GetNumberOfComponents() != 1) continue;
    auto& v = m.point_data[arr->GetName()];
    for (vtkIdType i = 0; i < arr->GetNumberOfTuples(); ++i) v.push_back(arr->GetTuple1(i));
  }
  if (pd->GetNumberOfPolys() == pd->GetNumberOfCells())
    for (int a = 0; a < pd->GetCellData()->GetNumberOfArrays(); ++a) {
      vtkDataArray* arr = pd->GetCellData()->GetArray(a);
      if (!arr || !arr->GetName() || arr->GetNumberOfComponents() != 1) continue;
      auto& v = m.cell_data[arr->GetName()];
      for (vtkIdType i = 0; i < arr->GetNumberOfTuples(); ++i)
        v.push_back(static_cast<int>(arr->GetTuple1(i)));
    }
  return m;
}

Ptr<vtkPolyData> clean_triangles(vtkAlgorithmOutput* in) {
  auto tri = Ptr<vtkTriangleFilter>::New();
  tri->SetInputConnection(in);
  tri->PassLinesOff();
  tri->PassVertsOff();
  auto clean = Ptr<vtkCleanPolyData>::New();
  clean->SetInputConnection(tri->GetOutputPort());
  clean->PointMergingOn();
  clean->SetTolerance(0.0);
  clean->Update();
  Ptr<vtkPolyData> out = clean->GetOutput();
  return out;
}

void write_polydata(vtkPolyData* pd, const std::filesystem::path& path) {
  auto w = Ptr<vtkXMLPolyDataWriter>::New();
  w->SetFileName(path.string().c_str());
  w->SetInputData(pd);
  w->SetDataModeToBinary();
  VSPH_CHECK(w->Write() == 1, path.string() << ": cannot write VTK PolyData");
}

}  // namespace

TriMesh read_surface(const std::filesystem::path& path) {
  const std::string f = path.string();
  VSPH_CHECK(std::filesystem::is_regular_file(path), f << ": surface file does not exist");
  vtkObject::GlobalWarningDisplayOff();
  const std::string e = lower_ext(path);
  Ptr<vtkAlgorithm> reader;
  if (e == ".stl") {
    auto r = Ptr<vtkSTLReader>::New();
    r->SetFileName(f.c_str());
    reader = r;
  } else if (e == ".vtp") {
    auto r = Ptr<vtkXMLPolyDataReader>::New();
    r->SetFileName(f.c_str());
    reader = r;
  } else if (e == ".vtk") {
    auto r = Ptr<vtkPolyDataReader>::New();
    r->SetFileName(f.c_str());
    reader = r;
  } else if (e == ".obj") {
    auto r = Ptr<vtkOBJReader>::New();
    r->SetFileName(f.c_str());
    reader = r;
  } else {
    VSPH_FAIL(f << ": unsupported surface format '" << e << "' (use .stl, .vtp, .vtk or .obj)");
  }
  reader->Update();
  VSPH_CHECK(reader->GetErrorCode() == 0,
             f << ": cannot read surface (VTK error code " << reader->GetErrorCode() << ")");
  Ptr<vtkPolyData> pd = clean_triangles(reader->GetOutputPort());
  TriMesh m = to_mesh(pd);
  m.name = path.stem().string();
  VSPH_CHECK(!m.tris.empty(), f << ": no triangles read (file empty, truncated or not a surface)");
  VSPH_CHECK(pd->GetCellData()->GetNumberOfArrays() == 0 ||
                 pd->GetNumberOfPolys() == pd->GetNumberOfCells(),
             f << ": cell data does not match the triangles (degenerate triangles)");
  for (const auto& p : m.points)
    VSPH_CHECK(p.allFinite(), f << ": surface has non-finite coordinates");
  return m;
}

void write_vtp(const TriMesh& m, const std::filesystem::path& path) {
  auto pd = Ptr<vtkPolyData>::New();
  auto pts = Ptr<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  for (const auto& p : m.points) pts->InsertNextPoint(p.x(), p.y(), p.z());
  auto polys = Ptr<vtkCellArray>::New();
  for (const auto& t : m.tris) {
    vtkIdType ids[3] = {t[0], t[1], t[2]};
    polys->InsertNextCell(3, ids);
  }
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  for (const auto& [name, v] : m.point_data) {
    VSPH_CHECK(v.size() == m.points.size(), "point field " << name << " has the wrong size");
    auto a = Ptr<vtkDoubleArray>::New();
    a->SetName(name.c_str());
    for (double x : v) a->InsertNextValue(x);
    pd->GetPointData()->AddArray(a);
  }
  for (const auto& [name, v] : m.cell_data) {
    VSPH_CHECK(v.size() == m.tris.size(), "cell field " << name << " has the wrong size");
    auto a = Ptr<vtkIntArray>::New();
    a->SetName(name.c_str());
    for (int x : v) a->InsertNextValue(x);
    pd->GetCellData()->AddArray(a);
  }
  write_polydata(pd, path);
}

void write_vtp(const Polyline& p, const std::filesystem::path& path) {
  auto pd = Ptr<vtkPolyData>::New();
  auto pts = Ptr<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  for (const auto& x : p.points) pts->InsertNextPoint(x.x(), x.y(), x.z());
  auto lines = Ptr<vtkCellArray>::New();
  std::vector<vtkIdType> ids;
  for (size_t i = 0; i < p.points.size(); ++i) ids.push_back(static_cast<vtkIdType>(i));
  if (p.closed && !ids.empty()) ids.push_back(0);
  lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  pd->SetPoints(pts);
  pd->SetLines(lines);
  write_polydata(pd, path);
}

TriMesh label_surface(const LabelGrid& g, int32_t label, const SurfaceOptions& o) {
  // Bounding box of the label, padded by one voxel so the surface closes at the image edge.
  Eigen::Vector3i lo = g.size, hi(-1, -1, -1);
  for (size_t idx = 0; idx < g.labels.size(); ++idx)
    if (g.labels[idx] == label) {
      Eigen::Vector3i c = g.ijk(idx);
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
    }
  VSPH_CHECK(hi.x() >= 0, g.source.string() << ": label " << label << " is absent");
  lo -= Eigen::Vector3i::Ones();
  hi += Eigen::Vector3i::Ones();
  Eigen::Vector3i n = hi - lo + Eigen::Vector3i::Ones();
  auto img = Ptr<vtkImageData>::New();
  img->SetDimensions(n.x(), n.y(), n.z());
  img->SetSpacing(g.spacing.x(), g.spacing.y(), g.spacing.z());
  img->SetOrigin(0, 0, 0);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* buf = static_cast<unsigned char*>(img->GetScalarPointer());
  for (int k = 0; k < n.z(); ++k)
    for (int j = 0; j < n.y(); ++j)
      for (int i = 0; i < n.x(); ++i) {
        int gi = i + lo.x(), gj = j + lo.y(), gk = k + lo.z();
        bool in = g.inside(gi, gj, gk) && g.labels[g.index(gi, gj, gk)] == label;
        buf[i + static_cast<size_t>(n.x()) * (j + static_cast<size_t>(n.y()) * k)] = in ? 1 : 0;
      }
  auto fe = Ptr<vtkDiscreteFlyingEdges3D>::New();
  fe->SetInputData(img);
  fe->SetValue(0, 1);
  fe->ComputeNormalsOff();
  fe->ComputeGradientsOff();
  fe->ComputeScalarsOff();
  auto conn = Ptr<vtkPolyDataConnectivityFilter>::New();
  conn->SetInputConnection(fe->GetOutputPort());
  conn->SetExtractionModeToLargestRegion();
  auto clean = Ptr<vtkCleanPolyData>::New();
  clean->SetInputConnection(conn->GetOutputPort());
  vtkAlgorithm* last = clean;
  auto sinc = Ptr<vtkWindowedSincPolyDataFilter>::New();
  if (o.smoothing_iterations > 0) {
    sinc->SetInputConnection(clean->GetOutputPort());
    sinc->SetNumberOfIterations(o.smoothing_iterations);
    sinc->SetPassBand(o.passband);
    sinc->BoundarySmoothingOff();
    sinc->FeatureEdgeSmoothingOff();
    sinc->NonManifoldSmoothingOn();
    sinc->NormalizeCoordinatesOn();
    last = sinc;
  }
  last->Update();
  TriMesh m = to_mesh(vtkPolyData::SafeDownCast(last->GetOutputDataObject(0)));
  VSPH_CHECK(!m.tris.empty(), g.source.string() << ": label " << label << " gives no surface");
  const Vector3d off = g.spacing.cwiseProduct(lo.cast<double>());
  for (auto& p : m.points) p = g.origin + g.direction * (p + off);
  if (signed_volume(m) < 0) flip_orientation(m);
  return m;
}

}  // namespace vsph::seg
