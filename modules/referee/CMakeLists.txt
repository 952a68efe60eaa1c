# referee: judges a run from ground truth and writes the report (JSON + summary).
# Uses map.hpp and scenario.hpp as data contracts only (no link dependency on their loaders).
add_library(picopilot_referee STATIC referee.cpp report_json.cpp)
target_link_libraries(picopilot_referee PUBLIC picopilot_core PRIVATE nlohmann_json::nlohmann_json)
