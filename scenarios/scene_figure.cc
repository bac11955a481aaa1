#include "scenarios/scene_figure.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "perception/heightmap.h"
#include "scenarios/gnuplot.h"

namespace ingress::scenarios {
namespace {

constexpr const char* kTruthColour = "#1f5fd0";
constexpr const char* kEstimateColour = "#ff6a00";
constexpr const char* kInlierColour = "#2ca02c";
constexpr const char* kOutlierColour = "#d62728";
constexpr int kCircleSegments = 72;
constexpr double kMargin = 0.5;     // m drawn around the true footprint
constexpr double kScaleBar = 0.5;   // m
constexpr int kWidthPixels = 1100;  // the picture; its height follows the vehicle's aspect

// Polylines on the ground plane as a gnuplot data block, one blank line between polylines.
class Polylines {
 public:
  void Add(std::vector<Eigen::Vector3d> line) { lines_.push_back(std::move(line)); }

  void Box(const Eigen::Isometry3d& truth_from, double x0, double x1, double y0, double y1) {
    Add({truth_from * Eigen::Vector3d(x0, y0, 0), truth_from * Eigen::Vector3d(x1, y0, 0),
         truth_from * Eigen::Vector3d(x1, y1, 0), truth_from * Eigen::Vector3d(x0, y1, 0),
         truth_from * Eigen::Vector3d(x0, y0, 0)});
  }

  // A circle in 3-D (truth frame), drawn as its footprint ellipse.
  void Circle(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal, double radius) {
    const Eigen::Vector3d u = normal.unitOrthogonal();
    const Eigen::Vector3d v = normal.normalized().cross(u);
    std::vector<Eigen::Vector3d> line;
    for (int k = 0; k <= kCircleSegments; ++k) {
      const double a = 2 * std::numbers::pi * k / kCircleSegments;
      line.push_back(centre + radius * (std::cos(a) * u + std::sin(a) * v));
    }
    Add(std::move(line));
  }

  std::string Block(const std::string& name) const {
    std::ostringstream out;
    out.precision(6);
    out << '$' << name << " << EOD\n";
    for (const auto& line : lines_) {
      for (const Eigen::Vector3d& p : line) out << p.x() << ' ' << p.y() << '\n';
      out << '\n';
    }
    if (lines_.empty()) out << "NaN NaN\n";  // gnuplot refuses an empty block
    out << "EOD\n";
    return out.str();
  }

 private:
  std::vector<std::vector<Eigen::Vector3d>> lines_;
};

std::string PointBlock(const std::string& name, const std::vector<Eigen::Vector3d>& points,
                       bool with_z) {
  std::ostringstream out;
  out.precision(6);
  out << '$' << name << " << EOD\n";
  for (const Eigen::Vector3d& p : points) {
    out << p.x() << ' ' << p.y();
    if (with_z) out << ' ' << p.z();
    out << '\n';
  }
  if (points.empty()) out << (with_z ? "NaN NaN NaN\n" : "NaN NaN\n");
  out << "EOD\n";
  return out.str();
}

// The highest point per cell, in the truth frame, over the drawn region.
struct Region {
  double x_min, x_max, y_min, y_max;
};

std::vector<Eigen::Vector3d> Cells(const SceneFigure& f, const Region& region) {
  const int cols = static_cast<int>(std::ceil((region.x_max - region.x_min) / f.cell));
  const int rows = static_cast<int>(std::ceil((region.y_max - region.y_min) / f.cell));
  perception::Heightmap map({region.x_min, region.y_min}, f.cell, cols, rows);
  for (const auto& p : *f.points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    const Eigen::Vector3d q = f.truth_from_points * p.getVector3fMap().cast<double>();
    map.Insert(q.x(), q.y(), static_cast<float>(q.z()));
  }
  std::vector<Eigen::Vector3d> cells;
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < cols; ++col) {
      if (!map.has_data(col, row)) continue;
      const Eigen::Vector2d c = map.CellCenter(col, row);
      cells.emplace_back(c.x(), c.y(), map.at(col, row));
    }
  }
  return cells;
}

std::string Metres(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", v);
  return text;
}

// "floor 0.301 / 0.300": estimate / truth, "-" for an estimate not found.
std::string HeightPair(const char* what, bool found, double estimate, double truth) {
  return std::string(what) + " " + (found ? Metres(estimate) : "-") + " / " + Metres(truth);
}

}  // namespace

std::string SceneFigureFile(const std::string& source, const std::string& sensor) {
  return sensor == "walkaround" ? "model.png" : source + "_" + sensor + ".png";
}

Status WriteSceneFigure(const SceneFigure& f, const models::VehicleTruth& truth,
                        const std::string& path) {
  using perception::PartStatus;
  const auto& fp = truth.footprint;
  const Region region{fp.x - fp.length / 2 - kMargin, fp.x + fp.length / 2 + kMargin,
                      fp.y - fp.width / 2 - kMargin, fp.y + fp.width / 2 + kMargin};
  const std::vector<Eigen::Vector3d> cells =
      f.points ? Cells(f, region) : std::vector<Eigen::Vector3d>{};

  // The truth.
  Polylines t;
  const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
  t.Box(identity, fp.x - fp.length / 2, fp.x + fp.length / 2, fp.y - fp.width / 2,
        fp.y + fp.width / 2);
  const auto& tf = truth.floor;
  t.Box(identity, tf.x_min, tf.x_max, tf.y_min, tf.y_max);
  t.Add({{truth.seat.front_x, tf.y_min, 0}, {truth.seat.front_x, tf.y_max, 0}});
  t.Add({{truth.dashboard.rear_x, truth.dashboard.y_min, 0},
         {truth.dashboard.rear_x, truth.dashboard.y_max, 0}});
  const auto& tw = truth.steering_wheel;
  t.Circle(tw.centre, tw.normal, tw.radius);
  for (const models::AxisBox& b : truth.pedals) {
    t.Box(identity, b.min.x(), b.max.x(), b.min.y(), b.max.y());
  }

  // The estimates.
  Polylines e;
  e.Box(f.truth_from_rectangle, -f.rectangle_length / 2, f.rectangle_length / 2,
        -f.rectangle_width / 2, f.rectangle_width / 2);
  std::vector<Eigen::Vector3d> inliers, outliers;
  std::vector<std::string> heights;
  std::string front;
  const perception::VehicleParts* p = f.parts;
  if (p) {
    const Eigen::Isometry3d& to_truth = f.truth_from_parts;
    const perception::FloorEstimate& floor = p->floor;
    const bool floor_found = floor.status == PartStatus::kFound;
    const perception::PartRectangle& r = floor.rectangle;
    if (floor_found) e.Box(to_truth, r.x_min, r.x_max, r.y_min, r.y_max);
    // The floor's cells inside its rectangle: on the plane (inliers) or standing above it.
    for (int row = 0; row < floor.grid_rows && floor_found; ++row) {
      for (int col = 0; col < floor.grid_cols; ++col) {
        const auto cell = floor.cells[static_cast<std::size_t>(row) * floor.grid_cols + col];
        if (cell != perception::FloorCell::kFloor && cell != perception::FloorCell::kObstacle) {
          continue;
        }
        const Eigen::Vector2d c =
            floor.grid_origin + floor.grid_cell * Eigen::Vector2d(col + 0.5, row + 0.5);
        if (c.x() < r.x_min || c.x() > r.x_max || c.y() < r.y_min || c.y() > r.y_max) continue;
        const Eigen::Vector3d q = to_truth * Eigen::Vector3d(c.x(), c.y(), 0);
        (cell == perception::FloorCell::kFloor ? inliers : outliers).push_back(q);
      }
    }
    heights.push_back(HeightPair("floor", floor_found, floor.height, tf.height));
    const bool seat = p->seat.status == PartStatus::kFound;
    if (seat)
      e.Add({to_truth * Eigen::Vector3d(p->seat.front_x, r.y_min, 0),
             to_truth * Eigen::Vector3d(p->seat.front_x, r.y_max, 0)});
    heights.push_back(HeightPair("seat", seat, p->seat.height, truth.seat.height));
    const perception::DashboardEstimate& d = p->dashboard;
    const bool dash = d.status == PartStatus::kFound;
    if (dash)
      e.Add({to_truth * Eigen::Vector3d(d.rear_x, d.y_min, 0),
             to_truth * Eigen::Vector3d(d.rear_x, d.y_max, 0)});
    heights.push_back(HeightPair("dashboard top", dash, d.top_z, truth.dashboard.top_z));
    const perception::SteeringWheelEstimate& w = p->wheel;
    const bool wheel = w.status == PartStatus::kFound;
    if (wheel) e.Circle(to_truth * w.centre, to_truth.linear() * w.normal, w.radius);
    heights.push_back(
        HeightPair("wheel centre z", wheel, (to_truth * w.centre).z(), tw.centre.z()));
    for (const perception::PartBox& b : p->pedals.pedals) {
      e.Box(to_truth, b.min.x(), b.max.x(), b.min.y(), b.max.y());
    }
    front = "front/back: " + std::string(perception::FrontStatusName(p->front_status)) +
            " (vote margin " + std::to_string(std::abs(p->front_votes)) + " of " +
            std::to_string(p->front_votes_cast) + " cast)";
  }

  const double span_x = region.x_max - region.x_min, span_y = region.y_max - region.y_min;
  const int height_pixels = static_cast<int>(kWidthPixels * 0.75 * span_y / span_x) + 260;
  std::string text;
  for (const std::string& h : heights) text += (text.empty() ? "" : ", ") + h;
  // Lines of gnuplot's double-quoted string: the caller's title, the heights, front/back.
  std::string title = Quoted(f.title);
  if (!text.empty()) title += "\\n" + Quoted("heights, estimate / truth in m: " + text);
  if (!front.empty()) title += "\\n" + Quoted(front);
  std::ostringstream s;
  s << PointBlock("cells", cells, true) << PointBlock("inliers", inliers, false)
    << PointBlock("outliers", outliers, false) << t.Block("truth") << e.Block("estimate");
  s << "set terminal pngcairo noenhanced size " << kWidthPixels << "," << height_pixels
    << " font \"sans,11\"\n"
    << "set title \"" << title << "\"\n"
    << "set size ratio -1\nset xrange [" << region.x_min << ":" << region.x_max << "]\n"
    << "set yrange [" << region.y_min << ":" << region.y_max << "]\n"
    << "set xlabel \"x (m, vehicle frame, front to the right)\"\nset ylabel \"y (m, left up)\"\n"
    << "set cblabel \"height above the ground (m); white: no data\"\n"
    << "set cbrange [0:" << f.max_height << "]\n"
    << "set palette defined (0 '#202020', 1 '#d8d8d8')\n"
    << "set key outside below horizontal box opaque\n"
    << "set grid front lc rgb '#888888' lw 0.5 dt 3\n"
    << "set bmargin 8\n";
  // The scale bar, bottom left inside the plot.
  const double bar_x = region.x_min + 0.1, bar_y = region.y_min + 0.1;
  s << "set arrow 1 from " << bar_x << "," << bar_y << " to " << bar_x + kScaleBar << "," << bar_y
    << " nohead front lw 4 lc rgb 'black'\n"
    << "set label 1 \"" << kScaleBar << " m\" at " << bar_x + kScaleBar / 2 << "," << bar_y + 0.06
    << " center front\n";
  s << "plot $cells using 1:2:(" << f.cell / 2 << "):(" << f.cell / 2
    << "):3 with boxxyerror fs solid 1.0 noborder lc palette notitle, \\\n"
    << "  $inliers using 1:2 with points pt 7 ps 0.2 lc rgb '" << kInlierColour
    << "' title \"floor cells on its plane\", \\\n"
    << "  $outliers using 1:2 with points pt 7 ps 0.3 lc rgb '" << kOutlierColour
    << "' title \"floor cells above it (impingements)\", \\\n"
    << "  $truth using 1:2 with lines lw 2 dt 2 lc rgb '" << kTruthColour
    << "' title \"truth: footprint, floor, seat front, dashboard face, wheel, pedals\", \\\n"
    << "  $estimate using 1:2 with lines lw 2 lc rgb '" << kEstimateColour
    << "' title \"estimate: vehicle rectangle, floor, seat front, dashboard face, wheel, "
       "pedals\"\n";
  return PlotToFile(s.str(), path);
}

}  // namespace ingress::scenarios
