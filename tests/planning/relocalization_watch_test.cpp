// When the costmap must forget what it learned: pose jumps and regained convergence, not motion.
#include "planning/relocalization_watch.hpp"

#include <catch2/catch.hpp>

namespace pp::planning {

TEST_CASE("relocalization watch: the first convergence and ordinary motion are not relocalizations") {
  RelocalizationWatch w;
  CHECK_FALSE(w.relocalized({0.0, 0.0, 0.0}, false));
  CHECK_FALSE(w.relocalized({0.0, 0.0, 0.0}, true));
  CHECK_FALSE(w.relocalized({0.1, 0.0, 0.24}, true));  // 0.2 s at full speed and turn rate
  CHECK_FALSE(w.relocalized({0.5, 0.0, 0.24}, true));  // 0.4 m: the limit itself
  CHECK_FALSE(w.relocalized({0.5, 0.0, 0.84 - 1e-9}, true));
}

TEST_CASE("relocalization watch: a jump in position or heading is one") {
  RelocalizationWatch w;
  w.relocalized({1.0, 1.0, 0.0}, true);
  CHECK(w.relocalized({3.0, 1.0, 0.0}, true));  // kidnapped 2 m, the track switched
  CHECK_FALSE(w.relocalized({3.05, 1.0, 0.0}, true));
  CHECK(w.relocalized({3.05, 1.0, 3.0}, true));
  // Across the +-pi seam a small turn is not a jump.
  CHECK_FALSE(w.relocalized({3.05, 1.0, -3.1}, true));
}

TEST_CASE("relocalization watch: convergence regained after a loss is one, wherever it lands") {
  RelocalizationWatch w;
  w.relocalized({1.0, 1.0, 0.0}, true);
  CHECK_FALSE(w.relocalized({1.0, 1.0, 0.0}, false));
  CHECK_FALSE(w.relocalized({9.0, 9.0, 0.0}, false));  // estimates while lost are not compared
  CHECK(w.relocalized({1.0, 1.0, 0.0}, true));
  CHECK_FALSE(w.relocalized({1.0, 1.0, 0.0}, true));
}

}  // namespace pp::planning
