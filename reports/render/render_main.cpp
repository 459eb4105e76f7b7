// valvesph-render --job JOB.json: draws the report's point pictures off screen with VTK and
// writes PNGs plus render_result.json ({picture stem: "" or why it failed}) beside the job.
// Debian's VTK renders through X: valvesph-report runs this under xvfb-run without a display.
#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkCamera.h>
#include <vtkCell.h>
#include <vtkCellArray.h>
#include <vtkColorTransferFunction.h>
#include <vtkDelaunay2D.h>
#include <vtkDoubleArray.h>
#include <vtkGaussianKernel.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPointInterpolator.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkPolyDataReader.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "valvesph/core/atomic.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/config.hpp"

namespace fs = std::filesystem;
using vsph::json;

namespace {

// Sequential blue-to-red ramp for magnitudes (stress, TAWSS, OSI, ECAP).
void fill_ramp(vtkLookupTable* lut, double lo, double hi) {
  vtkNew<vtkColorTransferFunction> ctf;
  ctf->SetColorSpaceToDiverging();
  ctf->AddRGBPoint(0.0, 0.23, 0.30, 0.75);
  ctf->AddRGBPoint(0.5, 0.87, 0.87, 0.87);
  ctf->AddRGBPoint(1.0, 0.71, 0.02, 0.15);
  lut->SetNumberOfTableValues(256);
  for (int i = 0; i < 256; ++i) {
    double rgb[3];
    ctf->GetColor(i / 255.0, rgb);
    lut->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  lut->SetTableRange(lo, hi);
}

// Pixel variation of the rendered image: a blank picture must not pass as a picture.
bool has_content(vtkImageData* img) {
  auto* px = vtkUnsignedCharArray::SafeDownCast(img->GetPointData()->GetScalars());
  if (!px || px->GetNumberOfTuples() == 0) return false;
  int nc = px->GetNumberOfComponents();
  const unsigned char* first = px->GetPointer(0);
  for (vtkIdType i = 1; i < px->GetNumberOfTuples(); ++i)
    for (int c = 0; c < nc; ++c)
      if (px->GetPointer(0)[i * nc + c] != first[c]) return true;
  return false;
}

vtkSmartPointer<vtkPolyData> read_legacy(const std::string& file) {
  vtkNew<vtkPolyDataReader> r;
  r->SetFileName(file.c_str());
  r->ReadAllVectorsOn();
  r->ReadAllScalarsOn();
  r->Update();
  return r->GetOutput();
}

// One leaflet sheet: Delaunay triangles of its chart, placed at the deformed positions; a
// triangle with a reference edge longer than max_edge spans a gap of the leaflet: dropped.
vtkSmartPointer<vtkPolyData> sheet(const std::string& file, double max_edge) {
  auto chart = read_legacy(file);
  vtkNew<vtkDelaunay2D> del;
  del->SetInputData(chart);
  del->Update();
  vtkPolyData* tri = del->GetOutput();
  auto* def = chart->GetPointData()->GetArray("deformed");
  auto* ref = chart->GetPointData()->GetArray("reference");
  auto* val = chart->GetPointData()->GetArray("value");
  if (!def || !ref || !val) throw std::runtime_error(file + ": no deformed, reference or value");
  vtkNew<vtkPoints> pts;
  for (vtkIdType i = 0; i < chart->GetNumberOfPoints(); ++i)
    pts->InsertNextPoint(def->GetTuple3(i));
  vtkNew<vtkCellArray> polys;
  auto dist = [&](vtkIdType a, vtkIdType b) {
    double pa[3], pb[3];
    ref->GetTuple(a, pa);
    ref->GetTuple(b, pb);
    return std::sqrt(vtkMath::Distance2BetweenPoints(pa, pb));
  };
  for (vtkIdType c = 0; c < tri->GetNumberOfCells(); ++c) {
    vtkCell* cell = tri->GetCell(c);
    if (cell->GetNumberOfPoints() != 3) continue;
    vtkIdType a = cell->GetPointId(0), b = cell->GetPointId(1), d = cell->GetPointId(2);
    if (dist(a, b) > max_edge || dist(b, d) > max_edge || dist(a, d) > max_edge) continue;
    vtkIdType ids[3] = {a, b, d};
    polys->InsertNextCell(3, ids);
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(pts);
  out->SetPolys(polys);
  vtkNew<vtkDoubleArray> v;
  v->DeepCopy(val);
  v->SetName("value");
  out->GetPointData()->SetScalars(v);
  return out;
}

// The picture's geometry: points, leaflet sheets, or a surface carrying the points' values.
vtkSmartPointer<vtkPolyData> geometry(const json& p, bool& surface) {
  const std::string kind = p.value("kind", "points");
  const auto& inputs = p.at("inputs");
  surface = kind != "points";
  if (kind == "sheets") {
    vtkNew<vtkAppendPolyData> all;
    for (const auto& f : inputs) all->AddInputData(sheet(f.get<std::string>(), p.at("max_edge")));
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputConnection(all->GetOutputPort());
    normals->SplittingOff();
    normals->Update();
    return normals->GetOutput();
  }
  auto points = read_legacy(inputs.at(0).get<std::string>());
  if (kind == "points") return points;
  vtkNew<vtkXMLPolyDataReader> sr;
  sr->SetFileName(p.at("surface").get<std::string>().c_str());
  sr->Update();
  if (sr->GetOutput()->GetNumberOfPoints() == 0)
    throw std::runtime_error("no surface in " + p.at("surface").get<std::string>());
  vtkNew<vtkGaussianKernel> kernel;
  kernel->SetRadius(p.at("radius").get<double>());
  kernel->SetSharpness(2.0);
  vtkNew<vtkPointInterpolator> interp;
  interp->SetInputData(sr->GetOutput());
  interp->SetSourceData(points);
  interp->SetKernel(kernel);
  interp->SetNullPointsStrategyToClosestPoint();
  interp->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(interp->GetOutput());
  out->GetPointData()->SetActiveScalars("value");
  return out;
}

std::string render_one(const json& p, vtkRenderWindow* win, int width, int height) {
  bool surface = false;
  vtkSmartPointer<vtkPolyData> data = geometry(p, surface);
  if (!data || data->GetNumberOfPoints() == 0 || !data->GetPointData()->GetScalars())
    return "nothing to draw in " + p.at("inputs").dump();
  if (surface && data->GetNumberOfPolys() == 0) return "the surface has no triangles";
  double range[2];
  data->GetPointData()->GetScalars()->GetRange(range);
  auto r = p.at("range");
  if (r[0].get<double>() < r[1].get<double>()) range[0] = r[0], range[1] = r[1];
  if (range[1] <= range[0]) range[1] = range[0] + 1.0;
  bool categorical = p.at("categorical").get<bool>();

  vtkNew<vtkLookupTable> lut;
  if (categorical) {
    lut->SetNumberOfTableValues(2);
    lut->SetTableValue(0, 0.78, 0.78, 0.78, 1.0);
    lut->SetTableValue(1, 0.85, 0.10, 0.10, 1.0);
    lut->SetTableRange(0, 1);
  } else {
    fill_ramp(lut, range[0], range[1]);
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  mapper->SetLookupTable(lut);
  mapper->SetScalarRange(categorical ? 0 : range[0], categorical ? 1 : range[1]);
  mapper->ScalarVisibilityOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  double diag = data->GetLength();
  if (surface) {
    mapper->InterpolateScalarsBeforeMappingOn();
    actor->GetProperty()->SetInterpolationToGouraud();
    actor->GetProperty()->SetAmbient(0.25);
    actor->GetProperty()->SetDiffuse(0.8);
  } else {
    actor->GetProperty()->SetRenderPointsAsSpheres(true);
    actor->GetProperty()->SetPointSize(data->GetNumberOfPoints() > 20000 ? 3.0f : 6.0f);
  }

  vtkNew<vtkRenderer> ren;
  ren->SetBackground(1.0, 1.0, 1.0);
  ren->AddActor(actor);
  vtkNew<vtkTextActor> title;
  title->SetInput(p.at("title").get<std::string>().c_str());
  title->GetTextProperty()->SetFontSize(std::max(11, width / 48));
  title->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  title->SetDisplayPosition(12, height - 30);
  ren->AddActor2D(title);
  vtkNew<vtkScalarBarActor> bar;
  if (!categorical) {
    bar->SetLookupTable(lut);
    bar->SetTitle(p.at("scalar_title").get<std::string>().c_str());
    bar->SetNumberOfLabels(5);
    bar->SetWidth(0.11);
    bar->SetHeight(0.6);
    bar->SetPosition(0.84, 0.15);
    bar->GetTitleTextProperty()->SetColor(0.1, 0.1, 0.1);
    bar->GetLabelTextProperty()->SetColor(0.1, 0.1, 0.1);
    bar->GetTitleTextProperty()->SetFontSize(std::max(10, width / 64));
    bar->GetLabelTextProperty()->SetFontSize(std::max(10, width / 64));
    bar->UnconstrainedFontSizeOn();
    ren->AddActor2D(bar);
  }
  auto d = p.at("direction"), up = p.at("up");
  double c[3];
  data->GetCenter(c);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetFocalPoint(c);
  cam->SetPosition(c[0] + d[0].get<double>() * diag, c[1] + d[1].get<double>() * diag,
                   c[2] + d[2].get<double>() * diag);
  cam->SetViewUp(up[0].get<double>(), up[1].get<double>(), up[2].get<double>());
  ren->ResetCamera();
  // Room for the title above and the colour bar to the right.
  cam->Zoom(0.85);

  win->GetRenderers()->RemoveAllItems();
  win->AddRenderer(ren);
  win->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  if (!has_content(grab->GetOutput())) return "the rendered image is blank";
  std::string out = p.at("output").get<std::string>();
  vsph::AtomicPath tmp(out);
  vtkNew<vtkPNGWriter> png;
  png->SetFileName(tmp.tmp().c_str());
  png->SetInputConnection(grab->GetOutputPort());
  png->Write();
  if (!fs::exists(tmp.tmp())) return "the PNG writer wrote nothing";
  tmp.commit();
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 || std::string(argv[1]) != "--job") {
    std::cerr << "usage: valvesph-render --job JOB.json\n";
    return 2;
  }
  try {
    fs::path job_file = argv[2];
    json job = vsph::read_json_file(job_file.string());
    int w = job.at("width"), h = job.at("height");
    json result = json::object();
    // One window (one X connection) for every picture; results are written after each one so
    // that pictures finished before a crash still count.
    vtkNew<vtkRenderWindow> win;
    win->SetOffScreenRendering(1);
    win->SetSize(w, h);
    for (const auto& p : job.at("pictures")) {
      std::string stem = fs::path(p.at("output").get<std::string>()).stem().string();
      try {
        result[stem] = render_one(p, win, w, h);
      } catch (const std::exception& e) {
        result[stem] = std::string("render error: ") + e.what();
      }
      vsph::write_file_atomic(job_file.parent_path() / "render_result.json", result.dump(2));
    }
  } catch (const std::exception& e) {
    std::cerr << "valvesph-render: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
