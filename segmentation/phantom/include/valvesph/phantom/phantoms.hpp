// Built-in phantoms: an idealised mitral valve and an idealised aortic root and arch, as NIfTI
// label maps with landmark / opening JSON beside them, so the demo needs no outside data.
#pragma once
#include <filesystem>
#include <memory>

#include "valvesph/core/config.hpp"
#include "valvesph/phantom/label_volume.hpp"

namespace vsph::phantom {

namespace fs = std::filesystem;

/// Mitral label convention of the shared 3D-echo map: 1 annulus, 2 anterior, 3 posterior.
inline constexpr uint8_t kLabelAnnulus = 1, kLabelAnterior = 2, kLabelPosterior = 3;
/// Aorta phantom: 1 lumen.
inline constexpr uint8_t kLabelLumen = 1;

std::shared_ptr<Schema> mitral_schema();
std::shared_ptr<Schema> aorta_schema();

struct Phantom {
  LabelVolume volume;
  json landmarks;  // mitral: annulus parameters, papillary tips; aorta: openings
};

Phantom make_mitral(const Config& c);
Phantom make_aorta(const Config& c);

/// Writes <dir>/<name>.nii.gz and <dir>/<name>_landmarks.json (or _openings.json for the
/// aorta); returns the label map path.
fs::path write_phantom(const std::string& kind, const Config& c, const fs::path& dir);

}  // namespace vsph::phantom
