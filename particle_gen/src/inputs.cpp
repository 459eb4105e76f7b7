#include "valvesph/particle_gen/inputs.hpp"

#include <algorithm>
#include <cmath>

#include "valvesph/core/check.hpp"
#include "valvesph/segmentation/vtk_io.hpp"

namespace vsph::pgen {

namespace {

Vec3 point_mm(const json& j, const std::string& where) {
  VSPH_CHECK(
      j.is_array() && j.size() == 3 && j[0].is_number() && j[1].is_number() && j[2].is_number(),
      where << ": expected [x, y, z] in mm");
  return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>()) * 1e-3;
}

std::vector<Vec3> points_mm(const json& j, const std::string& where) {
  VSPH_CHECK(j.is_array(), where << ": expected a list of [x, y, z]");
  std::vector<Vec3> out;
  for (size_t i = 0; i < j.size(); ++i)
    out.push_back(point_mm(j[i], where + "[" + std::to_string(i) + "]"));
  return out;
}

Vec3 unit(const json& j, const std::string& where) {
  VSPH_CHECK(
      j.is_array() && j.size() == 3 && j[0].is_number() && j[1].is_number() && j[2].is_number(),
      where << ": expected [x, y, z]");
  Vec3 v(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
  VSPH_CHECK(v.norm() > 1e-12, where << ": zero vector");
  return v.normalized();
}

std::string text(const json& o, const char* key, const std::string& def, const std::string& where) {
  if (!o.contains(key)) return def;
  VSPH_CHECK(o[key].is_string(), where << "." << key << ": expected a string");
  return o[key].get<std::string>();
}

Landmarks landmarks_from(const json& j, const fs::path& file) {
  Landmarks L;
  L.file = file;
  L.raw = j;
  const std::string f = file.string();
  VSPH_CHECK(j.is_object(), f << ": expected a JSON object");
  if (j.contains("units"))
    VSPH_CHECK(j["units"] == "mm", f << ": units: '" << j["units"].dump() << "' (expected mm)");
  if (j.contains("phase") && j["phase"].is_string()) L.phase = j["phase"].get<std::string>();
  if (j.contains("valve_axis") && !j["valve_axis"].is_null())
    L.valve_axis = unit(j["valve_axis"], f + ": valve_axis");
  if (j.contains("annulus_centre") && !j["annulus_centre"].is_null())
    L.annulus_centre = point_mm(j["annulus_centre"], f + ": annulus_centre");
  if (j.contains("annulus") && !j["annulus"].is_null())
    L.annulus = points_mm(j["annulus"], f + ": annulus");
  if (j.contains("free_edges") && j["free_edges"].is_object()) {
    const json& fe = j["free_edges"];
    if (fe.contains("anterior"))
      L.free_edge_anterior = points_mm(fe["anterior"], f + ": free_edges.anterior");
    if (fe.contains("posterior"))
      L.free_edge_posterior = points_mm(fe["posterior"], f + ": free_edges.posterior");
  }
  auto opt_point = [&](const json& obj, const char* key, const std::string& where) {
    std::optional<Vec3> p;
    if (obj.is_object() && obj.contains(key) && !obj[key].is_null())
      p = point_mm(obj[key], where + "." + key);
    return p;
  };
  if (j.contains("papillary_tips")) {
    L.tip_anterolateral = opt_point(j["papillary_tips"], "anterolateral", f + ": papillary_tips");
    L.tip_posteromedial = opt_point(j["papillary_tips"], "posteromedial", f + ": papillary_tips");
  }
  if (j.contains("commissures")) {
    L.commissure_anterolateral = opt_point(j["commissures"], "anterolateral", f + ": commissures");
    L.commissure_posteromedial = opt_point(j["commissures"], "posteromedial", f + ": commissures");
  }
  if (j.contains("openings") && !j["openings"].is_null()) {
    VSPH_CHECK(j["openings"].is_array(), f << ": openings: expected a list");
    for (size_t i = 0; i < j["openings"].size(); ++i) {
      const json& o = j["openings"][i];
      const std::string w = f + ": openings[" + std::to_string(i) + "]";
      VSPH_CHECK(o.is_object(), w << ": expected an object");
      Opening op;
      op.name = text(o, "name", "opening_" + std::to_string(i), w);
      op.kind = text(o, "kind", "", w);
      VSPH_CHECK(op.kind == "inlet" || op.kind == "outlet",
                 w << ": kind: '" << op.kind << "' is not inlet or outlet");
      VSPH_CHECK(o.contains("centre"), w << ": centre: required");
      VSPH_CHECK(o.contains("normal"), w << ": normal: required");
      op.centre = point_mm(o["centre"], w + ".centre");
      op.normal = unit(o["normal"], w + ".normal");
      if (o.contains("area_mm2") && o["area_mm2"].is_number())
        op.area = o["area_mm2"].get<double>() * 1e-6;
      if (o.contains("diameter_mm") && o["diameter_mm"].is_number())
        op.diameter = o["diameter_mm"].get<double>() * 1e-3;
      if (op.diameter <= 0 && op.area > 0) op.diameter = 2 * std::sqrt(op.area / M_PI);
      VSPH_CHECK(op.diameter > 0, w << " '" << op.name << "': diameter_mm or area_mm2 required");
      L.openings.push_back(op);
    }
  }
  return L;
}

}  // namespace

Landmarks read_landmarks(const fs::path& file) {
  VSPH_CHECK(fs::is_regular_file(file), file.string() << ": landmarks file does not exist");
  return read_json_file(file.string(), [&](const json& j) { return landmarks_from(j, file); });
}

TriMesh read_structure(const fs::path& path, double to_metres) {
  TriMesh m = seg::read_surface(path);
  for (auto& p : m.points) p *= to_metres;
  if (auto it = m.point_data.find("thickness_mm"); it != m.point_data.end()) {
    // Checked where it is used (thickness_source segmented): borders may carry 0.
    for (double& t : it->second) t *= 1e-3;
    m.point_data[kThicknessField] = std::move(it->second);
    m.point_data.erase("thickness_mm");
  }
  return m;
}

SegmentationInputs read_segmentation(const fs::path& dir) {
  SegmentationInputs in;
  in.dir = dir;
  in.landmarks = read_landmarks(dir / "landmarks.json");
  const fs::path s = dir / "structures";
  auto opt = [&](const char* name) {
    std::optional<TriMesh> m;
    fs::path p = s / (std::string(name) + ".vtp");
    if (fs::is_regular_file(p)) {
      m = read_structure(p, 1e-3);
      m->name = name;
    }
    return m;
  };
  in.anterior = opt("anterior_leaflet");
  in.posterior = opt("posterior_leaflet");
  in.lumen = opt("lumen");
  for (int k = 1; k <= 3; ++k) {
    auto m = opt(("aortic_leaflet_" + std::to_string(k)).c_str());
    if (m) in.aortic_leaflets.push_back(std::move(*m));
  }
  return in;
}

}  // namespace vsph::pgen
