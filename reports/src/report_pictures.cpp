// VTK pictures: the valve at peak systole coloured by maximum principal stress, the
// coaptation zone, and the aortic wall coloured by TAWSS, OSI and ECAP (metrics fields.h5).
#include <algorithm>
#include <cmath>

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

// The leaflet mid-surfaces from the particles stage's column layout, or why not.
std::optional<Sheets> surfaces(const ReportBuild& b, std::string& why) {
  const StageFolder* pf = b.main.stage("particles");
  if (!pf || !fs::exists(pf->dir / "particles.h5"))
    return why = "no particles folder with particles.h5 given to the report", std::nullopt;
  auto axis = valve_axis(b);
  if (!axis) return why = "no valve axis recorded", std::nullopt;
  try {
    ParticleSet ps = read_particles_file(pf->dir / "particles.h5");
    if (!ps.has("leaflets")) return why = "particles.h5 has no leaflets body", std::nullopt;
    double spacing = ps.attributes.value("spacing", 0.0);
    if (!(spacing > 0)) return why = "particles.h5 records no spacing", std::nullopt;
    return leaflet_sheets(*b.leaflets, ps.body("leaflets"), *axis, spacing, why);
  } catch (const Error& e) {
    why = std::string("particles.h5 could not be read (") + e.what() + ")";
  }
  return std::nullopt;
}

// Anterior (front) and posterior (back) views, LPS.
std::vector<View> front_back_views() {
  return {{"front (anterior) view", {0, -1, 0}, {0, 0, 1}},
          {"back (posterior) view", {0, 1, 0}, {0, 0, 1}}};
}

}  // namespace

ColourRange robust_range(const std::vector<double>& v, const std::string& unit) {
  ColourRange r;
  r.lo = quantile(v, kColourLow), r.hi = quantile(v, kColourHigh);
  size_t below = 0, above = 0, n = 0;
  double mn = INFINITY, mx = -INFINITY;
  for (double x : v) {
    if (!std::isfinite(x)) continue;
    ++n, below += x<r.lo, above += x> r.hi;
    mn = std::min(mn, x), mx = std::max(mx, x);
  }
  const std::string u = unit == "1" ? "" : " " + unit;
  r.caption = "Colours span percentiles " + format_number(100 * kColourLow) + " to " +
              format_number(100 * kColourHigh) + " of the field, " + format_number(r.lo) + " to " +
              format_number(r.hi) + u +
              "; outliers drawn in the end colours: " + std::to_string(below) + " of " +
              std::to_string(n) + " below (lowest " + format_number(mn) + u + "), " +
              std::to_string(above) + " above (highest " + format_number(mx) + u + ")";
  r.summary = {
      {"lo", r.lo}, {"hi", r.hi},     {"n", n},         {"min", mn},
      {"max", mx},  {"below", below}, {"above", above}, {"percentiles", {kColourLow, kColourHigh}}};
  return r;
}

void render_report_pictures(ReportBuild& b) {
  if (!b.opt.pictures) {
    b.appendix.push_back(
        {"pictures", "not rendered: switched off by report.pictures = false in the case file"});
    return;
  }
  const std::string& scenario = b.main.metrics.scenario;
  auto views = anatomical_views(scenario, valve_axis(b));
  std::vector<PictureSpec> specs;
  std::vector<std::pair<std::string, std::string>> notes;  // {what, why}
  if (b.leaflets) {
    const LeafletState& L = *b.leaflets;
    std::string why_points;
    auto sheets = surfaces(b, why_points);
    std::vector<double> field;  // what the colours show (kPa)
    if (sheets)
      for (const auto& part : sheets->parts)
        field.insert(field.end(), part.value.begin(), part.value.end());
    else
      for (double v : L.sigma1) field.push_back(v / 1e3);
    const ColourRange cr = robust_range(field);
    const std::string what =
        sheets
            ? "Leaflet mid-surfaces (" + std::to_string(sheets->columns) + " particle columns of " +
                  std::to_string(sheets->layers) +
                  " layers) coloured by the column's mean maximum principal stress, "
                  "interpolated over the triangles"
            : "Leaflet particles coloured by maximum principal stress (no surface: " + why_points +
                  ")";
    for (size_t i = 0; i < views.size(); ++i) {
      PictureSpec p;
      p.name = "valve_stress_" + std::to_string(i + 1);
      p.title = "Max principal stress, peak systole (" + views[i].name + ")";
      p.caption = what + ", at t = " + format_number(L.time) + " s (" + views[i].name + "). " +
                  cr.caption + ".";
      p.scalar_title = "sigma1 [kPa]";
      if (sheets) {
        p.sheets = sheets->parts;
        p.max_edge_mm = sheets->max_edge_mm;
      } else {
        p.points_mm = to_mm(L.position);
        p.scalars = field;
      }
      p.range = {cr.lo, cr.hi};
      p.direction = views[i].direction, p.up = views[i].up;
      b.colour_ranges[p.name] = cr.summary;
      specs.push_back(std::move(p));
    }
    if (L.contact.empty()) {
      notes.push_back({"coaptation zone picture", "the solver wrote no contact field"});
    } else {
      PictureSpec p;
      p.name = "coaptation_zone";
      size_t n =
          std::count_if(L.contact.begin(), L.contact.end(), [](int32_t c) { return c != 0; });
      p.title = "Coaptation zone, peak systole (" + views[0].name + ")";
      p.caption = "Red: leaflet " +
                  std::string(sheets ? "mid-surface where a layer of the column" : "particles") +
                  " is in contact at t = " + format_number(L.time) + " s (" + std::to_string(n) +
                  " of " + std::to_string(L.contact.size()) + " particles)" +
                  (n == 0 ? "; no particle is in contact at this step" : "") + ".";
      if (sheets) {
        p.sheets = sheets->parts;
        p.max_edge_mm = sheets->max_edge_mm;
        for (auto& part : p.sheets)
          for (size_t k = 0; k < part.column.size(); ++k) {
            part.value[k] = 0;
            for (size_t l = 0; l < sheets->layers; ++l)
              if (L.contact[part.column[k] * sheets->layers + l] != 0) part.value[k] = 1;
          }
      } else {
        p.points_mm = to_mm(L.position);
        for (int32_t c : L.contact) p.scalars.push_back(c != 0 ? 1.0 : 0.0);
      }
      p.categorical = true;
      p.direction = views[0].direction, p.up = views[0].up;
      specs.push_back(std::move(p));
    }
  } else {
    if (b.ctx.valve) notes.push_back({"valve pictures", b.solver_note});
  }
  if (scenario == "aortic_fsi") {
    std::string why;
    try {
      if (auto jet = jet_picture(b, why)) {
        b.colour_ranges[jet->name] = robust_range(jet->scalars, "m/s").summary;
        specs.push_back(std::move(*jet));
      } else {
        notes.push_back({"flow picture (velocity on the valve's mid-plane)", why});
      }
    } catch (const Error& e) {
      notes.push_back({"flow picture (velocity on the valve's mid-plane)", e.what()});
    }
  }
  if (scenario == "aortic_fsi") {
    std::string why;
    auto wall = wall_fields(b.main, why);
    const auto wall_views = front_back_views();
    fs::path lumen;
    if (const StageFolder* seg = b.main.stage("segmentation"))
      if (fs::exists(seg->dir / "structures" / "lumen.vtp"))
        lumen = seg->dir / "structures" / "lumen.vtp";
    const double spacing_mm = b.ctx.spacing_mm;
    for (const char* key : {"tawss", "osi", "ecap"}) {
      const Field* f = wall ? find_field(*wall, key) : nullptr;
      if (!f || !wall->has("position")) {
        notes.push_back(
            {std::string("aortic wall picture of ") + key,
             wall ? "metrics/fields.h5 wall has no " + std::string(key) + " field" : why});
        continue;
      }
      for (size_t i = 0; i < wall_views.size(); ++i) {
        const auto& views = wall_views;
        PictureSpec p;
        p.name = std::string("wall_") + key + "_" + std::to_string(i + 1);
        std::string upper(key);
        std::transform(upper.begin(), upper.end(), upper.begin(), ::toupper);
        p.title = "Aortic wall " + upper + " (" + views[i].name + ")";
        std::string unit = f->unit.empty() ? "1" : f->unit;
        const ColourRange cr = robust_range(f->real, unit);
        p.caption = p.title + (lumen.empty() ? ", wall particles" : ", on the lumen surface") +
                    ", from metrics/fields.h5 field " + f->name + ". " + cr.caption + ".";
        p.scalar_title = upper + " [" + unit + "]";
        p.points_mm = to_mm(wall->at("position").real);
        p.scalars = f->real;
        p.surface_vtp = lumen;
        p.surface_radius_mm = 2.0 * spacing_mm;
        p.range = {cr.lo, cr.hi};
        b.colour_ranges[p.name] = cr.summary;
        p.direction = views[i].direction, p.up = views[i].up;
        specs.push_back(std::move(p));
      }
    }
  }
  b.pictures = render_pictures(specs, b.opt.renderer, b.opt.work_dir, b.opt.picture_width,
                               b.opt.picture_height, b.opt.render_timeout_s);
  int ok = 0;
  for (const auto& p : b.pictures) {
    if (p.png.empty()) {
      b.appendix.push_back({"picture \u201c" + p.title + "\u201d", "not rendered: " + p.error});
      b.warnings.push_back("picture " + p.name + " not rendered: " + p.error);
      continue;
    }
    ++ok;
    b.out.figures[p.name + ".png"] = p.png;
  }
  for (const auto& n : notes) b.appendix.push_back({n.first, n.second});
  b.out.summary["pictures_rendered"] = ok;
  b.out.summary["pictures_not_rendered"] = b.pictures.size() - ok;
}

std::string picture_figure(const ReportBuild& b, const Picture& p) {
  return "<figure class=\"picture\" data-picture=\"" + html_escape(p.name) +
         "\"><img src=\"data:image/png;base64," + base64(p.png) + "\" alt=\"" +
         html_escape(p.title) + "\" width=\"" + std::to_string(b.opt.picture_width) +
         "\" height=\"" + std::to_string(b.opt.picture_height) + "\"><figcaption>" +
         html_escape(p.caption) + "</figcaption></figure>";
}

// Every rendered picture but the one the findings show; no section when there is none.
std::string pictures_section(ReportBuild& b) {
  std::string figs;
  for (const auto& p : b.pictures)
    if (!p.png.empty() && p.name != b.key_picture) figs += picture_figure(b, p);
  if (figs.empty()) return "";
  return "<h2 id=\"pictures\">Pictures</h2><div class=\"figs\">" + figs + "</div>";
}

}  // namespace vsph::reports
