#include "valvesph/structure/mitral_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "valvesph/core/check.hpp"
#include "valvesph/core/point_grid.hpp"
#include "valvesph/structure/layer_face_area.hpp"
#include "valvesph/structure/pressure_load.hpp"
#include "valvesph/structure/surface_normals.hpp"
#include "valvesph/structure/tlsph_deformation.hpp"
#include "valvesph/structure/tlsph_reference.hpp"

namespace vsph::structure {
namespace {

Vec3 vec3(const json& j, const std::string& what) {
  VSPH_CHECK(j.is_array() && j.size() == 3,
             "particles.h5: attribute " << what << " must be [x, y, z]");
  return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

const Field& need(const Body& b, const std::string& name) {
  VSPH_CHECK(b.has(name), "particles.h5: body " << b.name << " lacks field " << name);
  return b.at(name);
}

// The lattice's closest spacing: the 1st percentile of the particles' nearest-neighbour distances
// (the particle stage stacks the layers closer than the in-plane spacing, 1 mm in 3 layers:
// 1/3 mm), which sets the fastest mode (dt_limit). A few pairs closer still (seams of the
// surface sampling, 0.224 mm among 0.333 mm layers on patient 008) do not: the Wendland
// gradient vanishes at r -> 0, and 008 ran stably at 0.94 of their d / c.
double closest_spacing(const std::vector<Vec3>& X, double h) {
  const size_t n = X.size();
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  const PointGrid grid(X, h);
  for (size_t i = 0; i < n; ++i)
    grid.for_each_within(X[i], h, [&](int32_t k) {
      if (size_t(k) != i) nearest[i] = std::min(nearest[i], (X[i] - X[k]).norm());
    });
  const auto q = nearest.begin() + long(n / 100);
  std::nth_element(nearest.begin(), q, nearest.end());
  const double d = std::min(*q, h);  // a particle alone within h counts as h apart
  VSPH_CHECK(d > 0.0, "particles.h5: leaflets particles share reference positions");
  return d;
}

}  // namespace

MitralModel::MitralModel(const ParticleSet& set, const MitralOptions& options) : opt_(options) {
  VSPH_CHECK(set.has("leaflets"), "particles.h5: no body 'leaflets'");
  VSPH_CHECK(set.has("chordae"), "particles.h5: no body 'chordae'");
  VSPH_CHECK(opt_.mass_scaling >= 1.0, "mass_scaling must be >= 1, got " << opt_.mass_scaling);
  const json& at = set.attributes;
  VSPH_CHECK(at.contains("spacing") && at["spacing"].is_number() && at["spacing"] > 0,
             "particles.h5: root attribute spacing (m) missing or not > 0");
  dp_ = at["spacing"].get<double>();
  VSPH_CHECK(at.contains("smoothing_length") && at["smoothing_length"].is_number() &&
                 at["smoothing_length"] >= dp_ && at["smoothing_length"] <= 3.0 * dp_,
             "particles.h5: root attribute smoothing_length (m) missing or not 1 to 3 x the "
             "spacing");
  const double h = at["smoothing_length"].get<double>();
  if (at.contains("valve_axis")) axis_ = vec3(at["valve_axis"], "valve_axis").normalized();
  if (at.contains("annulus_centre")) centre_ = vec3(at["annulus_centre"], "annulus_centre");

  // material, kernel, contact
  model_.material = opt_.material;
  model_.material.density *= opt_.mass_scaling;
  model_.kernel = WendlandC2(h);
  model_.cfl = opt_.cfl;
  model_.viscosity.alpha = opt_.viscosity_alpha;
  model_.hourglass = opt_.hourglass;
  model_.damping = opt_.damping;
  model_.contact_on = opt_.leaflet_contact || opt_.self_contact || opt_.chordae_contact;
  model_.contact.distance = opt_.contact_distance_dp * dp_;
  model_.contact.friction = opt_.friction;
  model_.contact.floor = opt_.contact_floor;
  model_.contact.between_bodies = opt_.leaflet_contact;
  model_.contact.self_contact = opt_.self_contact;
  model_.contact.exclusion = model_.kernel.support();
  // search again after dp/2 of motion (the pairs used are the same for any skin). On 008's
  // first 0.05 s of systole, search + per-step filter: skin 0.25 delta_c 8.3 s, 0.5 5.6 s,
  // 1 3.8 s, 2 5.1 s (the filter's candidates grow with the cube of delta_c + skin)
  model_.contact.skin = model_.contact.distance;
  model_.configure();

  // leaflet particles: each leaflet its own TL body (coapting leaflets are not glued)
  const Body& L = set.body("leaflets");
  const Field& pos = need(L, "position");
  const Field& ref = L.has("reference_position") ? L.at("reference_position") : pos;
  const Field& vol = need(L, "volume");
  const Field& flg = need(L, "flags");
  const size_t n = L.count;
  VSPH_CHECK(n > 0, "particles.h5: body leaflets is empty");
  leaflet_id_.assign(n, 0);
  region_.assign(n, 0);
  flags_ = flg.ints;
  if (L.has("leaflet_id")) leaflet_id_ = L.at("leaflet_id").ints;
  if (L.has("region")) region_ = L.at("region").ints;
  size_t loaded = 0, fixed = 0;
  for (size_t i = 0; i < n; ++i) {
    const Vec3 X(ref.real[3 * i], ref.real[3 * i + 1], ref.real[3 * i + 2]);
    const double V = vol.real[i];
    VSPH_CHECK(V > 0.0 && X.allFinite(), "particles.h5: leaflets particle "
                                             << i << " has volume " << V << " or a bad position");
    const bool is_fixed = flags_[i] & (kFlagFixed | kFlagAnnulus);
    body_.add(X, V, model_.material.density * V, leaflet_id_[i], is_fixed, leaflet_id_[i]);
    body_.x[i] = Vec3(pos.real[3 * i], pos.real[3 * i + 1], pos.real[3 * i + 2]);
    body_.loaded[i] = (flags_[i] & kFlagVentricular) ? 1 : 0;
    body_.area0[i] = V / dp_;
    loaded += body_.loaded[i];
    fixed += is_fixed;
  }
  // the face area a particle carries (pressure load, contact pressure): its column's area
  if (L.has("layer")) {
    size_t layered = 0;
    body_.area0 = layer_face_areas(body_.X, body_.volume, L.at("layer").ints, leaflet_id_, dp_,
                                   model_.kernel.support(), &layered);
    VSPH_CHECK(layered == n || layered == 0,
               "particles.h5: leaflets: " << n - layered << " of " << n
                                          << " particles have no particle of an adjacent layer "
                                             "within the kernel support");
  }
  VSPH_CHECK(fixed > 0, "particles.h5: no leaflets particle is flagged fixed/annulus");
  VSPH_CHECK(loaded > 0, "particles.h5: no leaflets particle is flagged ventricular");
  build_reference(body_, model_.kernel);
  closest_ = closest_spacing(body_.X, h);
  // a loaded particle without a surface normal takes the particle stage's normal
  if (L.has("normal")) {
    const Field& nf = L.at("normal");
    for (size_t i = 0; i < n; ++i)
      if (body_.loaded[i] && body_.normal0[i].isZero())
        body_.normal0[i] = Vec3(nf.real[3 * i], nf.real[3 * i + 1], nf.real[3 * i + 2]);
  }
  // the sheets' columns and their segmented thickness (thickness-keeping remodelling)
  if (L.has("layer")) columns_ = leaflet_columns(L.at("layer").ints, leaflet_id_);
  thickness0_.resize(columns_.first.size());
  for (size_t c = 0; c < columns_.first.size(); ++c)
    thickness0_[c] = column_thickness(body_.X, columns_.first[c], columns_.layers);
  // the leaflets must start apart by at least the contact distance (issue 6, segmented phase)
  {
    double closest = std::numeric_limits<double>::infinity();
    const double d = 0.999 * model_.contact.distance;
    const PointGrid grid(body_.X, d);
    for (size_t i = 0; i < n; ++i)
      grid.for_each_within(body_.X[i], d, [&](int32_t k) {
        if (leaflet_id_[i] != leaflet_id_[k])
          closest = std::min(closest, (body_.X[i] - body_.X[k]).norm());
      });
    VSPH_CHECK(closest >= 0.999 * model_.contact.distance || !std::isfinite(closest),
               "particles.h5: anterior and posterior leaflet particles are "
                   << closest * 1e3 << " mm apart, below the contact distance "
                   << model_.contact.distance * 1e3 << " mm (separate them or lower "
                   << "solver.structure.contact_distance)");
  }

  // chordae
  const Body& C = set.body("chordae");
  const Field& tip = need(C, "papillary_tip");
  const Field& pid = need(C, "papillary_id");
  const Field& anc = need(C, "anchor");
  std::vector<Vec3> sum(2, Vec3::Zero());
  std::vector<int> cnt(2, 0);
  for (size_t c = 0; c < C.count; ++c) {
    Chord ch;
    ch.anchor = anc.ints[c];
    ch.papillary = pid.ints[c];
    VSPH_CHECK(ch.anchor >= 0 && size_t(ch.anchor) < n,
               "particles.h5: chordae " << c << ": anchor " << ch.anchor << " out of range");
    VSPH_CHECK(ch.papillary == 0 || ch.papillary == 1,
               "particles.h5: chordae " << c << ": papillary_id " << ch.papillary);
    const Vec3 T(tip.real[3 * c], tip.real[3 * c + 1], tip.real[3 * c + 2]);
    sum[ch.papillary] += T;
    ++cnt[ch.papillary];
    ch.tip_offset = T;  // made relative to the tip below
    ch.rest_length = C.has("rest_length") ? C.at("rest_length").real[c] : 0.0;
    if (!(ch.rest_length > 0.0)) ch.rest_length = (body_.X[ch.anchor] - T).norm();
    ch.stiffness = opt_.chord_stiffness > 0.0 ? opt_.chord_stiffness
                   : C.has("stiffness")       ? C.at("stiffness").real[c]
                                              : 0.0;
    ch.slack = opt_.chord_slack > 0.0 ? opt_.chord_slack
               : C.has("slack")       ? C.at("slack").real[c]
                                      : 1.0;
    ch.region = C.has("region") ? C.at("region").ints[c] : region_[ch.anchor];
    VSPH_CHECK(ch.stiffness > 0.0, "chordae " << c << ": stiffness not > 0 (set "
                                              << "solver.structure.chord_stiffness)");
    VSPH_CHECK(ch.slack > 0.0, "chordae " << c << ": slack not > 0");
    const bool affected = std::find(opt_.affected_regions.begin(), opt_.affected_regions.end(),
                                    ch.region) != opt_.affected_regions.end();
    // mitral SPH paper sect. 2.4: P1-P2 chords -20 % stiffness (primary) or ruptured (traumatic)
    if (affected && opt_.pathology == "primary_mr") ch.stiffness *= 1.0 - opt_.stiffness_reduction;
    if (affected && opt_.pathology == "traumatic_mr") ch.stiffness = 0.0;
    chords_.push_back(ch);
  }
  tips0_.resize(2);
  const bool tips_attr = at.contains("papillary_tips") && at["papillary_tips"].is_array() &&
                         at["papillary_tips"].size() == 2;
  for (int p = 0; p < 2; ++p)
    tips0_[p] = tips_attr ? vec3(at["papillary_tips"][p], "papillary_tips")
                : cnt[p]  ? Vec3(sum[p] / cnt[p])
                          : centre_;
  for (Chord& ch : chords_) ch.tip_offset -= tips0_[ch.papillary];
  // secondary MR: tips apical (along the axis) and lateral (away from the axis)
  tip_shift_.assign(2, Vec3::Zero());
  if (opt_.pathology == "secondary_mr")
    for (int p = 0; p < 2; ++p) {
      Vec3 rad = tips0_[p] - centre_;
      rad -= rad.dot(axis_) * axis_;
      rad = rad.norm() > 0 ? Vec3(rad.normalized()) : Vec3::Zero();
      tip_shift_[p] = opt_.papillary_apical * axis_ + opt_.papillary_lateral * rad;
    }
  opt_.pressure.validate("transvalvular pressure waveform");
  opt_.papillary.validate("papillary motion waveform");
  // secondary MR is a chronic state: the annulus and tips reach it before the cycle starts,
  // without pressure, and settle; then the cycle runs on the diseased valve
  t0_ = opt_.start_time;
  preload_ = opt_.pathology == "secondary_mr" ? opt_.pathology_ramp + opt_.pathology_settle : 0.0;
  t_ = t0_ - preload_;
  VSPH_CHECK(opt_.remodel_interval <= 0.0 || opt_.pathology == "secondary_mr",
             "remodel_interval: only the secondary MR preload remodels (pathology is "
                 << opt_.pathology << ")");
  VSPH_CHECK(opt_.remodel_interval <= 0.0 || !opt_.remodel_thickness || columns_.layers >= 2,
             "remodel_thickness: particles.h5 leaflets are not in columns of 2 or more layers "
             "(field layer, each column's particles in a row); set remodel_thickness false");
  annulus0_ = body_.X;
  if (opt_.chordae_contact) build_obstacles();
  build_insertions();
}

void MitralModel::build_insertions() {
  insertions_.clear();
  for (const Chord& ch : chords_)
    insertions_.push_back(chord_insertion(body_, ch.anchor, opt_.chord_insertion_radius));
  weigh_insertions();
}

// An insertion is material: the particles within its radius in the segmented shape. A
// remodelling reset changes their volumes, so their shares follow, but not who they are
// (taken anew from a reference that the chord had pulled out of the sheet, fewer particles
// would share the pull at each reset, and 008's tethered anchors drew out into threads).
void MitralModel::weigh_insertions() {
  chord_mass_.clear();
  for (size_t c = 0; c < chords_.size(); ++c) {
    ChordInsertion& in = insertions_[c];
    weigh_by_volume(in, body_);
    // each particle of the insertion moves with its share w of the force (mass m / w); never
    // above the anchor alone, so a spread chord keeps the single-anchor step limit or less
    double m = body_.mass[chords_[c].anchor];
    for (const auto& [j, w] : in) m = std::min(m, body_.mass[j] / w);
    chord_mass_.push_back(m);
  }
}

// Chronic remodelling (secondary MR preload): the current shape becomes the valve's stress-free
// reference, as a segmentation of the diseased valve would be. Mass is kept (V <- J V); the
// loaded face area and normal follow Nanson's formula (area n = J F^-T N area0); each chord's
// rest length becomes its current length (the segmented-phase rule, with the same slack).
// With remodel_chords false the chords keep theirs: the leaflets remodel towards the displaced
// tips (tented, as in functional MR); on 008 they creep into spikes at the insertions.
// With remodel_thickness the leaflets keep their thickness (keep_thickness) in the preload's
// resets; the one at the cycle start only takes the current shape, so the cycle starts
// stress-free.
void MitralModel::remodel() {
  update_deformation(body_, model_.material);
  for (size_t i = 0; i < body_.size(); ++i) {
    const double J = body_.F[i].determinant();
    const Vec3 n = cofactor(body_.F[i]) * body_.normal0[i];
    if (n.norm() > 0.0) {
      body_.area0[i] *= n.norm();
      body_.normal0[i] = n.normalized();
    } else {
      body_.area0[i] *= std::cbrt(J * J);
    }
    body_.volume[i] *= J;
    body_.X[i] = body_.x[i];
  }
  keep_thickness();
  build_reference(body_, model_.kernel);
  closest_ = std::min(closest_, closest_spacing(body_.X, model_.kernel.h));
  const std::vector<Vec3> tips = papillary_tips(t_);
  if (opt_.remodel_chords)
    for (Chord& ch : chords_)
      ch.rest_length = (body_.x[ch.anchor] - (tips[ch.papillary] + ch.tip_offset)).norm();
  if (opt_.chordae_contact) build_obstacles();
  weigh_insertions();
  state_.contact_cache = ContactCache{};  // the contact exclusion follows the new reference
  update_deformation(body_, model_.material);  // F = I, P = 0 unless thickness was restored
  ++remodels_;
}

// Thickness-keeping remodelling: dilated, tethered mitral leaflets grow in area (Chaput et al.
// 2008, Circulation 118:845) instead of thinning as a stretched incompressible sheet would; the
// thickness is kept (an assumption). Each free column thinner than its segmented thickness t0
// gets a new reference stretched along the column about its centre back to t0 (s = t0 / t, at
// most 1.5 per reset), and its particles' volume and mass grow by s (same density); the
// elastic layers then push the sheet out to t0. Tissue grows, it is not resorbed: a column
// stretched thicker (by a chord's pull) is taken as it is, as are columns with a fixed
// (annulus) particle. (Along the column, not the face normal: where the sheet folds, the
// normal can lie across the column and a thickness measured along it would vanish.)
void MitralModel::keep_thickness() {
  const int L = columns_.layers;
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0, sum = 0.0;
  size_t counted = 0;
  for (size_t c = 0; c < columns_.first.size(); ++c) {
    const int32_t f = columns_.first[c];
    bool fixed = false;
    for (int k = 0; k < L; ++k) fixed = fixed || body_.fixed[f + k];
    const Vec3 d = body_.X[f + L - 1] - body_.X[f];
    if (fixed || d.isZero() || !(thickness0_[c] > 0.0)) continue;
    const Vec3 e = d.normalized();
    const double ratio = column_thickness(body_.X, f, L) / thickness0_[c];
    lo = std::min(lo, ratio);
    hi = std::max(hi, ratio);
    sum += ratio;
    ++counted;
    if (!opt_.remodel_thickness || t_ >= t0_) continue;
    const double s = std::clamp(1.0 / ratio, 1.0, 1.5);
    Vec3 centre = Vec3::Zero();
    for (int k = 0; k < L; ++k) centre += body_.X[f + k] / double(L);
    for (int k = 0; k < L; ++k) {
      body_.X[f + k] += (s - 1.0) * (body_.X[f + k] - centre).dot(e) * e;
      body_.volume[f + k] *= s;
      body_.mass[f + k] *= s;
    }
  }
  if (counted > 0) thickness_ratio_ = {lo, sum / double(counted), hi};
}

// a reset every remodel_interval from the preload's start, and one at the cycle start
void MitralModel::maybe_remodel(double t_before) {
  if (opt_.remodel_interval <= 0.0 || preload_ <= 0.0 || t_before >= t0_) return;
  const double origin = t0_ - preload_;
  const auto k = [&](double t) { return std::floor((t - origin) / opt_.remodel_interval); };
  if (k(t_) > k(t_before) || t_ >= t0_) remodel();
}

double MitralModel::ramp(double t, double origin, double duration) const {
  if (duration <= 0.0) return t >= origin ? 1.0 : 0.0;
  const double a = std::clamp((t - origin) / duration, 0.0, 1.0);
  return 0.5 - 0.5 * std::cos(M_PI * a);
}

double MitralModel::transvalvular_pressure(double t) const {
  return ramp(t, t0_, opt_.pressure_ramp) * opt_.pressure(std::max(t, t0_));
}

std::vector<Vec3> MitralModel::papillary_tips(double t) const {
  std::vector<Vec3> tips(2);
  const double r = ramp(t, t0_ - preload_, opt_.pathology_ramp);
  // prescribed papillary motion along the valve axis, towards the annulus (-axis), taken from
  // the segmented phase t0 (the segmented tips already sit at the waveform's value there);
  // held during a preload
  const double towards_annulus = opt_.papillary(std::max(t, t0_)) - opt_.papillary(t0_);
  for (int p = 0; p < 2; ++p) tips[p] = tips0_[p] - towards_annulus * axis_ + r * tip_shift_[p];
  return tips;
}

void MitralModel::prescribe_annulus(SolidBody& b, double t) const {
  const double f = opt_.pathology == "secondary_mr"
                       ? 1.0 + (opt_.annulus_dilation - 1.0) *
                                   ramp(t, t0_ - preload_, opt_.pathology_ramp)
                       : 1.0;
  const double dt = t - t_;
  for (size_t i = 0; i < b.size(); ++i) {
    if (!b.fixed[i]) continue;
    const Vec3 d = annulus0_[i] - centre_;
    const Vec3 along = d.dot(axis_) * axis_;
    const Vec3 x = centre_ + along + f * (d - along);
    b.v[i] = dt > 0 ? Vec3((x - b.x[i]) / dt) : Vec3::Zero();
    b.x[i] = x;
  }
}

void MitralModel::build_obstacles() {
  obstacle_chord_.clear();
  obstacle_anchor_.clear();
  obstacle_s_.clear();
  // points every spacing along each chord, their place s (0 tip, 1 anchor) kept fixed
  for (size_t c = 0; c < chords_.size(); ++c) {
    if (chords_[c].stiffness <= 0.0) continue;  // a ruptured chord is gone
    const double L = chords_[c].rest_length;
    const int m = std::max(1, int(L / dp_));
    for (int k = 1; k < m; ++k) {
      obstacle_chord_.push_back(int32_t(c));
      obstacle_anchor_.push_back(chords_[c].anchor);
      obstacle_s_.push_back(double(k) / m);
    }
  }
  const size_t no = obstacle_s_.size();
  obstacles_.x.assign(no, Vec3::Zero());
  obstacles_.v.assign(no, Vec3::Zero());
  obstacles_.mass.assign(no, 0.0);
  obstacles_.group.assign(obstacle_chord_.begin(), obstacle_chord_.end());
}

double MitralModel::dt_limit() const {
  // particles d apart oscillate (through the thickness) at up to omega = 2 c / d, stable for
  // dt < d / c (symplectic Euler, omega dt < 2): the CFL length is h, or 2 d (closest_) if
  // shorter (cfl 0.3: dt = 0.6 d / c). On h alone the 1 mm phantom (h 1.4 mm, layers 1/3 mm
  // apart) ran at 1.26 d / c and its round-off grew to ~100 kPa of stress within 2 ms.
  double dt = model_.stable_dt(max_speed(body_)) * std::min(1.0, 2.0 * closest_ / model_.kernel.h);
  // a chord spring on the mass it moves (chord_mass_): omega dt < 2, kept at 0.2 of that
  for (size_t c = 0; c < chords_.size(); ++c)
    if (chords_[c].stiffness > 0.0)
      dt = std::min(dt, 0.4 * std::sqrt(chord_mass_[c] / chords_[c].stiffness));
  return dt;
}

double MitralModel::advance(double max_dt) {
  const double dt = std::min(dt_limit(), max_dt);
  advance_by(dt);
  return dt;
}

void MitralModel::advance_by(double dt) {
  // the preload is a dynamic relaxation towards the diseased geometry: damped more
  model_.damping = t_ < t0_ ? std::max(opt_.damping, opt_.preload_damping) : opt_.damping;
  const std::vector<Vec3> tips = papillary_tips(t_);
  // remodelling chords follow the valve all through the preload (their rest length is the
  // anchor-tip distance), so they pull on nothing until the cycle starts; between resets the
  // moving tips would otherwise tug at the anchors, and each reset kept the tugged shape (008:
  // anchor columns drawn out to 4.5 times their thickness)
  const bool chords_follow = opt_.remodel_interval > 0.0 && opt_.remodel_chords && t_ < t0_;
  StepHooks hooks;
  hooks.external = [&](SolidBody& b, double t) {
    add_pressure_load(b, transvalvular_pressure(t));
    // chords pre-tensioned at the segmented phase (p < 1) are loaded with the pressure, so the
    // segmented shape stays the stress-free start
    if (chords_follow)
      tension_.assign(chords_.size(), 0.0);
    else
      add_chordae_forces(b, chords_, tips, tension_, &insertions_,
                         ramp(t, t0_, opt_.pressure_ramp));
  };
  hooks.prescribe = [&](SolidBody& b, double t_next) { prescribe_annulus(b, t_next); };
  if (opt_.chordae_contact && !obstacle_s_.empty()) {
    hooks.obstacles = [&](const SolidBody& b, double) {
      for (size_t o = 0; o < obstacle_s_.size(); ++o) {
        const Chord& ch = chords_[obstacle_chord_[o]];
        const double s = obstacle_s_[o];
        const Vec3 tip = tips[ch.papillary] + ch.tip_offset;
        obstacles_.x[o] = tip + s * (b.x[ch.anchor] - tip);
        obstacles_.v[o] = s * b.v[ch.anchor];  // the tip moves slowly; its speed is dropped
        // massless straight chord pinned at the tip: effective mass m_anchor / s^2 at s
        obstacles_.mass[o] = b.mass[ch.anchor] / (s * s);
      }
      return &obstacles_;
    };
    hooks.obstacle_anchor = [&]() { return &obstacle_anchor_; };
    hooks.obstacle_reaction = [&](SolidBody& b, const ContactObstacles& o) {
      // lever rule: a fraction s of the impulse at s reaches the anchor, the rest the tip
      for (size_t k = 0; k < o.size(); ++k) {
        const int32_t a = chords_[obstacle_chord_[k]].anchor;
        if (!b.fixed[a]) b.v[a] += obstacle_s_[k] * o.impulse[k] / b.mass[a];
      }
    };
  }
  step(body_, model_, hooks, t_, dt, state_);
  const double t_before = t_;
  t_ += dt;
  maybe_remodel(t_before);
}

}  // namespace vsph::structure
