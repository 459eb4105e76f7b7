// The one translation unit that includes ITK: label maps in any format ITK reads.
#include <itkImage.h>
#include <itkImageFileReader.h>

#include <cmath>

#include "valvesph/core/check.hpp"
#include "valvesph/segmentation/label_grid.hpp"

namespace vsph::seg {

LabelGrid read_label_map(const std::filesystem::path& path) {
  const std::string f = path.string();
  VSPH_CHECK(std::filesystem::is_regular_file(path), f << ": label map does not exist");
  using Image = itk::Image<float, 3>;
  auto reader = itk::ImageFileReader<Image>::New();
  reader->SetFileName(f);
  try {
    reader->Update();
  } catch (const itk::ExceptionObject& e) {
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
