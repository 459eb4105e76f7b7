#include "valvesph/segmentation/model_faces.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "valvesph/core/check.hpp"
#include "valvesph/core/log.hpp"

namespace vsph::seg {
namespace fs = std::filesystem;

std::vector<ModelFace> read_mdl_faces(const fs::path& mdl) {
  std::ifstream in(mdl);
  VSPH_CHECK(in, mdl.string() << ": cannot read the SimVascular model file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::regex tag(R"(<face\s([^>]*)>)"), attr(R"re((\w+)\s*=\s*"([^"]*)")re");
  std::vector<ModelFace> faces;
  std::set<int> ids;
  for (auto t = std::sregex_iterator(text.begin(), text.end(), tag); t != std::sregex_iterator();
       ++t) {
    std::map<std::string, std::string> a;
    const std::string body = (*t)[1];
    for (auto m = std::sregex_iterator(body.begin(), body.end(), attr); m != std::sregex_iterator();
         ++m)
      a[(*m)[1]] = (*m)[2];
    VSPH_CHECK(a.count("id") && a.count("name") && !a["name"].empty(),
               mdl.string() << ": <face " << body << "> lacks an id or a name");
    ModelFace f;
    try {
      size_t used = 0;
      f.id = std::stoi(a["id"], &used);
      if (used != a["id"].size()) throw std::invalid_argument(a["id"]);
    } catch (const std::exception&) {
      VSPH_FAIL(mdl.string() << ": face '" << a["name"] << "': id '" << a["id"]
                             << "' is not an integer");
    }
    f.name = a["name"];
    f.type = a.count("type") ? a["type"] : "";
    VSPH_CHECK(ids.insert(f.id).second, mdl.string() << ": face id " << f.id << " given twice");
    faces.push_back(f);
  }
  VSPH_CHECK(!faces.empty(), mdl.string() << ": no <face id=\"..\" name=\"..\"> elements");
  return faces;
}

std::vector<Cap> caps_from_model_faces(TriMesh& lumen, const std::string& array,
                                       const std::vector<int>& cap_ids,
                                       const std::string& inlet_face, const fs::path& surface) {
  const std::vector<int>& id = lumen.cell_data.at(array);
  std::map<int, std::vector<bool>> tris;  // face id -> its triangles
  for (size_t t = 0; t < id.size(); ++t) {
    auto& k = tris[id[t]];
    k.resize(id.size(), false);
    k[t] = true;
  }
  const fs::path mdl = fs::path(surface).replace_extension(".mdl");
  std::map<int, ModelFace> named;
  if (fs::exists(mdl))
    for (const auto& f : read_mdl_faces(mdl)) named[f.id] = f;
  VSPH_CHECK(!named.empty() || !cap_ids.empty(),
             surface.string() << ": its " << tris.size() << " faces (cell array " << array
                              << ") are not named: put the SimVascular .mdl beside it ("
                              << mdl.filename().string() << ") or list the cap face ids in "
                              << "inputs.cap_ids");
  std::vector<int> cap_faces = cap_ids;
  if (cap_faces.empty()) {
    for (const auto& [f, t] : tris) {
      VSPH_CHECK(named.count(f), mdl.string() << ": face id " << f << " of " << surface.string()
                                              << " is not among its faces");
      const ModelFace& m = named[f];
      const bool cap = m.type == "cap" || (m.type.empty() && m.name.rfind("cap_", 0) == 0);
      const bool wall = m.type == "wall" || (m.type.empty() && m.name.rfind("wall_", 0) == 0);
      VSPH_CHECK(cap || wall, mdl.string() << ": face '" << m.name << "' (id " << f
                                           << ") is neither a wall nor a cap (type '" << m.type
                                           << "'); list the cap face ids in inputs.cap_ids");
      if (cap) cap_faces.push_back(f);
    }
    VSPH_CHECK(!cap_faces.empty(), mdl.string() << ": no face is a cap");
  }
  std::vector<Cap> caps;
  for (int f : cap_faces) {
    VSPH_CHECK(tris.count(f), surface.string() << ": inputs.cap_ids: no face " << f << " in its "
                                               << array << " cell array");
    const std::string name = named.count(f) ? named[f].name : "cap_" + std::to_string(f);
    caps.push_back({name, "outlet", submesh(lumen, tris[f]), surface.string()});
    caps.back().mesh.cell_data.clear();
    caps.back().mesh.point_data.clear();
  }
  std::vector<double> area;
  for (const auto& c : caps) area.push_back(surface_area(c.mesh));
  size_t inlet = std::max_element(area.begin(), area.end()) - area.begin();
  if (!inlet_face.empty()) {
    auto it = std::find_if(caps.begin(), caps.end(), [&](auto& c) { return c.name == inlet_face; });
    VSPH_CHECK(it != caps.end(), surface.string()
                                     << ": inputs.inlet_face: no cap named '" << inlet_face << "'");
    inlet = it - caps.begin();
  }
  caps[inlet].kind = "inlet";
  std::vector<int>& tag = lumen.cell_data["opening_id"];
  tag.assign(id.size(), -1);
  for (size_t k = 0; k < caps.size(); ++k)
    for (size_t t = 0; t < id.size(); ++t)
      if (id[t] == cap_faces[k]) tag[t] = static_cast<int>(k);
  log::info() << surface.string() << ": " << caps.size() << " caps from "
              << (cap_ids.empty() ? mdl.filename().string() : "inputs.cap_ids") << ", inlet '"
              << caps[inlet].name << "'";
  return caps;
}

}  // namespace vsph::seg
