#include "fixture_tree.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "valvesph/core/config.hpp"
#include "valvesph/core/h5.hpp"
#include "valvesph/core/manifest.hpp"
#include "valvesph/core/particles.hpp"
#include "valvesph/core/results.hpp"

namespace vsph::test {

fs::path fixtures_dir() { return fs::path(VALVESPH_SOURCE_DIR) / "tests/reports/fixtures"; }

fs::path fresh_dir(const std::string& name) {
  fs::path d =
      fs::temp_directory_path() / ("vsph_report_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int run(const std::string& cmd, const fs::path& log) {
  int rc = std::system((cmd + " >" + log.string() + " 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

void remove_output(const fs::path& dir) {
  if (std::getenv("VALVESPH_KEEP_TEST_OUTPUT")) return;
  std::error_code ec;
  fs::remove_all(dir, ec);
}

namespace {

void write_manifest(const fs::path& dir, const std::string& stage, const json& summary,
                    const json& section = {{"example", 1}}) {
  Manifest m;
  m.stage = stage;
  m.tool_version = "0.1.0+gtest";
  m.git_commit = "0123456789abcdef0123456789abcdef01234567";
  m.config = {{"id", "fixture"}, {stage, section}};
  m.config_hash = config_hash(m.config);
  m.start = m.end = now_iso8601();
  m.wall_s = 1.5;
  m.status = "ok";
  m.summary = summary;
  m.outputs = hash_outputs(dir);
  m.write(dir);
}

// A curved 20 x 10 sheet of leaflet particles (two leaflets, six regions) with a stress that
// grows towards the free edge; the rows nearest the free edge are in contact.
ParticleSet leaflet_step(double load) {
  const int nu = 20, nv = 10;
  ParticleSet s;
  s.attributes = {{"valve_axis", {0.0, 0.0, -1.0}}};
  Body& b = s.add_body("leaflets", "elastic_solid", nu * nv);
  // Add every field before taking references: adding one may move the others.
  b.add("position", 3, "m");
  b.add("cauchy_stress", 9, "Pa");
  b.add("leaflet_id", 1, "1", true);
  b.add("region", 1, "1", true);
  b.add("contact", 1, "1", true);
  auto& pos = b.at("position").real;
  auto& sig = b.at("cauchy_stress").real;
  auto& lid = b.at("leaflet_id").ints;
  auto& reg = b.at("region").ints;
  auto& con = b.at("contact").ints;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      size_t k = static_cast<size_t>(i * nv + j);
      double a = M_PI * i / (nu - 1);
      pos[3 * k] = 0.015 * std::cos(a),
              pos[3 * k + 1] = 0.015 * std::sin(a) * (j < nv / 2 ? 1 : -1);
      pos[3 * k + 2] = -0.001 * j;
      lid[k] = j < nv / 2 ? 0 : 1;
      reg[k] = (lid[k] == 0 ? 1 : 4) + std::min(2, i * 3 / nu);
      con[k] = (j == nv / 2 - 1 || j == nv / 2) ? 1 : 0;
      double sx = load * (50e3 + 10e3 * j + 2e3 * i);
      sig[9 * k] = sx, sig[9 * k + 4] = 0.3 * sx, sig[9 * k + 8] = 0.1 * sx;
      sig[9 * k + 1] = sig[9 * k + 3] = 0.05 * sx;
    }
  return s;
}

// Fluid in a 12 mm tube on a 2 mm grid (z 0-30 mm), axial Poiseuille speed scaled by `load`.
void add_fluid(ParticleSet& s, double load) {
  std::vector<double> pos, vel;
  for (int iz = 0; iz <= 15; ++iz)
    for (int ix = -6; ix <= 6; ++ix)
      for (int iy = -6; iy <= 6; ++iy) {
        const double x = 2.0 * ix, y = 2.0 * iy, r2 = x * x + y * y;
        if (r2 > 144) continue;
        pos.insert(pos.end(), {x * 1e-3, y * 1e-3, 2.0 * iz * 1e-3});
        vel.insert(vel.end(), {0.0, 0.0, 1.5 * (1 - r2 / 144) * load});
      }
  Body& b = s.add_body("fluid", "fluid", pos.size() / 3);
  b.add("position", 3, "m");
  b.add("velocity", 3, "m/s");
  b.at("position").real = pos;
  b.at("velocity").real = vel;
}

void write_results(const fs::path& file, bool fluid) {
  {
    auto w = ResultsWriter::create(file);
    for (int k = 0; k < 5; ++k) {
      ParticleSet s = leaflet_step(1.0 + std::sin(M_PI * k / 4.0));
      if (fluid) add_fluid(s, std::sin(M_PI * k / 4.0));
      w.append(0.1 * k, s);
    }
  }
  h5::Handle f = h5::open_file(file, true);
  for (int k = 0; k < 5; ++k) {
    h5::Handle g = h5::open_group(f.id(), step_group(k));
    json sc{{"transvalvular_pressure", 120 * 133.322 * std::sin(M_PI * k / 4.0)},
            {"flow_inlet", 1e-4 * std::sin(M_PI * k / 4.0)}};
    h5::set_attr(g.id(), "scalars", sc.dump());
  }
}

// The metrics stage's fields.h5 layout: leaflets at peak systole and/or the wall indices.
void write_fields(const fs::path& file, bool wall, bool leaflets) {
  ParticleSet s;
  if (leaflets) {
    ParticleSet step = leaflet_step(2.0);
    const Body& src = step.body("leaflets");
    Body& b = s.add_body("leaflets", "elastic_solid", src.count);
    b.attributes = {{"time", 0.36}};
    b.add("position", 3, "m");
    b.add("max_principal_stress", 1, "Pa");
    b.add("leaflet_id", 1, "1", true);
    b.add("region", 1, "1", true);
    b.add("contact_pressure", 1, "Pa");
    b.at("position").real = src.at("position").real;
    b.at("leaflet_id").ints = src.at("leaflet_id").ints;
    b.at("region").ints = src.at("region").ints;
    for (size_t i = 0; i < src.count; ++i) {
      b.at("max_principal_stress").real[i] = src.at("cauchy_stress").real[9 * i];
      b.at("contact_pressure").real[i] = src.at("contact").ints[i] ? 80e3 : 10e3;
    }
  }
  if (!wall) {
    write_particles_file(file, s);
    return;
  }
  const int n = 30, m = 16;
  Body& b = s.add_body("wall", "boundary", n * m);
  b.add("position", 3, "m");
  b.add("tawss", 1, "Pa");
  b.add("osi", 1, "1");
  b.add("ecap", 1, "1/Pa");
  auto& pos = b.at("position").real;
  auto& ta = b.at("tawss").real;
  auto& osi = b.at("osi").real;
  auto& ec = b.at("ecap").real;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      size_t k = static_cast<size_t>(i * m + j);
      double a = 2 * M_PI * j / m;
      pos[3 * k] = 0.012 * std::cos(a), pos[3 * k + 1] = 0.012 * std::sin(a),
              pos[3 * k + 2] = 0.003 * i;
      ta[k] = 0.3 + 2.0 * i / n;
      osi[k] = 0.05 + 0.3 * (1 + std::cos(a)) / 2;
      ec[k] = osi[k] / ta[k];
    }
  write_particles_file(file, s);
}

// The lumen surface of the fixture wall (write_fields): the 12 mm cylinder, 0-87 mm, in mm as
// the segmentation writes structures (VTK XML PolyData, ASCII).
void write_lumen(const fs::path& file) {
  const int n = 30, m = 16;
  std::ostringstream pts, conn, off;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      double a = 2 * M_PI * j / m;
      pts << 12 * std::cos(a) << " " << 12 * std::sin(a) << " " << 3.0 * i << " ";
    }
  int tris = 0;
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j < m; ++j) {
      int a = i * m + j, b = i * m + (j + 1) % m, c = a + m, d = b + m;
      conn << a << " " << b << " " << d << " " << a << " " << d << " " << c << " ";
      off << 3 * (++tris) << " " << 3 * (++tris) << " ";
    }
  std::ofstream(file) << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
                         "byte_order=\"LittleEndian\"><PolyData><Piece NumberOfPoints=\""
                      << n * m << "\" NumberOfPolys=\"" << tris
                      << "\"><Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" "
                         "format=\"ascii\">"
                      << pts.str()
                      << "</DataArray></Points><Polys><DataArray type=\"Int64\" "
                         "Name=\"connectivity\" format=\"ascii\">"
                      << conn.str()
                      << "</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">"
                      << off.str() << "</DataArray></Polys></Piece></PolyData></VTKFile>\n";
}

}  // namespace

fs::path make_case_tree(const fs::path& out, const TreeOptions& o) {
  auto where = [](const std::string& f) {
    return fs::path(f).is_absolute() ? fs::path(f) : fixtures_dir() / f;
  };
  json mj = read_json_file(where(o.metrics_fixture).string());
  fs::path c = out / mj["case_id"].get<std::string>();
  fs::create_directories(c / "metrics");
  fs::copy_file(where(o.metrics_fixture), c / "metrics" / "metrics.json");
  if (!o.curves_fixture.empty())
    fs::copy_file(where(o.curves_fixture), c / "metrics" / "curves.csv");
  if (o.wall_fields || o.leaflet_fields)
    write_fields(c / "metrics" / "fields.h5", o.wall_fields, o.leaflet_fields);
  json cycle{{"example", 1}};
  double period = o.cycle_period;
  if (period <= 0 && !o.curves_fixture.empty()) {
    std::ifstream in(where(o.curves_fixture));
    std::string line, last;
    while (std::getline(in, line))
      if (!line.empty()) last = line;
    period = std::stod(last.substr(0, last.find(',')));
  }
  if (period > 0) cycle = {{"cycle_start", 0.0}, {"cycle_period", period}};
  if (o.fluid)
    cycle["planes"] = {{{"name", "vena_contracta"},
                        {"role", "vena_contracta"},
                        {"centre", {0.0, 0.0, 10.0}},
                        {"normal", {0.0, 0.0, 1.0}},
                        {"radius", 12.0}}};
  write_manifest(c / "metrics", "metrics", json::object(), cycle);
  if (o.lumen) {
    fs::create_directories(c / "segmentation" / "structures");
    write_lumen(c / "segmentation" / "structures" / "lumen.vtp");
    write_manifest(c / "segmentation", "segmentation", json::object());
  }
  if (o.particles) {
    // The particles stage's layout of the fixture leaflets: one layer, reference = peak shape.
    fs::create_directories(c / "particles");
    ParticleSet step = leaflet_step(1.0);
    const Body& src = step.body("leaflets");
    ParticleSet ps;
    ps.attributes = {{"valve_axis", {0.0, 0.0, -1.0}}, {"spacing", 0.002}};
    Body& b = ps.add_body("leaflets", "elastic_solid", src.count);
    b.attributes = {{"layers", 1}};
    b.add("position", 3, "m");
    b.add("reference_position", 3, "m");
    b.add("layer", 1, "1", true);
    b.add("leaflet_id", 1, "1", true);
    b.at("position").real = b.at("reference_position").real = src.at("position").real;
    b.at("leaflet_id").ints = src.at("leaflet_id").ints;
    write_particles_file(c / "particles" / "particles.h5", ps);
    write_manifest(c / "particles", "particles", json::object());
  }
  if (o.solver) {
    fs::create_directories(c / "solver");
    write_results(c / "solver" / "results.h5", o.fluid);
    std::ofstream(c / "solver" / "log.txt") << "12:00:00 [warn] time step reduced 3 times\n";
    write_manifest(c / "solver", "solver",
                   {{"steps", 5000}, {"mass_balance_error", 1.2e-4}, {"max_penetration_m", 2e-5}});
  }
  return c;
}

fs::path write_case_file(const fs::path& case_dir, const std::string& report_json) {
  json mj = read_json_file((case_dir / "metrics" / "metrics.json").string());
  json c{{"id", mj["case_id"]},
         {"scenario", mj["scenario"]},
         {"inputs", {{"phantom", "aorta"}}},
         {"report", json::parse(report_json)}};
  // report.pdf only where a test asks for it (Chromium takes a second or two).
  if (!c["report"].contains("pdf")) c["report"]["pdf"] = false;
  fs::path f = case_dir.parent_path() / (mj["case_id"].get<std::string>() + ".json");
  std::ofstream(f) << c.dump(2);
  return f;
}

}  // namespace vsph::test
