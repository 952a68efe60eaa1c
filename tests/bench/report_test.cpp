// The JSON document and the plot of a section.
#include "bench/report.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

using namespace pp::bench;

namespace {
Section example() {
  Section s;
  s.name = "example";
  s.title = "example section";
  s.series.push_back(make_series("fast", "fast path", {1, 2, 3, 4, 100}));
  s.series.push_back(make_series("slow", "slow path", {10, 20, 30, 40, 1000}, "us", "cpu time"));
  s.series.push_back(make_series("empty", "nothing measured", {}));
  s.ratios.push_back(ratio("slow_over_fast", "slow / fast", s.series[1], s.series[0]));
  s.notes.push_back("a note");
  s.info["setting"] = 7;
  return s;
}
}  // namespace

TEST_CASE("to_json holds every series' summary, the ratios, notes and info") {
  const nlohmann::json j = to_json(example(), false);
  CHECK(j["title"] == "example section");
  CHECK(j["series"]["fast"]["n"] == 5);
  CHECK(j["series"]["fast"]["p50"] == 3.0);
  CHECK(j["series"]["fast"]["p99"] == 100.0);
  CHECK(j["series"]["fast"]["p99_9"] == 100.0);
  CHECK(j["series"]["fast"]["max"] == 100.0);
  CHECK(j["series"]["fast"]["unit"] == "us");
  CHECK_FALSE(j["series"]["fast"].contains("samples"));
  CHECK(j["series"]["slow"]["note"] == "cpu time");
  CHECK(j["series"]["empty"]["n"] == 0);
  CHECK(j["ratios"]["slow_over_fast"]["p50"] == 10.0);
  CHECK(j["ratios"]["slow_over_fast"]["p99"] == 10.0);
  CHECK(j["notes"][0] == "a note");
  CHECK(j["info"]["setting"] == 7);
  CHECK(to_json(example(), true)["series"]["fast"]["samples"].size() == 5);
}

TEST_CASE("the document names the machine") {
  const nlohmann::json j = to_json(std::vector<Section>{example()}, false);
  CHECK(j["machine"]["nproc"].get<int>() >= 1);
  CHECK_FALSE(j["machine"]["cpu_model"].get<std::string>().empty());
  CHECK(j["machine"]["kernel"].get<std::string>().rfind("Linux ", 0) == 0);
  CHECK(j["machine"]["date"].get<std::string>().size() == 20);  // 2026-12-12T21:53:39Z
  CHECK(j["sections"]["example"]["series"]["slow"]["n"] == 5);
}

TEST_CASE("write_plot draws one panel per measured series into DIR/bench_<name>.png") {
  const std::string dir = std::filesystem::temp_directory_path().string() + "/picopilot_bench_plot_test";
  std::filesystem::remove_all(dir);
  const auto path = write_plot(example(), dir + "/sub");
  REQUIRE(path.ok());
  CHECK(*path == dir + "/sub/bench_example.png");
  const cv::Mat img = cv::imread(*path);
  REQUIRE_FALSE(img.empty());
  CHECK(img.cols == 1000);
  CHECK(img.rows == 46 + 2 * 170);  // the empty series gets no panel
  std::filesystem::remove_all(dir);
}
