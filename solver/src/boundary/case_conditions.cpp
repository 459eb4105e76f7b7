#include "valvesph/solver/boundary/case_conditions.hpp"

#include <cmath>
#include <memory>

#include "valvesph/core/check.hpp"
#include "valvesph/solver/inflow/waveform.hpp"

namespace vsph::solver::boundary {

std::map<std::string, OpeningCondition> case_conditions(const Config& inlet, const Config& outlets,
                                                        const std::vector<Opening>& openings,
                                                        const std::filesystem::path& csv,
                                                        double cycle, double density,
                                                        double viscosity) {
  const std::string wf = inlet.string("waveform");
  inflow::Waveform wave = inflow::Waveform::constant(inlet.si("peak_velocity"));
  if (wf == "aortic")
    wave = inflow::Waveform::aortic(inlet.si("peak_velocity"), cycle, inlet.si("peak_time"),
                                    inlet.si("systole"));
  else if (wf == "csv") {
    VSPH_CHECK(!inlet.string("csv").empty(), inlet.path() << ".csv: needed for waveform csv");
    wave = inflow::Waveform::csv(csv, cycle);
  }
  std::vector<double> areas;
  std::vector<size_t> outlet_index;
  for (size_t o = 0; o < openings.size(); ++o)
    if (openings[o].kind == "outlet") {
      areas.push_back(openings[o].area);
      outlet_index.push_back(o);
    }
  std::vector<inflow::WindkesselRcr> split;
  if (!areas.empty()) {
    split = inflow::split_by_area(
        areas, outlets.si("total_resistance"), outlets.si("total_compliance"),
        outlets.number("proximal_fraction"), outlets.si("initial_pressure"));
    for (auto& w : split) w.pv = outlets.si("venous_pressure");
  }
  std::map<std::string, OpeningCondition> out;
  for (size_t o = 0; o < openings.size(); ++o) {
    OpeningCondition c;
    if (openings[o].kind == "inlet") {
      c.type = OpeningCondition::Type::Velocity;
      c.velocity = [wave](double t) { return wave(t); };
      c.profile = inlet.string("profile");
      if (c.profile == "womersley") {
        VSPH_CHECK(openings[o].area > 0, "inlet '" << openings[o].name << "': area "
                                                   << openings[o].area
                                                   << " m^2, womersley needs > 0");
        const double radius = std::sqrt(openings[o].area / 3.14159265358979323846);
        try {
          c.womersley = std::make_shared<inflow::WomersleyProfile>(
              wave, cycle, radius, density, viscosity,
              static_cast<int>(inlet.integer("womersley_harmonics")));
        } catch (const Error& e) {
          VSPH_CHECK(false, inlet.path() << ".profile womersley, inlet '" << openings[o].name
                                         << "': " << e.what());
        }
      }
    } else {
      c.type = outlets.string("model") == "windkessel" ? OpeningCondition::Type::Windkessel
                                                       : OpeningCondition::Type::Pressure;
      c.pressure = outlets.si("pressure");
      for (size_t k = 0; k < outlet_index.size(); ++k)
        if (outlet_index[k] == o) c.windkessel = split[k];
    }
    out[openings[o].name] = c;
  }
  const auto per = outlets.sections("per_outlet");
  for (size_t k = 0; k < per.size(); ++k) {
    const Config& p = per[k];
    const std::string name = p.string("name");
    auto it = out.find(name);
    VSPH_CHECK(it != out.end() && it->second.type != OpeningCondition::Type::Velocity,
               p.path() << ".name: '" << name << "' is not an outlet of the particles' openings");
    OpeningCondition& c = it->second;
    if (p.string("model") == "pressure") c.type = OpeningCondition::Type::Pressure;
    if (p.string("model") == "windkessel") c.type = OpeningCondition::Type::Windkessel;
    if (p.has("pressure")) c.pressure = p.si("pressure");
    if (p.si("proximal_resistance") > 0) c.windkessel.Rp = p.si("proximal_resistance");
    if (p.si("distal_resistance") > 0) c.windkessel.Rd = p.si("distal_resistance");
    if (p.si("compliance") > 0) c.windkessel.C = p.si("compliance");
  }
  return out;
}

double initial_outlet_pressure(const std::map<std::string, OpeningCondition>& conditions,
                               const std::vector<Opening>& openings) {
  double sum = 0.0;
  int n = 0;
  for (const Opening& op : openings) {
    if (op.kind != "outlet") continue;
    const OpeningCondition& c = conditions.at(op.name);
    sum += c.type == OpeningCondition::Type::Windkessel ? c.windkessel.pc : c.pressure;
    ++n;
  }
  return n ? sum / n : 0.0;
}

}  // namespace vsph::solver::boundary
