// make calibrate: the cell of the calibration grid the rule chooses, under each strain measure.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "table.hpp"
#include "values.hpp"

namespace fibnet {

std::string calibration_verdict(const Table& grid, const Values& recorded, const std::string& grid_name);

}  // namespace fibnet
