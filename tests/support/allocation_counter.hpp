// For no-allocation tests: linking allocation_counter.cpp into a test binary replaces the global
// operator new/delete with versions that count allocations while g_counting is set. It replaces
// them for the whole binary, so such a test is its own executable.
#pragma once

namespace pp::test {

extern long g_allocations;
extern bool g_counting;

}  // namespace pp::test
