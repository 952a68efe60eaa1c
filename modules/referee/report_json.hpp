// The report as JSON (stable key order, numbers rounded to 6 decimals, NaN/inf as null) and as a
// short human-readable summary.
#pragma once

#include <string>

#include "referee/report.hpp"

namespace pp::referee {

// include_wall_time = false writes wall_time_s as null: two runs of the same scenario and seed
// then give identical bytes.
std::string to_json(const Report& report, bool include_wall_time = true);
std::string summary(const Report& report);

}  // namespace pp::referee
