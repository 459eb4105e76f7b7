// Small synthetic solver outputs (results.h5 + manifest.json) with known closed-form metrics,
// written with core's ResultsWriter in the docs/contracts.md layout.
#pragma once
#include <filesystem>
#include <string>

#include "valvesph/core/config.hpp"

namespace synth {

namespace fs = std::filesystem;

/// A fresh empty folder under the temp directory, removed when the test process exits
/// (kept when the environment variable VSPH_KEEP_TEST_OUTPUT is set).
fs::path fresh_dir(const std::string& name);

/// Geometry of the mitral case (SI).
struct Mitral {
  double s = 0.5e-3;         // spacing
  double Ra = 12e-3;         // annulus radius (plane z = 0, valve axis +z)
  double gap = 2e-3;         // closed: strip |y| < gap / 2 stays open
  double prolapse = 1.5e-3;  // P2 (|y| >= 2 mm) rises this far to -z (atrium) when closed
  double contact_x = 5e-3;   // contact (80 kPa) on |x| <= this, |y| <= 1.5 mm, when closed
  double saddle = 0.0;       // annulus (and the closed leaflets) raised saddle cos(2 phi) to -z
  bool with_contact = true;  // write contact_pressure
};

/// Writes SOLVER_DIR/results.h5 of a mitral cycle: 11 steps over [0, 0.8] s, open before
/// 0.2 s and after 0.6 s, peak transvalvular pressure at 0.4 s; region r carries uniaxial
/// Cauchy stress 20 r kPa along x (F = diag(1.1, 1, 1/1.1), P = sigma F^-T).
void write_mitral(const fs::path& solver_dir, const Mitral& m = {});

/// Geometry and waveforms of the aortic case (SI).
struct Aortic {
  double s = 0.5e-3, R = 4e-3, L = 16e-3;  // straight tube along z, inlet z = 0, outlet z = L
  double Qp = 20e-6;                       // peak flow (m^3/s) at 0.1 s, triangle to 0.3 s
  double Gp = 2.0e4;                       // peak pressure gradient (Pa/m)
  double Rj = 2e-3;                        // plug jet radius on z in [7, 9] mm
  double tau_asc = 2.0, tau_arch = 4.0;    // WSS scales (Pa); ascending z < 8 mm, arch above
  bool with_wss = true;
  // Optional bileaflet mechanical valve at z = 5 mm (housing ring of 160 particles at radius R,
  // two vertical plates at y = +-1.5 mm over |x| <= 3 mm, 5 particles high; stops 30 / 85 deg),
  // and the step scalar valve_angle_deg: both leaflets open 30 -> 85 deg on [0, 0.05] s, close
  // from 0.3 s, leaflet 1 reaching 30 deg at 0.4 s, leaflet 2 at 0.5 s.
  bool mechanical = false;
  // Backflow: Q / Qp = triangle(t) - backflow x (ramp 0 -> 1 on [0.3, 0.35] s, then 1).
  double backflow = 0;
  double buffer_depth = 0;          // fluid below this z is written as body inlet_buffer
  bool openings_in_results = true;  // false: the results carry no openings attribute
  // > 0: a second outlet "outlet_b" on the outlet plane, this opening radius about the axis.
  double second_outlet_radius = 0;
};

/// Writes SOLVER_DIR/results.h5 of an aortic cycle on uneven times: Poiseuille flow with
/// Q(t) a triangle (0 -> Qp at 0.1 s -> 0 at 0.3 s, 0 after), p = p0 + G(t) (L - z) with
/// G(t) = Gp Q(t) / Qp, a plug jet carrying the same Q on z in [7, 9] mm, and wall WSS
/// tau_asc Q/Qp (ascending) and tau_arch (Q/Qp - 1/2) (arch) along z.
void write_aortic(const fs::path& solver_dir, const Aortic& a = {});

/// Triangle waveform Q(t) / Qp of the aortic case (without backflow).
double triangle(double t);

/// Q(t) / Qp of the aortic case: the triangle less its backflow.
double aortic_flow(double t, const Aortic& a);

/// A manifest.json saying stage `stage` finished in `dir`.
/// `config`: the resolved configuration it records (e.g. the solver's cycle).
void write_solver_manifest(const fs::path& dir, const std::string& stage = "solver",
                           const vsph::json& config = vsph::json::object());

}  // namespace synth
