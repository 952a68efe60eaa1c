// Internal to the recorder: the drawing primitives of a top view (map, objects, robot, legend),
// kept apart from the Recorder's bookkeeping of trajectories, video and window.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "record/recorder.hpp"

namespace pp::record::detail {

// Map frame -> picture: y up in the map is up in the picture.
struct View {
  double min_x = 0, max_y = 0, margin = 0, ppm = 60;
  int top = kTitleHeight;
  cv::Point2d px(Vec2 p) const { return {(p.x - min_x + margin) * ppm, top + (max_y + margin - p.y) * ppm}; }
};

namespace colour {
const cv::Scalar kBackground(255, 255, 255);
const cv::Scalar kGrid(236, 236, 236);
const cv::Scalar kWall(30, 30, 30);
const cv::Scalar kOccupiedCell(120, 120, 120);  // a grid map's occupied cells, under their outline
const cv::Scalar kUnknownCell(222, 222, 222);
const cv::Scalar kCabinet(150, 190, 220);
const cv::Scalar kCabinetRequested(60, 150, 240);
const cv::Scalar kCabinetEdge(40, 70, 110);
const cv::Scalar kVisitSquare(170, 170, 170);
const cv::Scalar kStartFill(250, 232, 205);
const cv::Scalar kStartEdge(200, 150, 80);
const cv::Scalar kDoorClosed(40, 40, 190);
const cv::Scalar kDoorOpen(140, 205, 140);
const cv::Scalar kBox(150, 150, 150);
const cv::Scalar kBoxEdge(60, 60, 60);
const cv::Scalar kActor(0, 190, 225);
const cv::Scalar kPerson(180, 40, 180);
const cv::Scalar kTruth(200, 80, 0);
const cv::Scalar kEstimate(0, 140, 255);
const cv::Scalar kScan(0, 170, 0);
const cv::Scalar kVisitOk(0, 160, 0);
const cv::Scalar kVisitBad(0, 0, 230);
const cv::Scalar kFinish(0, 0, 200);
const cv::Scalar kText(20, 20, 20);
}  // namespace colour

void line(cv::Mat& img, cv::Point2d a, cv::Point2d b, const cv::Scalar& c, int thickness);
void dashed(cv::Mat& img, cv::Point2d a, cv::Point2d b, const cv::Scalar& c, int thickness, double dash_px);
void text(cv::Mat& img, const std::string& s, cv::Point2d at, const cv::Scalar& c, double scale = 0.45);

// The parts that never change during a run: grid, a grid map's cells, start area, visit squares,
// walls, cabinets, finish.
void draw_static(cv::Mat& img, const map::Map& map, const View& v, const Options& options);
void draw_doors(cv::Mat& img, const map::Map& map, const std::vector<bool>& closed, const View& v);
void draw_objects(cv::Mat& img, const Frame& f, const View& v);
void draw_scan(cv::Mat& img, const std::vector<Vec2>& points, const View& v);
void draw_robot(cv::Mat& img, const Pose2& pose, const cv::Scalar& c, bool dashed_outline, const View& v);
void draw_visits(cv::Mat& img, const std::vector<Visit>& visits, const View& v);
// A contact: a ring where the robot's centre was, red when the robot moved into it, orange when
// it was struck.
void draw_contacts(cv::Mat& img, const std::vector<ContactMark>& contacts, const View& v);
// The escape's openings across their entrances, labelled "N candidate", "N dead end" or "N exit".
void draw_openings(cv::Mat& img, const std::vector<OpeningMark>& openings, const View& v);
void draw_legend(cv::Mat& img, int left);
void draw_title(cv::Mat& img, const std::string& first, const std::string& second, const std::string& right);

}  // namespace pp::record::detail
