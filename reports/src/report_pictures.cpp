// VTK pictures: the valve at peak systole coloured by maximum principal stress, the
// coaptation zone, and the aortic wall coloured by TAWSS, OSI and ECAP (metrics fields.h5).
#include <algorithm>

#include "report_sections.hpp"
#include "valvesph/core/check.hpp"
#include "valvesph/core/particles.hpp"
#include "valvesph/reports/html.hpp"

namespace vsph::reports {

namespace {

std::optional<std::array<double, 3>> axis_from(const json& attrs) {
  auto it = attrs.find("valve_axis");
  if (it == attrs.end() || !it->is_array() || it->size() != 3) return std::nullopt;
  for (const auto& v : *it)
    if (!v.is_number()) return std::nullopt;
  return std::array<double, 3>{(*it)[0], (*it)[1], (*it)[2]};
}

// The valve axis from the solver step, the particles file or the segmentation landmarks.
std::optional<std::array<double, 3>> valve_axis(const ReportBuild& b) {
  if (b.leaflets)
    if (auto a = axis_from(b.leaflets->attributes)) return a;
  if (const StageFolder* p = b.main.stage("particles"))
    if (fs::exists(p->dir / "particles.h5")) {
      try {
        if (auto a = axis_from(read_particles_file(p->dir / "particles.h5").attributes)) return a;
      } catch (const Error&) {
      }
    }
  if (const StageFolder* s = b.main.stage("segmentation"))
    if (fs::exists(s->dir / "landmarks.json"))
      return read_json_file((s->dir / "landmarks.json").string(), axis_from);
  return std::nullopt;
}

std::vector<double> to_mm(const std::vector<double>& m) {
  std::vector<double> mm(m);
  for (double& v : mm) v *= 1e3;
  return mm;
}

// The wall body and its TAWSS/OSI/ECAP fields from metrics/fields.h5, or why not.
std::optional<Body> wall_fields(const CaseData& c, std::string& why) {
  const StageFolder& m = c.folders.at("metrics");
  fs::path f = m.dir / "fields.h5";
  if (!fs::exists(f)) return why = "the metrics stage wrote no fields.h5", std::nullopt;
  try {
    ParticleSet s = read_particles_file(f);
    if (!s.has("wall")) return why = "metrics/fields.h5 has no wall body", std::nullopt;
    return s.body("wall");
  } catch (const Error& e) {
    why = std::string("metrics/fields.h5 could not be read as a particle set (") + e.what() + ")";
  }
  return std::nullopt;
}

const Field* find_field(const Body& b, const std::string& key) {
  for (const auto& f : b.fields) {
    std::string n = f.name;
    std::transform(n.begin(), n.end(), n.begin(), ::tolower);
    if ((n == key || n.rfind(key + "_", 0) == 0) && f.components == 1 && !f.integer) return &f;
  }
  return nullptr;
}

}  // namespace

std::string pictures_section(ReportBuild& b) {
  std::string s = "<h2 id=\"pictures\">Pictures</h2>";
  if (!b.opt.pictures)
    return s +
           "<p class=\"missing\">Pictures not rendered: switched off by report.pictures = "
           "false in the case file.</p>";
  const std::string& scenario = b.main.metrics.scenario;
  auto views = anatomical_views(scenario, valve_axis(b));
  std::vector<PictureSpec> specs;
  std::vector<std::string> notes;
  if (b.leaflets) {
    const LeafletState& L = *b.leaflets;
    std::vector<double> kpa(L.sigma1);
    for (double& v : kpa) v /= 1e3;
    double lo = quantile(kpa, 0.02), hi = quantile(kpa, 0.98);
    for (size_t i = 0; i < views.size(); ++i) {
      PictureSpec p;
      p.name = "valve_stress_" + std::to_string(i + 1);
      p.title = "Max principal stress, peak systole (" + views[i].name + ")";
      p.caption = p.title + " at t = " + format_number(L.time) +
                  " s; colours span the 2nd to "
                  "98th percentile (" +
                  format_number(lo) + " to " + format_number(hi) + " kPa).";
      p.scalar_title = "sigma1 [kPa]";
      p.points_mm = to_mm(L.position);
      p.scalars = kpa;
      p.range = {lo, hi};
      p.direction = views[i].direction, p.up = views[i].up;
      specs.push_back(std::move(p));
    }
    if (L.contact.empty()) {
      notes.push_back(
          "Coaptation zone not shown: the solver wrote no contact field for the leaflets.");
    } else {
      PictureSpec p;
      p.name = "coaptation_zone";
      size_t n =
          std::count_if(L.contact.begin(), L.contact.end(), [](int32_t c) { return c != 0; });
      p.title = "Coaptation zone, peak systole (" + views[0].name + ")";
      p.caption = "Red: leaflet particles in contact at t = " + format_number(L.time) + " s (" +
                  std::to_string(n) + " of " + std::to_string(L.contact.size()) + ")" +
                  (n == 0 ? "; no particle is in contact at this step" : "") + ".";
      p.points_mm = to_mm(L.position);
      for (int32_t c : L.contact) p.scalars.push_back(c != 0 ? 1.0 : 0.0);
      p.categorical = true;
      p.direction = views[0].direction, p.up = views[0].up;
      specs.push_back(std::move(p));
    }
  } else {
    notes.push_back("Valve pictures not shown: " + b.solver_note + ".");
  }
  if (scenario == "aortic_fsi") {
    std::string why;
    auto wall = wall_fields(b.main, why);
    for (const char* key : {"tawss", "osi", "ecap"}) {
      const Field* f = wall ? find_field(*wall, key) : nullptr;
      if (!f || !wall->has("position")) {
        notes.push_back(
            std::string("Aortic wall coloured by ") + key + " not shown: " +
            (wall ? "metrics/fields.h5 wall has no " + std::string(key) + " field" : why) + ".");
        continue;
      }
      for (size_t i = 0; i < views.size(); ++i) {
        PictureSpec p;
        p.name = std::string("wall_") + key + "_" + std::to_string(i + 1);
        std::string upper(key);
        std::transform(upper.begin(), upper.end(), upper.begin(), ::toupper);
        p.title = "Aortic wall " + upper + " (" + views[i].name + ")";
        p.caption = p.title + ", from metrics/fields.h5 field " + f->name + ".";
        std::string unit = f->unit.empty() ? "1" : f->unit;
        p.scalar_title = upper + " [" + unit + "]";
        p.points_mm = to_mm(wall->at("position").real);
        p.scalars = f->real;
        p.range = {quantile(f->real, 0.02), quantile(f->real, 0.98)};
        p.direction = views[i].direction, p.up = views[i].up;
        specs.push_back(std::move(p));
      }
    }
  }
  auto pics = render_pictures(specs, b.opt.renderer, b.opt.work_dir, b.opt.picture_width,
                              b.opt.picture_height, b.opt.render_timeout_s);
  int ok = 0;
  s += "<div class=\"figs\">";
  for (const auto& p : pics) {
    if (p.png.empty()) {
      s += "<p class=\"missing picture-missing\">Picture &ldquo;" + html_escape(p.title) +
           "&rdquo; not rendered: " + html_escape(p.error) + ".</p>";
      b.warnings.push_back("picture " + p.name + " not rendered: " + p.error);
      continue;
    }
    ++ok;
    b.out.figures[p.name + ".png"] = p.png;
    s += "<figure class=\"picture\"><img src=\"data:image/png;base64," + base64(p.png) +
         "\" alt=\"" + html_escape(p.title) + "\" width=\"" + std::to_string(b.opt.picture_width) +
         "\" height=\"" + std::to_string(b.opt.picture_height) + "\"><figcaption>" +
         html_escape(p.caption) + "</figcaption></figure>";
  }
  s += "</div>";
  for (const auto& n : notes) s += "<p class=\"missing\">" + html_escape(n) + "</p>";
  b.out.summary["pictures_rendered"] = ok;
  b.out.summary["pictures_not_rendered"] = pics.size() - ok;
  return s;
}

}  // namespace vsph::reports
