// The one translation unit that includes ITK: label maps in any format ITK reads.
#include <fcntl.h>
#include <itkImageFileReader.h>
#include <itkMetaDataObject.h>
#include <itkVectorImage.h>
#include <unistd.h>

#include <cmath>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "valvesph/core/check.hpp"
#include "valvesph/core/memory.hpp"
#include "valvesph/segmentation/image_header.hpp"
#include "valvesph/segmentation/label_grid.hpp"

namespace vsph::seg {

namespace {

// 3D Slicer's segment keys: Segment<N>_Name, Segment<N>_LabelValue, Segment<N>_Layer.
std::vector<Segment> slicer_segments(const itk::MetaDataDictionary& dict, const std::string& f) {
  std::map<int, std::map<std::string, std::string>> by_index;
  const std::regex key(R"(Segment(\d+)_(Name|LabelValue|Layer))");
  for (const auto& k : dict.GetKeys()) {
    std::smatch m;
    std::string v;
    if (std::regex_match(k, m, key) && itk::ExposeMetaData<std::string>(dict, k, v))
      by_index[std::stoi(m[1])][m[2]] = v;
  }
  std::vector<Segment> out;
  for (auto& [i, kv] : by_index) {
    Segment s;
    VSPH_CHECK(kv.count("Name"), f << ": Segment" << i << "_Name is missing");
    s.name = kv["Name"];
    try {
      if (kv.count("LabelValue")) s.value = std::stoi(kv["LabelValue"]);
      if (kv.count("Layer")) s.layer = std::stoi(kv["Layer"]);
    } catch (const std::exception&) {
      VSPH_FAIL(f << ": Segment" << i << "_LabelValue or _Layer is not an integer");
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace

LabelGrid read_label_map(const std::filesystem::path& path) {
  const std::string f = path.string();
  VSPH_CHECK(std::filesystem::is_regular_file(path), f << ": label map does not exist");
  // What ITK would repair quietly (short data, bad spacing) or allocate regardless.
  const ImageHeader header = read_image_header(path);
  const uint64_t available = available_memory_bytes();
  check_image_header(header, path, available);
  const auto out_of_memory = [&] {
    const uint64_t need = read_memory_bytes(header) / 1000000;
    VSPH_FAIL(f << ": not enough memory to read the label map ("
                << (need ? "it needs about " + std::to_string(need) + " MB, " : "")
                << available / 1000000 << " MB available)");
  };
  using Image = itk::VectorImage<float, 3>;
  auto reader = itk::ImageFileReader<Image>::New();
  reader->SetFileName(f);
  // Some ITK readers (MetaIO) also print to stderr; keep the stage's one-line error contract.
  const int saved = ::dup(2);
  const int devnull = ::open("/dev/null", O_WRONLY);
  if (saved >= 0 && devnull >= 0) ::dup2(devnull, 2);
  auto restore = [&] {
    if (saved >= 0 && devnull >= 0) ::dup2(saved, 2);
    if (saved >= 0) ::close(saved);
    if (devnull >= 0) ::close(devnull);
  };
  try {
    reader->Update();
    restore();
  } catch (const itk::ExceptionObject& e) {
    restore();
    std::string d = e.GetDescription();
    for (char& ch : d)
      if (ch == '\n' || ch == '\r') ch = ' ';
    VSPH_FAIL(f << ": cannot read label map (" << d << ")");
  } catch (const std::bad_alloc&) {
    restore();
    out_of_memory();
  } catch (const std::exception& e) {
    restore();
    VSPH_FAIL(f << ": cannot read label map (" << e.what() << ")");
  }
  Image::Pointer img = reader->GetOutput();
  LabelGrid g;
  g.source = path;
  auto sz = img->GetLargestPossibleRegion().GetSize();
  for (int a = 0; a < 3; ++a) {
    g.size[a] = static_cast<int>(sz[a]);
    g.spacing[a] = img->GetSpacing()[a];
    g.origin[a] = img->GetOrigin()[a];
    for (int b = 0; b < 3; ++b) g.direction(a, b) = img->GetDirection()[a][b];
  }
  for (int a = 0; a < 3; ++a) {
    VSPH_CHECK(std::isfinite(g.spacing[a]) && g.spacing[a] > 0,
               f << ": voxel spacing " << g.spacing[a] << " along axis " << a
                 << " is not a positive number");
    VSPH_CHECK(std::isfinite(g.origin[a]), f << ": image origin is not finite");
    VSPH_CHECK(g.size[a] >= 2, f << ": image has " << g.size[a] << " voxels along axis " << a);
  }
  VSPH_CHECK(std::abs(std::abs(g.direction.determinant()) - 1.0) < 1e-3,
             f << ": image direction matrix is not orthonormal");
  const float* p = img->GetBufferPointer();
  const size_t nc = img->GetNumberOfComponentsPerPixel(), nv = g.size.cast<size_t>().prod();
  try {
    g.labels.resize(nv);
    g.more_layers.assign(nc - 1, std::vector<int32_t>(nv));
  } catch (const std::bad_alloc&) {
    out_of_memory();
  }
  for (size_t i = 0; i < nv; ++i)
    for (size_t c = 0; c < nc; ++c) {
      const float v = p[i * nc + c];
      VSPH_CHECK(std::isfinite(v), f << ": voxel " << i << " holds a non-finite value");
      (c == 0 ? g.labels : g.more_layers[c - 1])[i] = static_cast<int32_t>(std::lround(v));
    }
  g.segments = slicer_segments(img->GetMetaDataDictionary(), f);
  for (const auto& s : g.segments)
    VSPH_CHECK(s.layer >= 0 && static_cast<size_t>(s.layer) < nc, f << ": segment '" << s.name
                                                                    << "' is in layer " << s.layer
                                                                    << " but the file has " << nc);
  return g;
}

}  // namespace vsph::seg
