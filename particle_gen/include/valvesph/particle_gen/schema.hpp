// The declared parameters of the case section "particles".
#pragma once
#include <memory>

#include "valvesph/core/config.hpp"

namespace vsph::pgen {

std::shared_ptr<Schema> particles_schema();

}  // namespace vsph::pgen
