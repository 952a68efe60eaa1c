// How each thing in a run looks in the top view. Lines are anti-aliased with sub-pixel positions
// (shift 4) so that slow motion still draws a smooth trajectory.
#include "record/drawing.hpp"

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace pp::record::detail {
namespace {

constexpr int kShift = 4;
constexpr double kScale = 1 << kShift;

cv::Point fixed(cv::Point2d p) {
  return {static_cast<int>(std::lround(p.x * kScale)), static_cast<int>(std::lround(p.y * kScale))};
}

std::vector<cv::Point> fixed_polygon(const std::vector<Vec2>& pts, const View& v) {
  std::vector<cv::Point> out;
  for (const Vec2& p : pts) out.push_back(fixed(v.px(p)));
  return out;
}

void fill(cv::Mat& img, const std::vector<Vec2>& pts, const View& v, const cv::Scalar& c) {
  const std::vector<cv::Point> poly = fixed_polygon(pts, v);
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{poly}, c, cv::LINE_AA, kShift);
}

void outline(cv::Mat& img, const std::vector<Vec2>& pts, const View& v, const cv::Scalar& c, int thickness) {
  const std::vector<cv::Point> poly = fixed_polygon(pts, v);
  cv::polylines(img, std::vector<std::vector<cv::Point>>{poly}, true, c, thickness, cv::LINE_AA, kShift);
}

std::vector<Vec2> box_corners(const BoxShape& b) {
  const double hl = b.length / 2, hw = b.width / 2;
  return {transform(b.pose, {hl, hw}), transform(b.pose, {-hl, hw}), transform(b.pose, {-hl, -hw}),
          transform(b.pose, {hl, -hw})};
}

// A grid map's occupied and unknown cells (free cells stay background), so the picture shows what
// the image says and not only the outline the modules use.
void draw_cells(cv::Mat& img, const map::OccupancyGrid& g, const View& v) {
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      const map::CellState s = g.at(r, c);
      if (s == map::CellState::free) continue;
      fill(img, {g.corner(r, c), g.corner(r, c + 1), g.corner(r + 1, c + 1), g.corner(r + 1, c)}, v,
           s == map::CellState::occupied ? colour::kOccupiedCell : colour::kUnknownCell);
    }
}

int wall_thickness(const View& v) { return std::max(1, static_cast<int>(std::lround(0.03 * v.ppm))); }

}  // namespace

void line(cv::Mat& img, cv::Point2d a, cv::Point2d b, const cv::Scalar& c, int thickness) {
  cv::line(img, fixed(a), fixed(b), c, thickness, cv::LINE_AA, kShift);
}

void dashed(cv::Mat& img, cv::Point2d a, cv::Point2d b, const cv::Scalar& c, int thickness, double dash_px) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  if (len <= 0.0) return;
  const int n = std::max(1, static_cast<int>(len / dash_px));
  for (int i = 0; i < n; i += 2) {
    const double t0 = static_cast<double>(i) / n, t1 = std::min(1.0, static_cast<double>(i + 1) / n);
    line(img, a + t0 * (b - a), a + t1 * (b - a), c, thickness);
  }
}

void text(cv::Mat& img, const std::string& s, cv::Point2d at, const cv::Scalar& c, double scale) {
  cv::putText(img, s, cv::Point(static_cast<int>(at.x), static_cast<int>(at.y)), cv::FONT_HERSHEY_SIMPLEX, scale, c, 1,
              cv::LINE_AA);
}

void draw_static(cv::Mat& img, const map::Map& map, const View& v, const Options& options) {
  // A 1 m grid, so distances can be read off the picture.
  const map::Bounds& b = map.bounds;
  for (double x = std::ceil(b.min_x - v.margin); x <= b.max_x + v.margin; x += 1.0) {
    line(img, v.px({x, b.min_y - v.margin}), v.px({x, b.max_y + v.margin}), colour::kGrid, 1);
  }
  for (double y = std::ceil(b.min_y - v.margin); y <= b.max_y + v.margin; y += 1.0) {
    line(img, v.px({b.min_x - v.margin, y}), v.px({b.max_x + v.margin, y}), colour::kGrid, 1);
  }
  if (map.grid) draw_cells(img, *map.grid, v);
  if (map.start_area) {
    fill(img, map::corners(*map.start_area), v, colour::kStartFill);
    outline(img, map::corners(*map.start_area), v, colour::kStartEdge, 1);
  }
  for (const map::Cabinet& c : map.cabinets) {
    const std::vector<Vec2> sq = map::visit_square(c);
    for (std::size_t i = 0; i < sq.size(); ++i) {
      dashed(img, v.px(sq[i]), v.px(sq[(i + 1) % sq.size()]), colour::kVisitSquare, 1, 4.0);
    }
  }
  for (const Segment& w : map.walls) line(img, v.px(w.a), v.px(w.b), colour::kWall, wall_thickness(v));
  for (const map::Cabinet& c : map.cabinets) {
    int order = -1;
    for (std::size_t k = 0; k < options.cabinets.size(); ++k) {
      if (options.cabinets[k] == c.index) {
        order = static_cast<int>(k);
        break;
      }
    }
    const std::vector<Vec2> pts = map::corners(c.shape);
    fill(img, pts, v, order >= 0 ? colour::kCabinetRequested : colour::kCabinet);
    outline(img, pts, v, colour::kCabinetEdge, 1);
    // The front side, thicker, so the facing direction is visible.
    line(img, v.px(c.shape.sides[0].a), v.px(c.shape.sides[0].b), colour::kCabinetEdge, 3);
    const cv::Point2d at = v.px(c.centre);
    const std::string label = std::to_string(c.index);
    text(img, label, at + cv::Point2d(-4.0 * static_cast<double>(label.size()), 5), colour::kText, 0.5);
    if (order >= 0) {
      // The visiting order, outside the cabinet beyond its front.
      const cv::Point2d o = v.px(c.front_mid + (c.front_length * 1.6) * c.outward);
      text(img, "#" + std::to_string(order + 1), o + cv::Point2d(-10, 5), colour::kCabinetRequested, 0.45);
    }
  }
  if (options.finish_line) {
    const Segment& f = *options.finish_line;
    dashed(img, v.px(f.a), v.px(f.b), colour::kFinish, 2, 6.0);
    text(img, "finish", v.px(f.b) + cv::Point2d(4, -4), colour::kFinish, 0.45);
  }
}

void draw_doors(cv::Mat& img, const map::Map& map, const std::vector<bool>& closed, const View& v) {
  for (std::size_t i = 0; i < map.doors.size(); ++i) {
    const std::vector<Vec2> pts = map::corners(map.doors[i]);
    if (i < closed.size() && closed[i]) {
      fill(img, pts, v, colour::kDoorClosed);
    } else {
      // An open door: its outline only, dashed, so the doorway reads as passable.
      for (std::size_t k = 0; k < pts.size(); ++k) {
        dashed(img, v.px(pts[k]), v.px(pts[(k + 1) % pts.size()]), colour::kDoorOpen, 1, 3.0);
      }
    }
  }
}

void draw_objects(cv::Mat& img, const Frame& f, const View& v) {
  for (const BoxShape& b : f.boxes) {
    fill(img, box_corners(b), v, colour::kBox);
    outline(img, box_corners(b), v, colour::kBoxEdge, 1);
  }
  for (const BoxShape& a : f.actors) {
    fill(img, box_corners(a), v, colour::kActor);
    outline(img, box_corners(a), v, colour::kBoxEdge, 1);
  }
  for (const DiscShape& p : f.people) {
    cv::circle(img, fixed(v.px(p.centre)), static_cast<int>(std::lround(p.radius * v.ppm * kScale)), colour::kPerson,
               cv::FILLED, cv::LINE_AA, kShift);
  }
}

void draw_scan(cv::Mat& img, const std::vector<Vec2>& points, const View& v) {
  for (const Vec2& p : points)
    cv::circle(img, fixed(v.px(p)), static_cast<int>(1.5 * kScale), colour::kScan, cv::FILLED, cv::LINE_AA, kShift);
}

void draw_robot(cv::Mat& img, const Pose2& pose, const cv::Scalar& c, bool dashed_outline, const View& v) {
  const BoxShape footprint{pose, 0.2, 0.4};  // the PICO footprint, 0.2 m deep, 0.4 m wide
  const std::vector<Vec2> pts = box_corners(footprint);
  if (dashed_outline) {
    for (std::size_t k = 0; k < pts.size(); ++k) dashed(img, v.px(pts[k]), v.px(pts[(k + 1) % pts.size()]), c, 1, 3.0);
  } else {
    outline(img, pts, v, c, 2);
  }
  line(img, v.px(position(pose)), v.px(transform(pose, {0.3, 0.0})), c, dashed_outline ? 1 : 2);
}

void draw_visits(cv::Mat& img, const std::vector<Visit>& visits, const View& v) {
  for (const Visit& s : visits) {
    const cv::Point2d at = v.px(position(s.pose));
    const cv::Scalar& c = s.ok ? colour::kVisitOk : colour::kVisitBad;
    if (s.ok) {
      cv::circle(img, fixed(at), static_cast<int>(6 * kScale), c, 2, cv::LINE_AA, kShift);
    } else {
      line(img, at + cv::Point2d(-6, -6), at + cv::Point2d(6, 6), c, 2);
      line(img, at + cv::Point2d(-6, 6), at + cv::Point2d(6, -6), c, 2);
    }
    line(img, at, v.px(transform(s.pose, {0.25, 0.0})), c, 1);
    text(img, std::to_string(s.cabinet), at + cv::Point2d(8, -8), c, 0.5);
  }
}

void draw_contacts(cv::Mat& img, const std::vector<ContactMark>& contacts, const View& v) {
  for (const ContactMark& c : contacts) {
    const cv::Scalar colour = c.robot ? cv::Scalar(0, 0, 220) : cv::Scalar(0, 140, 255);  // BGR
    const cv::Point2d at = v.px(position(c.pose));
    cv::circle(img, fixed(at), static_cast<int>(10 * kScale), colour, 3, cv::LINE_AA, kShift);
    text(img, c.robot ? "contact" : "struck", at + cv::Point2d(12, 12), colour, 0.45);
  }
}

void draw_openings(cv::Mat& img, const std::vector<OpeningMark>& openings, const View& v) {
  for (const OpeningMark& o : openings) {
    cv::Scalar colour(0, 160, 230);  // BGR: candidate, orange
    const char* what = "candidate";
    if (o.kind == OpeningMark::Kind::dead_end) {
      colour = cv::Scalar(40, 40, 210);
      what = "dead end";
    } else if (o.kind == OpeningMark::Kind::exit) {
      colour = cv::Scalar(40, 160, 40);
      what = "exit";
    }
    const cv::Point2d a = v.px(o.entrance.a), b = v.px(o.entrance.b);
    line(img, a, b, colour, 4);
    if (o.kind == OpeningMark::Kind::dead_end) {  // crossed out
      const cv::Point2d m = 0.5 * (a + b), d(6, 6);
      line(img, m - d, m + d, colour, 2);
      line(img, m + cv::Point2d(6, -6), m - cv::Point2d(6, -6), colour, 2);
    }
    text(img, std::to_string(o.index) + " " + what, 0.5 * (a + b) + cv::Point2d(8, -8), colour, 0.42);
  }
}

void draw_legend(cv::Mat& img, int left) {
  cv::rectangle(img, cv::Rect(left, kTitleHeight, img.cols - left, img.rows - kTitleHeight), cv::Scalar(248, 248, 248),
                cv::FILLED);
  cv::line(img, cv::Point(left, kTitleHeight), cv::Point(left, img.rows), cv::Scalar(200, 200, 200), 1);
  int y = kTitleHeight + 22;
  const int x = left + 12;
  auto entry = [&](const std::string& label) {
    text(img, label, cv::Point2d(x + 34, y + 4), colour::kText, 0.42);
    y += 19;
  };
  auto sample_line = [&](const cv::Scalar& c, int thickness, bool is_dashed) {
    if (is_dashed) {
      dashed(img, cv::Point2d(x, y), cv::Point2d(x + 24, y), c, thickness, 4.0);
    } else {
      line(img, cv::Point2d(x, y), cv::Point2d(x + 24, y), c, thickness);
    }
  };
  auto sample_box = [&](const cv::Scalar& c) { cv::rectangle(img, cv::Rect(x + 4, y - 6, 16, 12), c, cv::FILLED); };
  sample_line(colour::kWall, 2, false), entry("wall");
  sample_box(colour::kCabinet), entry("cabinet");
  sample_box(colour::kCabinetRequested), entry("cabinet to visit, #");
  sample_line(colour::kVisitSquare, 1, true), entry("visit square");
  sample_box(colour::kStartFill), entry("start area");
  sample_box(colour::kDoorClosed), entry("door closed");
  sample_line(colour::kDoorOpen, 1, true), entry("door open");
  sample_box(colour::kBox), entry("box");
  sample_box(colour::kActor), entry("moving object");
  cv::circle(img, cv::Point(x + 12, y), 6, colour::kPerson, cv::FILLED, cv::LINE_AA), entry("person");
  sample_line(colour::kTruth, 2, false), entry("true path, robot");
  sample_line(colour::kEstimate, 1, false), entry("estimated path");
  cv::circle(img, cv::Point(x + 6, y), 2, colour::kScan, cv::FILLED),
      cv::circle(img, cv::Point(x + 18, y), 2, colour::kScan, cv::FILLED), entry("last scan");
  cv::circle(img, cv::Point(x + 12, y), 6, colour::kVisitOk, 2, cv::LINE_AA), entry("visit ok");
  line(img, cv::Point2d(x + 6, y - 6), cv::Point2d(x + 18, y + 6), colour::kVisitBad, 2),
      line(img, cv::Point2d(x + 6, y + 6), cv::Point2d(x + 18, y - 6), colour::kVisitBad, 2), entry("visit failed");
  sample_line(colour::kFinish, 2, true), entry("finish line");
  text(img, "grid: 1 m", cv::Point2d(x, y + 4), cv::Scalar(120, 120, 120), 0.4);
}

void draw_title(cv::Mat& img, const std::string& first, const std::string& second, const std::string& right) {
  cv::rectangle(img, cv::Rect(0, 0, img.cols, kTitleHeight), cv::Scalar(245, 245, 245), cv::FILLED);
  cv::line(img, cv::Point(0, kTitleHeight - 1), cv::Point(img.cols, kTitleHeight - 1), cv::Scalar(200, 200, 200), 1);
  text(img, first, cv::Point2d(8, 18), colour::kText, 0.5);
  text(img, second, cv::Point2d(8, 37), colour::kText, 0.5);
  if (!right.empty()) {
    int baseline = 0;
    const cv::Size s = cv::getTextSize(right, cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, &baseline);
    text(img, right, cv::Point2d(img.cols - s.width - 8, 18), colour::kText, 0.5);
  }
}

}  // namespace pp::record::detail
