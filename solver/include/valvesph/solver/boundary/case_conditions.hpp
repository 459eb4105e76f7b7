// The case's solver.inlet / solver.outlets sections as one condition per opening: every inlet
// gets the waveform and profile; outlets a fixed pressure or an RCR Windkessel, by default
// split over the outlets by area (inflow::split_by_area), overridden per outlet.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "valvesph/core/config.hpp"
#include "valvesph/solver/boundary/open_boundary_model.hpp"

namespace vsph::solver::boundary {

/// `csv` is the resolved path of inlet.csv (waveform csv), repeated every `cycle` s
/// (solver.time.cycle_period); density (kg/m^3) and dynamic
/// viscosity (Pa s) of the fluid set the Womersley numbers of profile womersley.
std::map<std::string, OpeningCondition> case_conditions(const Config& inlet, const Config& outlets,
                                                        const std::vector<Opening>& openings,
                                                        const std::filesystem::path& csv,
                                                        double cycle, double density,
                                                        double viscosity);

/// The mean of the outlets' initial pressures (Pa): the fluid starts at rest at this pressure.
double initial_outlet_pressure(const std::map<std::string, OpeningCondition>& conditions,
                               const std::vector<Opening>& openings);

}  // namespace vsph::solver::boundary
