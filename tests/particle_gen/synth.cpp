#include "synth.hpp"

#include <cmath>
#include <fstream>
#include <random>

#include "valvesph/core/manifest.hpp"
#include "valvesph/segmentation/vtk_io.hpp"

namespace vsph::pgen::test {

namespace {
double rad(double deg) { return deg * M_PI / 180; }
json mm(const Vec3& v) { return json::array({v.x() * 1e3, v.y() * 1e3, v.z() * 1e3}); }
Vec3 cone(const MitralGeometry& g, double phi, double s) {
  const double rho = g.R - (g.R - g.r) * s;
  return Vec3(rho * std::cos(phi), rho * std::sin(phi), g.Hz * s);
}
}  // namespace

double sector_area(const MitralGeometry& g, double d0, double d1) {
  const double slant = std::hypot(g.R - g.r, g.Hz);
  return rad(d1 - d0) * 0.5 * (g.R + g.r) * slant;
}

TriMesh mitral_leaflet(const MitralGeometry& g, double d0, double d1, int region0,
                       const std::string& name) {
  TriMesh m;
  m.name = name;
  std::vector<int>& region = m.cell_data["region"];
  for (int j = 0; j <= g.ns; ++j)
    for (int i = 0; i <= g.na; ++i)
      m.points.push_back(cone(g, rad(d0 + (d1 - d0) * i / g.na), double(j) / g.ns));
  auto id = [&](int i, int j) { return j * (g.na + 1) + i; };
  for (int j = 0; j < g.ns; ++j)
    for (int i = 0; i < g.na; ++i) {
      const int reg = region0 + std::min(2, 3 * i / g.na);  // thirds: 1, 2, 3 scallops
      m.tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      region.push_back(reg);
      region.push_back(reg);
    }
  m.point_data[kThicknessField].assign(m.points.size(), 0.8e-3);
  return m;
}

json mitral_landmarks(const MitralGeometry& g, bool with_tips) {
  json ring = json::array(), fa = json::array(), fp = json::array();
  for (int i = 0; i < 72; ++i) ring.push_back(mm(cone(g, rad(5.0 * i), 0)));
  for (int i = 0; i <= 40; ++i) {
    fa.push_back(mm(cone(g, rad(g.a0 + (g.a1 - g.a0) * i / 40.0), 1)));
    fp.push_back(mm(cone(g, rad(g.p0 + (g.p1 - g.p0) * i / 40.0), 1)));
  }
  json j{
      {"units", "mm"},
      {"frame", "LPS"},
      {"phase", "open"},
      {"valve_axis", {0, 0, 1}},
      {"annulus_centre", {0, 0, 0}},
      {"annulus", ring},
      {"free_edges", {{"anterior", fa}, {"posterior", fp}}},
      {"commissures",
       {{"anterolateral", mm(cone(g, rad(75), 0))}, {"posteromedial", mm(cone(g, rad(-75), 0))}}}};
  if (with_tips)
    j["papillary_tips"] = {
        {"anterolateral", mm(Vec3(6e-3 * std::cos(rad(75)), 6e-3 * std::sin(rad(75)), 30e-3))},
        {"posteromedial", mm(Vec3(6e-3 * std::cos(rad(-75)), 6e-3 * std::sin(rad(-75)), 30e-3))}};
  j["papillary_source"] = "landmark_file";
  return j;
}

TriMesh tube(double R, double L, int n, int m) {
  TriMesh t;
  t.name = "lumen";
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i < n; ++i)
      t.points.emplace_back(R * std::cos(2 * M_PI * i / n), R * std::sin(2 * M_PI * i / n),
                            L * j / m);
  auto id = [&](int i, int j) { return j * n + (i % n); };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      t.tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  // Caps: fans around a centre point, oriented outwards.
  const int c0 = int(t.points.size());
  t.points.emplace_back(0, 0, 0);
  const int c1 = int(t.points.size());
  t.points.emplace_back(0, 0, L);
  for (int i = 0; i < n; ++i) {
    t.tris.push_back({c0, id(i + 1, 0), id(i, 0)});
    t.tris.push_back({c1, id(i, m), id(i + 1, m)});
  }
  return t;
}

json tube_landmarks(double R, double L) {
  const double d = 2 * R * 1e3;
  return {{"units", "mm"},
          {"frame", "LPS"},
          {"phase", "open"},
          {"openings",
           {{{"name", "inlet"},
             {"kind", "inlet"},
             {"centre", {0, 0, 0}},
             {"normal", {0, 0, -1}},
             {"diameter_mm", d},
             {"area_mm2", M_PI * d * d / 4}},
            {{"name", "outlet"},
             {"kind", "outlet"},
             {"centre", {0, 0, L * 1e3}},
             {"normal", {0, 0, 1}},
             {"diameter_mm", d},
             {"area_mm2", M_PI * d * d / 4}}}}};
}

TriMesh thin_sheet(double w, double d, double t, int n) {
  // Two grids at y = +-t/2 joined by rim strips: a closed box sheet, outward oriented.
  TriMesh m;
  m.name = "sheet";
  auto grid = [&](double y, bool flip) {
    const int base = int(m.points.size());
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.points.emplace_back(-w / 2 + w * i / n, y, -d / 2 + d * j / n);
    auto id = [&](int i, int j) { return base + j * (n + 1) + i; };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        std::array<int, 3> a{id(i, j), id(i, j + 1), id(i + 1, j + 1)},
            b{id(i, j), id(i + 1, j + 1), id(i + 1, j)};
        if (flip) {
          std::swap(a[1], a[2]);
          std::swap(b[1], b[2]);
        }
        m.tris.push_back(a);
        m.tris.push_back(b);
      }
    return base;
  };
  const int top = grid(t / 2, false), bot = grid(-t / 2, true);
  auto ring = [&](int base) {
    std::vector<int> r;
    for (int i = 0; i < n; ++i) r.push_back(base + i);
    for (int j = 0; j < n; ++j) r.push_back(base + j * (n + 1) + n);
    for (int i = n; i > 0; --i) r.push_back(base + n * (n + 1) + i);
    for (int j = n; j > 0; --j) r.push_back(base + j * (n + 1));
    return r;
  };
  const auto rt = ring(top), rb = ring(bot);
  for (size_t k = 0; k < rt.size(); ++k) {
    const size_t k1 = (k + 1) % rt.size();
    m.tris.push_back({rt[k], rt[k1], rb[k1]});
    m.tris.push_back({rt[k], rb[k1], rb[k]});
  }
  return m;
}

void write_segmentation(const fs::path& dir, const std::vector<TriMesh>& structures,
                        const json& landmarks) {
  fs::create_directories(dir / "structures");
  for (const auto& s : structures) {
    TriMesh out;  // as the segmentation writes it: mm, thickness_mm and region
    out.tris = s.tris;
    for (const auto& p : s.points) out.points.push_back(p * 1e3);
    if (auto th = s.point_data.find(kThicknessField); th != s.point_data.end())
      for (double t : th->second) out.point_data["thickness_mm"].push_back(t * 1e3);
    if (auto rg = s.cell_data.find("region"); rg != s.cell_data.end())
      out.cell_data["region"] = rg->second;
    seg::write_vtp(out, dir / "structures" / (s.name + ".vtp"));
  }
  std::ofstream(dir / "landmarks.json") << landmarks.dump(2);
  Manifest m;
  m.stage = "segmentation";
  m.tool_version = "test";
  m.status = "ok";
  m.outputs = hash_outputs(dir);
  m.write(dir);
}

fs::path write_case(const fs::path& dir, const std::string& scenario, const json& particles) {
  fs::create_directories(dir);
  json c{{"id", "synthetic"}, {"scenario", scenario}, {"particles", particles}};
  const fs::path p = dir / "case.json";
  std::ofstream(p) << c.dump(2);
  return p;
}

fs::path temp_dir(const std::string& tag) {
  std::random_device rd;
  fs::path p = fs::temp_directory_path() / ("vsph_pgen_" + tag + "_" + std::to_string(rd()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

}  // namespace vsph::pgen::test
