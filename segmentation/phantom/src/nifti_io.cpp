// NIfTI I/O through ITK. LPS physical coordinates, as ITK reads images.
#include <itkImage.h>
#include <itkImageFileReader.h>
#include <itkImageFileWriter.h>
#include <itkNiftiImageIO.h>
#include <unistd.h>

#include "valvesph/core/atomic.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/phantom/label_volume.hpp"

namespace vsph::phantom {

using Image = itk::Image<uint8_t, 3>;

void write_nifti(const LabelVolume& v, const std::filesystem::path& path) {
  auto img = Image::New();
  Image::RegionType region;
  Image::SizeType size;
  for (int a = 0; a < 3; ++a) size[a] = static_cast<itk::SizeValueType>(v.size[a]);
  region.SetSize(size);
  img->SetRegions(region);
  Image::SpacingType sp;
  sp.Fill(v.spacing_mm);
  img->SetSpacing(sp);
  Image::PointType origin;
  for (int a = 0; a < 3; ++a) origin[a] = v.origin_mm[a];
  img->SetOrigin(origin);
  img->Allocate();
  std::copy(v.labels.begin(), v.labels.end(), img->GetBufferPointer());

  // Keep the final extension so ITK picks the NIfTI writer and compression.
  std::filesystem::path tmp = path.parent_path() / (".tmp-" + std::to_string(::getpid()) + "-" +
                                                    path.filename().string());
  auto writer = itk::ImageFileWriter<Image>::New();
  writer->SetImageIO(itk::NiftiImageIO::New());
  writer->SetFileName(tmp.string());
  writer->SetInput(img);
  writer->SetUseCompression(true);
  try {
    writer->Update();
  } catch (const itk::ExceptionObject& e) {
    std::filesystem::remove(tmp);
    VSPH_FAIL(path.string() << ": cannot write NIfTI (" << e.GetDescription() << ")");
  }
  std::filesystem::rename(tmp, path);
}

LabelVolume read_nifti(const std::filesystem::path& path) {
  auto reader = itk::ImageFileReader<Image>::New();
  reader->SetImageIO(itk::NiftiImageIO::New());
  reader->SetFileName(path.string());
  try {
    reader->Update();
  } catch (const itk::ExceptionObject& e) {
    VSPH_FAIL(path.string() << ": cannot read NIfTI (" << e.GetDescription() << ")");
  }
  Image::Pointer img = reader->GetOutput();
  LabelVolume v;
  auto size = img->GetLargestPossibleRegion().GetSize();
  for (int a = 0; a < 3; ++a) {
    v.size[a] = static_cast<int>(size[a]);
    v.origin_mm[a] = img->GetOrigin()[a];
  }
  v.spacing_mm = img->GetSpacing()[0];
  const uint8_t* p = img->GetBufferPointer();
  v.labels.assign(p, p + v.size.prod());
  return v;
}

}  // namespace vsph::phantom
