// Helpers for the segmentation tests: temporary folders, case files and running the stage.
#pragma once
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "valvesph/segmentation/mesh.hpp"

namespace segtest {

namespace fs = std::filesystem;
using json = nlohmann::json;

inline fs::path shared(const std::string& rel) {
  return fs::path(VALVESPH_SHARED_DIR) / "data" / rel;
}

inline fs::path tmp_root() {
  return fs::temp_directory_path() / ("vsph_seg_" + std::to_string(::getpid()));
}
// Removes this process's scratch folders when the test program ends.
inline struct TmpCleanup {
  ~TmpCleanup() {
    std::error_code ec;
    fs::remove_all(tmp_root(), ec);
  }
} tmp_cleanup;

inline fs::path tmp_dir(const std::string& name) {
  fs::path d = tmp_root() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

struct RunResult {
  int rc;
  std::string err;  // stderr
};

/// Writes `kase` to dir/case.json and runs valvesph-segment --out dir/out, after
/// `shell_prefix` in the same shell (e.g. "ulimit -v 2000000; ").
inline RunResult run_segment(const json& kase, const fs::path& dir,
                             const std::string& shell_prefix = "") {
  std::ofstream(dir / "case.json") << kase.dump(2);
  std::string cmd = shell_prefix + std::string(VALVESPH_BIN_DIR) + "/valvesph-segment --case " +
                    (dir / "case.json").string() + " --out " + (dir / "out").string() +
                    " --log-level error 2> " + (dir / "err.txt").string() + " > /dev/null";
  int st = std::system(cmd.c_str());
  std::ifstream e(dir / "err.txt");
  std::stringstream ss;
  ss << e.rdbuf();
  return {WEXITSTATUS(st), ss.str()};
}

/// A mitral_structural case on the built-in phantom with the given phantom_mitral parameters.
inline json mitral_phantom_case(const std::string& id, const json& params) {
  return {{"id", id},
          {"scenario", "mitral_structural"},
          {"inputs", {{"phantom", "mitral"}, {"phantom_mitral", params}}}};
}

inline json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

/// Open tube around the z axis: `n` points per ring at angles 2 pi i / n, `rings` + 1 rings
/// from z = 0 (radius r0) to z = h (radius r1); no caps.
inline vsph::seg::TriMesh tube_mesh(int n, int rings, double r0, double r1, double h) {
  vsph::seg::TriMesh m;
  for (int k = 0; k <= rings; ++k) {
    const double r = r0 + (r1 - r0) * k / rings;
    for (int i = 0; i < n; ++i) {
      const double t = 2 * M_PI * i / n;
      m.points.push_back({r * std::cos(t), r * std::sin(t), h * k / rings});
    }
  }
  for (int k = 0; k < rings; ++k)
    for (int i = 0; i < n; ++i) {
      const int a = k * n + i, b = k * n + (i + 1) % n;
      m.tris.push_back({a, b, b + n});
      m.tris.push_back({a, b + n, a + n});
    }
  return m;
}

/// Flat disc at height z: centre point, then `rings` rings of `n` points (the outer one at
/// radius r, angles 2 pi i / n + phase).
inline vsph::seg::TriMesh disc_mesh(double z, double r, int n, int rings, double phase = 0) {
  vsph::seg::TriMesh m;
  m.points.push_back({0, 0, z});
  for (int k = 1; k <= rings; ++k)
    for (int i = 0; i < n; ++i) {
      const double t = 2 * M_PI * i / n + phase, rk = r * k / rings;
      m.points.push_back({rk * std::cos(t), rk * std::sin(t), z});
    }
  auto at = [&](int k, int i) { return 1 + (k - 1) * n + (i % n); };
  for (int i = 0; i < n; ++i) m.tris.push_back({0, at(1, i), at(1, i + 1)});
  for (int k = 1; k < rings; ++k)
    for (int i = 0; i < n; ++i) {
      m.tris.push_back({at(k, i), at(k + 1, i), at(k + 1, i + 1)});
      m.tris.push_back({at(k, i), at(k + 1, i + 1), at(k, i + 1)});
    }
  return m;
}

/// Appends b's triangles and points to a (no merging).
inline void append_mesh(vsph::seg::TriMesh& a, const vsph::seg::TriMesh& b) {
  const int base = static_cast<int>(a.points.size());
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  for (auto f : b.tris) a.tris.push_back({f[0] + base, f[1] + base, f[2] + base});
}

/// ASCII STL with 12 significant digits.
inline void write_stl(const vsph::seg::TriMesh& m, const fs::path& path) {
  std::ofstream f(path);
  f.precision(12);
  f << "solid s\n";
  for (const auto& t : m.tris) {
    f << "facet normal 0 0 0\nouter loop\n";
    for (int v : t)
      f << "vertex " << m.points[v].x() << " " << m.points[v].y() << " " << m.points[v].z() << "\n";
    f << "endloop\nendfacet\n";
  }
  f << "endsolid s\n";
}

}  // namespace segtest
