// OwnerGate: one request publisher at a time, handed over only after the owner fell silent.
#include "rt/owner_gate.hpp"

#include <catch2/catch.hpp>

using namespace pp;

TEST_CASE("owner gate: the first publisher owns the topic, a second is refused while the owner talks") {
  const rt::Nanos lapse = rt::from_millis(80);
  rt::OwnerGate gate(lapse);
  CHECK(gate.owner() == rt::kAnyOrigin);
  CHECK(gate.admit(7, rt::from_millis(0)));
  CHECK(gate.owner() == 7);
  CHECK_FALSE(gate.admit(9, rt::from_millis(10)));
  CHECK(gate.admit(7, rt::from_millis(20)));
  CHECK_FALSE(gate.admit(9, rt::from_millis(99)));  // 79 ms after the owner's last
  CHECK(gate.refused() == 2);
  CHECK(gate.owner_changes() == 0);
}

TEST_CASE("owner gate: an owner silent for the lapse loses the topic to the next publisher heard") {
  rt::OwnerGate gate(rt::from_millis(80));
  REQUIRE(gate.admit(7, rt::from_millis(0)));
  CHECK(gate.admit(9, rt::from_millis(80)));  // a restarted controller, with a new publisher
  CHECK(gate.owner() == 9);
  CHECK(gate.owner_changes() == 1);
  CHECK_FALSE(gate.admit(7, rt::from_millis(90)));  // the old one is now the stranger
  CHECK(gate.refused() == 1);
}
