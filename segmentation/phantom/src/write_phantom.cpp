#include <fstream>

#include "valvesph/core/atomic.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/phantom/phantoms.hpp"

namespace vsph::phantom {

fs::path write_phantom(const std::string& kind, const Config& c, const fs::path& dir) {
  VSPH_CHECK(kind == "mitral" || kind == "aorta", "phantom: unknown kind '" << kind << "'");
  Phantom ph = kind == "mitral" ? make_mitral(c) : make_aorta(c);
  std::error_code ec;
  fs::create_directories(dir, ec);
  VSPH_CHECK(!ec && fs::is_directory(dir), dir.string() << ": cannot create folder");
  const std::string base = kind + "_phantom";
  fs::path img = dir / (base + ".nii.gz");
  write_nifti(ph.volume, img);
  write_file_atomic(dir / (base + (kind == "mitral" ? "_landmarks.json" : "_openings.json")),
                    ph.landmarks.dump(2) + "\n");
  return img;
}

}  // namespace vsph::phantom
