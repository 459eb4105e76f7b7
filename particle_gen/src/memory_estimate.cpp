#include "valvesph/particle_gen/memory_estimate.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "valvesph/core/check.hpp"
#include "valvesph/core/memory.hpp"
#include "valvesph/particle_gen/lumen.hpp"

namespace vsph::pgen {

namespace {

// Peak resident bytes per particle: twice those measured (peak RSS less the 39 MB of the
// process at start) on the synthetic tube (0.8 to 0.2 mm: 125 per fluid particle once the
// wall's share is taken off) and mitral valve (0.5 to 0.08 mm: 270 per leaflet particle, with
// its dense surface samples and relaxation arrays); vector growth and larger meshes need more.
// The aorta phantom at 0.5 mm (1.5 million particles): estimated 0.49 GB, peak 0.39 GB.
constexpr double kBytesPerVolumeParticle = 250;
constexpr double kBytesPerSurfaceParticle = 600;

// Three significant digits, never in exponent form (1240, not 1.24e+03).
std::string digits3(double v) {
  std::ostringstream os;
  if (v >= 1000)
    os << std::fixed << std::setprecision(0) << v;
  else
    os << std::setprecision(3) << v;
  return os.str();
}

std::string gb(double bytes) { return digits3(bytes / 1e9) + " GB"; }

}  // namespace

double MemoryEstimate::bytes() const {
  return volume_particles * kBytesPerVolumeParticle + surface_particles * kBytesPerSurfaceParticle;
}

std::string MemoryEstimate::describe() const {
  return "about " + digits3(particles() / 1e6) + " million particles and " + gb(bytes()) +
         " of memory";
}

MemoryEstimate estimate_memory(const SegmentationInputs& in, const Config& particles,
                               const std::string& scenario) {
  const double dp = particles.si("spacing_mm");
  const double h = particles.number("smoothing_factor") * dp;
  const double leaflet_layers = double(particles.section("leaflets").integer("layers"));
  MemoryEstimate e;
  auto leaflet = [&](const TriMesh& m) {
    e.surface_particles += seg::surface_area(m) / (dp * dp) * leaflet_layers;
  };
  if (scenario == "mitral_structural") {
    if (in.anterior) leaflet(*in.anterior);
    if (in.posterior) leaflet(*in.posterior);
    return e;
  }
  if (in.lumen) {
    const int walls =
        wall_layer_count(int(particles.section("aorta").integer("wall_layers")), h, dp);
    e.volume_particles = std::abs(seg::signed_volume(*in.lumen)) / (dp * dp * dp);
    e.surface_particles = seg::surface_area(*in.lumen) / (dp * dp) * walls;
  }
  if (particles.section("aortic_valve").string("kind") == "native")
    for (const TriMesh& m : in.aortic_leaflets) leaflet(m);
  return e;
}

void check_memory(const MemoryEstimate& e, const Config& particles) {
  const bool declared = particles.has("max_memory_gb");
  const uint64_t free = available_memory_bytes();
  if (!declared && free == UINT64_MAX) return;  // the machine says nothing
  const double limit = declared ? particles.si("max_memory_gb") : double(free);
  if (e.bytes() <= limit) return;
  VSPH_FAIL("particles.spacing_mm: " << particles.number("spacing_mm") << " mm needs "
                                     << e.describe() << ", more than "
                                     << (declared ? "particles.max_memory_gb = " + gb(limit)
                                                  : "the " + gb(limit) + " available")
                                     << ": use a larger particles.spacing_mm");
}

}  // namespace vsph::pgen
