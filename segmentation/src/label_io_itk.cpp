// The one translation unit that includes ITK: label maps in any format ITK reads.
#include <fcntl.h>
#include <itkImage.h>
#include <itkImageFileReader.h>
#include <unistd.h>
#include <zlib.h>

#include <cmath>
#include <vector>

#include "valvesph/core/check.hpp"
#include "valvesph/segmentation/label_grid.hpp"

namespace vsph::seg {

namespace {

// ITK fills a gzip stream that ends early with zeros; read it through once to catch that.
void check_gzip_complete(const std::string& f) {
  gzFile z = gzopen(f.c_str(), "rb");
  VSPH_CHECK(z, f << ": cannot open compressed file");
  std::vector<char> buf(1 << 16);
  int n;
  while ((n = gzread(z, buf.data(), static_cast<unsigned>(buf.size()))) > 0) {
  }
  int err = Z_OK;
  const char* msg = gzerror(z, &err);
  std::string what = msg ? msg : "";
  gzclose(z);
  VSPH_CHECK(n == 0 && err == Z_OK,
             f << ": compressed data is truncated or corrupt (" << what << ")");
}

}  // namespace

LabelGrid read_label_map(const std::filesystem::path& path) {
  const std::string f = path.string();
  VSPH_CHECK(std::filesystem::is_regular_file(path), f << ": label map does not exist");
  if (f.size() > 3 && f.compare(f.size() - 3, 3, ".gz") == 0) check_gzip_complete(f);
  using Image = itk::Image<float, 3>;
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
  g.labels.resize(g.size.cast<size_t>().prod());
  for (size_t i = 0; i < g.labels.size(); ++i) {
    VSPH_CHECK(std::isfinite(p[i]), f << ": voxel " << i << " holds a non-finite value");
    g.labels[i] = static_cast<int32_t>(std::lround(p[i]));
  }
  return g;
}

}  // namespace vsph::seg
