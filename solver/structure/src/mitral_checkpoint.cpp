// Checkpoint and restore of the mitral model's evolving state. Everything else (F, P, forces,
// contact pairs, chord tensions, obstacle positions) is recomputed from x and v in each step.
#include "valvesph/core/check.hpp"
#include "valvesph/structure/mitral_model.hpp"
#include "valvesph/structure/tlsph_reference.hpp"

namespace vsph::structure {

ParticleSet MitralModel::checkpoint() const {
  ParticleSet s;
  const size_t n = body_.size();
  Body& L = s.add_body("leaflets", "elastic_solid", n);
  L.add("position", 3, "m");
  L.add("velocity", 3, "m/s");
  Field& x = L.at("position");
  Field& v = L.at("velocity");
  for (size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) {
      x.real[3 * i + a] = body_.x[i][a];
      v.real[3 * i + a] = body_.v[i][a];
    }
  s.attributes["mitral_checkpoint"] = {{"time", t_},
                                       {"start_time", t0_},
                                       {"particles", n},
                                       {"chords", chords_.size()},
                                       {"pathology", opt_.pathology},
                                       {"remodels", remodels_},
                                       {"closest_spacing", closest_},
                                       {"remodel_thickness_ratio", thickness_ratio_}};
  // a remodelled valve's reference shape and chord lengths are part of its state
  if (remodels_ > 0) {
    L.add("reference_position", 3, "m");
    L.add("volume", 1, "m^3");
    L.add("face_area", 1, "m^2");
    L.add("reference_normal", 3, "1");
    L.add("mass", 1, "kg");  // thickness-keeping remodelling grows it
    for (size_t i = 0; i < n; ++i) {
      L.at("volume").real[i] = body_.volume[i];
      L.at("mass").real[i] = body_.mass[i];
      L.at("face_area").real[i] = body_.area0[i];
      for (int a = 0; a < 3; ++a) {
        L.at("reference_position").real[3 * i + a] = body_.X[i][a];
        L.at("reference_normal").real[3 * i + a] = body_.normal0[i][a];
      }
    }
    Body& C = s.add_body("chordae", "chord", chords_.size());  // after L: add_body reallocates
    C.add("rest_length", 1, "m");
    for (size_t c = 0; c < chords_.size(); ++c) C.at("rest_length").real[c] = chords_[c].rest_length;
  }
  return s;
}

void MitralModel::restore(const ParticleSet& cp, const std::string& what) {
  VSPH_CHECK(cp.attributes.contains("mitral_checkpoint") && cp.has("leaflets"),
             what << ": not a mitral_structural checkpoint");
  const json& a = cp.attributes.at("mitral_checkpoint");
  VSPH_CHECK(a.at("particles").get<size_t>() == body_.size() &&
                 a.at("chords").get<size_t>() == chords_.size(),
             what << ": checkpoint of " << a.at("particles") << " leaflet particles and "
                  << a.at("chords") << " chords; the particle input has " << body_.size()
                  << " and " << chords_.size());
  VSPH_CHECK(a.at("start_time").get<double>() == t0_ &&
                 a.at("pathology").get<std::string>() == opt_.pathology,
             what << ": checkpoint of another start time or pathology than the case's");
  const Body& L = cp.body("leaflets");
  VSPH_CHECK(L.has("position") && L.has("velocity") && L.count == body_.size(),
             what << ": checkpoint lacks leaflet positions or velocities");
  const Field& x = L.at("position");
  const Field& v = L.at("velocity");
  for (size_t i = 0; i < body_.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      body_.x[i][k] = x.real[3 * i + k];
      body_.v[i][k] = v.real[3 * i + k];
    }
  t_ = a.at("time").get<double>();
  remodels_ = a.value("remodels", 0);
  if (a.contains("remodel_thickness_ratio"))
    thickness_ratio_ = a.at("remodel_thickness_ratio").get<std::array<double, 3>>();
  if (remodels_ == 0) return;
  VSPH_CHECK(L.has("reference_position") && L.has("volume") && L.has("face_area") &&
                 L.has("reference_normal") && a.contains("closest_spacing") &&
                 cp.has("chordae") && cp.body("chordae").has("rest_length") &&
                 cp.body("chordae").count == chords_.size(),
             what << ": checkpoint of a remodelled valve lacks its reference shape");
  for (size_t c = 0; c < chords_.size(); ++c)
    chords_[c].rest_length = cp.body("chordae").at("rest_length").real[c];
  if (opt_.chordae_contact) build_obstacles();
  for (size_t i = 0; i < body_.size(); ++i) {
    body_.volume[i] = L.at("volume").real[i];
    if (L.has("mass")) body_.mass[i] = L.at("mass").real[i];  // absent: kept (before 2026-12-21)
    body_.area0[i] = L.at("face_area").real[i];
    for (int k = 0; k < 3; ++k) {
      body_.X[i][k] = L.at("reference_position").real[3 * i + k];
      body_.normal0[i][k] = L.at("reference_normal").real[3 * i + k];
    }
  }
  build_reference(body_, model_.kernel);
  weigh_insertions();
  closest_ = a.at("closest_spacing").get<double>();
  state_.contact_cache = ContactCache{};
}

}  // namespace vsph::structure
