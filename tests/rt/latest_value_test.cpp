// LatestValue: the newest value, once, never torn, from one thread to another.
#include "rt/latest_value.hpp"

#include <atomic>
#include <catch2/catch.hpp>
#include <cstdint>
#include <thread>

using namespace pp;

namespace {
struct Wide {
  uint64_t words[32];  // a torn copy would show words from two writes
};
}  // namespace

TEST_CASE("latest value: nothing before the first write, then the newest value once") {
  rt::LatestValue<int> v;
  int out = -1;
  CHECK_FALSE(v.read(out));
  v.write(1);
  v.write(2);
  REQUIRE(v.read(out));
  CHECK(out == 2);
  CHECK_FALSE(v.read(out));  // nothing new
  v.write(3);
  REQUIRE(v.read(out));
  CHECK(out == 3);
}

TEST_CASE("latest value: a reader beside a writer only ever sees whole values, in order") {
  rt::LatestValue<Wide> v;
  constexpr uint64_t kWrites = 200000;
  std::thread writer([&] {
    Wide w{};
    for (uint64_t i = 1; i <= kWrites; ++i) {
      for (uint64_t& word : w.words) word = i;
      v.write(w);
    }
  });
  uint64_t last = 0, reads = 0, torn = 0, backwards = 0;
  Wide got{};
  while (last < kWrites) {
    if (!v.read(got)) continue;
    ++reads;
    for (uint64_t word : got.words) torn += word != got.words[0] ? 1 : 0;
    backwards += got.words[0] <= last ? 1 : 0;
    last = got.words[0];
  }
  writer.join();
  CHECK(reads > 0);
  CHECK(torn == 0);
  CHECK(backwards == 0);
  CHECK(last == kWrites);
}
