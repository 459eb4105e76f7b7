#include "synthetic_results.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "valvesph/core/h5.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/core/particles.hpp"
#include "valvesph/core/results.hpp"
#include "valvesph/core/units.hpp"

namespace synth {

using vsph::Body;
using vsph::json;
using vsph::ParticleSet;

namespace {

// Folders made by fresh_dir, removed at exit unless VSPH_KEEP_TEST_OUTPUT is set.
std::vector<fs::path>& made() {
  static std::vector<fs::path> dirs;
  return dirs;
}

void remove_made() {
  if (std::getenv("VSPH_KEEP_TEST_OUTPUT")) return;
  std::error_code ec;
  for (const fs::path& d : made()) fs::remove_all(d, ec);
}

}  // namespace

fs::path fresh_dir(const std::string& name) {
  fs::path d =
      fs::temp_directory_path() / ("vsph_metrics_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  if (made().empty()) std::atexit(remove_made);
  made().push_back(d);
  return d;
}

void write_solver_manifest(const fs::path& dir, const std::string& stage,
                           const vsph::json& config) {
  vsph::Manifest m;
  m.stage = stage;
  m.config = config;
  m.tool_version = "synthetic";
  m.status = "ok";
  m.start = m.end = vsph::now_iso8601();
  m.outputs = vsph::hash_outputs(dir);
  m.write(dir);
}

namespace {

void write_scalars(const fs::path& file, const std::vector<json>& scalars) {
  vsph::h5::Handle f = vsph::h5::open_file(file, true);
  for (size_t k = 0; k < scalars.size(); ++k) {
    vsph::h5::Handle g = vsph::h5::open_group(f.id(), vsph::step_group(k));
    vsph::h5::set_attr(g.id(), "scalars", scalars[k].dump());
  }
}

struct Particle {
  double x, y, z;  // closed (flat) position
  int leaflet, region, flags;
};

}  // namespace

void write_mitral(const fs::path& dir, const Mitral& m) {
  const double s = m.s, Ra = m.Ra;
  std::vector<Particle> ps;
  const int na = 180;  // annulus ring: 0.42 mm apart, footprints overlap
  for (int k = 0; k < na; ++k) {
    double a = 2 * M_PI * k / na;
    double y = Ra * std::sin(a);
    ps.push_back({Ra * std::cos(a), y, 0.0, y >= 0 ? 0 : 1, 0, vsph::kFlagAnnulus});
  }
  const int n = static_cast<int>(Ra / s);
  for (int j = -n; j <= n; ++j)
    for (int i = -n; i <= n; ++i) {
      double x = i * s, y = j * s;
      if (std::hypot(x, y) > Ra - 0.5 * s || std::abs(y) < 0.5 * m.gap - 1e-12) continue;
      int lf = y > 0 ? 0 : 1;
      int col = x < -4e-3 ? 0 : (x <= 4e-3 ? 1 : 2);
      int flags = std::abs(std::abs(y) - 0.5 * m.gap) < 1e-12 ? vsph::kFlagFreeEdge : 0;
      ps.push_back({x, y, 0.0, lf, (lf == 0 ? vsph::kRegionA1 : vsph::kRegionP1) + col, flags});
    }
  const std::vector<double> times{0.0, 0.1, 0.16, 0.24, 0.32, 0.40, 0.48, 0.56, 0.64, 0.72, 0.8};
  std::vector<json> scalars;
  fs::path file = dir / "results.h5";
  {
    auto w = vsph::ResultsWriter::create(file);
    for (double t : times) {
      const bool closed = t > 0.2 && t < 0.6;
      ParticleSet set;
      set.attributes = {{"spacing", s}, {"valve_axis", {0, 0, 1}}, {"annulus_centre", {0, 0, 0}}};
      Body& b = set.add_body("leaflets", "elastic_solid", ps.size());
      b.add("position", 3, "m");
      b.add("reference_position", 3, "m");
      b.add("deformation_gradient", 9, "1");
      b.add("first_piola", 9, "Pa");
      b.add("cauchy_stress", 9, "Pa");
      b.add("leaflet_id", 1, "1", true);
      b.add("region", 1, "1", true);
      b.add("flags", 1, "1", true);
      b.add("layer", 1, "1", true);
      b.add("volume", 1, "m^3");
      if (m.with_contact) b.add("contact_pressure", 1, "Pa");
      // References only after the last add (adding may move the fields).
      auto& x = b.at("position").real;
      auto& xr = b.at("reference_position").real;
      auto& F = b.at("deformation_gradient").real;
      auto& P = b.at("first_piola").real;
      auto& sig = b.at("cauchy_stress").real;
      auto& lid = b.at("leaflet_id").ints;
      auto& reg = b.at("region").ints;
      auto& fl = b.at("flags").ints;
      auto& vol = b.at("volume").real;
      std::vector<double>* pc = m.with_contact ? &b.at("contact_pressure").real : nullptr;
      for (size_t i = 0; i < ps.size(); ++i) {
        const Particle& p = ps[i];
        double px = p.x, py = p.y, pz = p.z;
        if (!closed && !(p.flags & vsph::kFlagAnnulus)) {
          // Open: the leaflet hangs down the annulus cylinder into the ventricle.
          double rho = std::hypot(p.x, p.y), phi = std::atan2(p.y, p.x);
          px = Ra * std::cos(phi);
          py = Ra * std::sin(phi);
          pz = Ra - rho;
        }
        if (closed && p.region == vsph::kRegionP2 && std::abs(p.y) >= 2e-3 - 1e-12 &&
            !(p.flags & vsph::kFlagAnnulus))  // the annulus stays on its ring
          pz = -m.prolapse;
        if (closed || (p.flags & vsph::kFlagAnnulus))
          pz -= m.saddle * std::cos(2.0 * std::atan2(p.y, p.x));
        double X[3] = {px, py, pz}, R[3] = {p.x, p.y, p.z};
        for (int c = 0; c < 3; ++c) {
          x[3 * i + c] = X[c];
          xr[3 * i + c] = R[c];
        }
        // Uniaxial sigma_xx = 20 r kPa; F = diag(a, 1, 1/a): P = sigma F^-T has P_xx = sigma / a.
        const double a = 1.1, sxx = 20e3 * p.region;
        double Fd[9] = {a, 0, 0, 0, 1, 0, 0, 0, 1 / a};
        for (int c = 0; c < 9; ++c) {
          F[9 * i + c] = Fd[c];
          P[9 * i + c] = 0;
          sig[9 * i + c] = 0;
        }
        P[9 * i] = sxx / a;
        sig[9 * i] = sxx;
        lid[i] = p.leaflet;
        reg[i] = p.region;
        fl[i] = p.flags;
        vol[i] = s * s * s;
        if (pc)
          (*pc)[i] = closed && std::abs(p.x) <= m.contact_x + 1e-12 &&
                             std::abs(p.y) <= 1.5e-3 + 1e-12 && p.region != 0
                         ? 80e3
                         : 0.0;
      }
      w.append(t, set);
      scalars.push_back(
          {{"transvalvular_pressure", 120 * vsph::units::kMmHg * std::sin(M_PI * t / 0.8)}});
    }
  }
  write_scalars(file, scalars);
  write_solver_manifest(dir);
}

double triangle(double t) {
  if (t <= 0.1) return std::max(0.0, t / 0.1);
  if (t <= 0.3) return (0.3 - t) / 0.2;
  return 0.0;
}

double aortic_flow(double t, const Aortic& a) {
  return triangle(t) - a.backflow * std::clamp((t - 0.3) / 0.05, 0.0, 1.0);
}

void write_aortic(const fs::path& dir, const Aortic& a) {
  const double s = a.s, R = a.R, L = a.L;
  const std::vector<double> times{0.0, 0.025, 0.05, 0.075, 0.1, 0.15, 0.2, 0.25,
                                  0.3, 0.35,  0.4,  0.5,   0.6, 0.7,  0.8};
  std::vector<json> scalars;
  fs::path file = dir / "results.h5";
  json openings = json::array({{{"name", "inlet"},
                                {"kind", "inlet"},
                                {"centre", {0, 0, 0}},
                                {"normal", {0, 0, -1}},
                                {"radius", R}},
                               {{"name", "outlet"},
                                {"kind", "outlet"},
                                {"centre", {0, 0, L}},
                                {"normal", {0, 0, 1}},
                                {"radius", R}}});
  if (a.second_outlet_radius > 0)
    openings.push_back({{"name", "outlet_b"},
                        {"kind", "outlet"},
                        {"centre", {0, 0, L}},
                        {"normal", {0, 0, 1}},
                        {"radius", a.second_outlet_radius}});
  // Fluid lattice and wall ring (one layer facing the lumen at r = R + s / 2).
  std::vector<double> fx, wx;
  std::vector<int> wreg;
  const int n = static_cast<int>(std::ceil(R / s));
  for (int k = 0; (k + 0.5) * s < L; ++k) {
    double z = (k + 0.5) * s;
    for (int j = -n; j <= n; ++j)
      for (int i = -n; i <= n; ++i)
        if (std::hypot(i * s, j * s) <= R) fx.insert(fx.end(), {i * s, j * s, z});
    const int nt = static_cast<int>(2 * M_PI * R / s);
    for (int q = 0; q < nt; ++q) {
      double ph = 2 * M_PI * q / nt;
      wx.insert(wx.end(), {(R + s / 2) * std::cos(ph), (R + s / 2) * std::sin(ph), z});
      wreg.push_back(z < 8e-3 ? vsph::kRegionAscending : vsph::kRegionArch);
    }
  }
  const size_t nf = fx.size() / 3, nw = wx.size() / 3;
  {
    auto w = vsph::ResultsWriter::create(file);
    for (double t : times) {
      const double f = aortic_flow(t, a), Q = a.Qp * f, G = a.Gp * f;
      const double umax = 2 * Q / (M_PI * R * R), vj = Q / (M_PI * a.Rj * a.Rj);
      ParticleSet set;
      set.attributes = {{"spacing", s}, {"smoothing_length", 1.4 * s}, {"valve_axis", {0, 0, 1}}};
      if (a.openings_in_results) set.attributes["openings"] = openings;
      // Fluid particles below z = buffer_depth form the inlet buffer body.
      std::vector<double> bx[2];
      for (size_t i = 0; i < nf; ++i)
        bx[fx[3 * i + 2] < a.buffer_depth ? 1 : 0].insert(
            bx[fx[3 * i + 2] < a.buffer_depth ? 1 : 0].end(), fx.begin() + 3 * i,
            fx.begin() + 3 * i + 3);
      for (int part = 0; part < 2; ++part) {
        const size_t np = bx[part].size() / 3;
        if (part == 1 && np == 0) continue;
        Body& fb = set.add_body(part == 0 ? "fluid" : "inlet_buffer", "fluid", np);
        fb.add("position", 3, "m").real = bx[part];
        fb.add("velocity", 3, "m/s");
        fb.add("pressure", 1, "Pa");
        fb.add("volume", 1, "m^3");
        auto& u = fb.at("velocity").real;
        auto& p = fb.at("pressure").real;
        auto& v = fb.at("volume").real;
        const std::vector<double>& x = bx[part];
        for (size_t i = 0; i < np; ++i) {
          double r2 = x[3 * i] * x[3 * i] + x[3 * i + 1] * x[3 * i + 1], z = x[3 * i + 2];
          bool jet = z >= 7e-3 && z <= 9e-3;
          u[3 * i + 2] = jet ? (r2 <= a.Rj * a.Rj ? vj : 0.0) : umax * (1 - r2 / (R * R));
          p[i] = 1e4 + G * (L - z);
          v[i] = s * s * s;
        }
      }
      Body& wb = set.add_body("wall", "boundary", nw);
      wb.add("position", 3, "m").real = wx;
      wb.add("layer", 1, "1", true);
      wb.add("volume", 1, "m^3").real.assign(nw, s * s * s);
      wb.add("region", 1, "1", true).ints = wreg;
      if (a.with_wss) {
        auto& tau = wb.add("wss", 3, "Pa").real;
        for (size_t i = 0; i < nw; ++i)
          tau[3 * i + 2] =
              wreg[i] == vsph::kRegionAscending ? a.tau_asc * f : a.tau_arch * (f - 0.5);
      }
      json sc{{"transvalvular_pressure", G * 8e-3}};
      if (a.mechanical) {
        std::vector<double> mx;
        for (int q = 0; q < 160; ++q) {
          double ph = 2 * M_PI * q / 160;
          mx.insert(mx.end(), {R * std::cos(ph), R * std::sin(ph), 5e-3});
        }
        for (double yh : {-1.5e-3, 1.5e-3})
          for (int i = -6; i <= 6; ++i)
            for (int k = 0; k < 5; ++k) mx.insert(mx.end(), {i * s, yh, 5e-3 + k * s});
        Body& mb = set.add_body("mechanical_valve", "rigid_body", mx.size() / 3);
        mb.add("position", 3, "m").real = mx;
        mb.attributes = {{"centre", {0, 0, 5e-3}},
                         {"axis", {0, 0, 1}},
                         {"diameter", 2 * R},
                         {"angle_closed_deg", 30.0},
                         {"angle_open_deg", 85.0}};
        auto open = [t](double shut) {
          return std::min(std::clamp(t / 0.05, 0.0, 1.0),
                          std::clamp(1 - (t - 0.3) / (shut - 0.3), 0.0, 1.0));
        };
        sc["valve_angle_deg"] = {30 + 55 * open(0.4), 30 + 55 * open(0.5)};
      }
      w.append(t, set);
      scalars.push_back(sc);
    }
  }
  write_scalars(file, scalars);
  write_solver_manifest(dir);
}

}  // namespace synth
