#include "scene_objects_plugins/approach_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "scene_objects_plugins/robust_statistics.h"

namespace scene_objects_plugins {

using behavior_core::FieldKind;
using behavior_core::Unit;

namespace {
constexpr double kEdgePercentile = 0.05;  // of the stopped capsule's points, by distance ahead
// Points counted as the top: from 5 mm below the capsule points' median height (the front face's
// points, slid onto the top along their rays, would land short of the edge by their depth below it
// times the ray's slope) to 5 cm above (the top's points lifted toward the camera by noise).
constexpr double kTopBelow = 0.005;
constexpr double kTopAbove = 0.05;

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char text[200];
  std::snprintf(text, sizeof(text), pattern, a, b, c);
  return text;
}

// Where one capsule, stepping forward along x of the mid-feet frame at lateral offset y, first holds
// min_points points: the edge's distance ahead (points slid along their rays onto the top's height).
struct EdgeSearch {
  bool found = false;
  double edge_x = 0.0;
  double top_z = 0.0;   // the table top's height above the feet
  int most_points = 0;  // the largest count along the way, for the reason when nothing is found
};

EdgeSearch searchEdge(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& viewpoint, double y,
                      const ApproachTable& t) {
  // Points that any capsule position can hold: within the radius of the lateral line, in height.
  std::vector<Eigen::Vector3d> band;
  for (const auto& p : points) {
    if (std::abs(p.y() - y) <= t.radius && p.z() >= t.bottom - t.radius && p.z() <= t.top + t.radius &&
        p.x() >= t.start - t.radius && p.x() <= t.range + t.radius)
      band.push_back(p);
  }
  EdgeSearch result;
  auto inside = [&](const Eigen::Vector3d& p, double x) {
    const double dz = p.z() - std::clamp(p.z(), t.bottom, t.top);
    const double dx = p.x() - x, dy = p.y() - y;
    return dx * dx + dy * dy + dz * dz <= t.radius * t.radius;
  };
  for (double x = t.start; x <= t.range + 1e-9; x += t.step) {
    std::vector<const Eigen::Vector3d*> held;
    for (const auto& p : band)
      if (inside(p, x)) held.push_back(&p);
    result.most_points = std::max(result.most_points, static_cast<int>(held.size()));
    if (static_cast<int>(held.size()) < t.minPoints) continue;
    // The top's height: the median of what the capsule holds (mostly the top near the edge).
    std::vector<double> heights;
    for (const auto* p : held) heights.push_back(p->z());
    const double top_z = median(std::move(heights));
    // Every band point up to the capsule's front near that height, slid along its camera ray onto
    // it: stereo noise moves a point along its ray, so this takes most of it out.
    std::vector<double> ahead;
    for (const auto& p : band) {
      if (p.x() > x + t.radius || p.z() < top_z - kTopBelow || p.z() > top_z + kTopAbove) continue;
      const Eigen::Vector3d ray = p - viewpoint;
      const double s = std::abs(ray.z()) > 1e-6 ? (top_z - viewpoint.z()) / ray.z() : 1.0;
      ahead.push_back(s > 0.0 && s < 2.0 ? viewpoint.x() + s * ray.x() : p.x());
    }
    std::sort(ahead.begin(), ahead.end());
    result.found = true;
    result.top_z = top_z;
    result.edge_x = ahead[static_cast<std::size_t>(kEdgePercentile * (ahead.size() - 1))];
    return result;
  }
  return result;
}
}  // namespace

ApproachTable::ApproachTable() {
  fields().declare("leftFoot", &leftFoot).as(FieldKind::FrameName).optional().describe("The left sole's frame.");
  fields().declare("rightFoot", &rightFoot).as(FieldKind::FrameName).optional().describe("The right sole's frame.");
  auto length = [this](const char* name, double* member, double lo, double hi, const char* text) {
    fields().declare(name, member, Unit::Meters).range(lo, hi).optional().describe(text);
  };
  length("lateral", &lateral, 0.05, 1.0, "Each capsule's axis left or right of the mid-feet frame.");
  length("radius", &radius, 0.01, 0.3, "The capsules' radius.");
  length("bottom", &bottom, 0.0, 2.0, "The capsules' lower end above the feet (knee height).");
  length("top", &top, 0.0, 2.5, "The capsules' upper end above the feet (below the chest).");
  length("start", &start, 0.0, 3.0, "Where the search starts ahead of the feet.");
  length("range", &range, 0.1, 5.0, "Where the search ends ahead of the feet.");
  length("step", &step, 0.005, 0.2, "How far the capsules move per step.");
  fields()
      .declare("minPoints", &minPoints)
      .range(1, 1000000)
      .optional()
      .describe("Points a capsule must hold at the edge (300 for an HD720 cloud).");
}

std::string ApproachTable::setup(const SceneView& view, double now) {
  if (top <= bottom) return format("top (%.3f m) must be above bottom (%.3f m)", top, bottom);
  if (range <= start) return format("range (%.3f m) must be beyond start (%.3f m)", range, start);
  return refresh(view, now);
}

std::string ApproachTable::refresh(const SceneView& view, double now) {
  const auto cloud = view.cloud();
  if (!cloud) return "no point cloud yet";
  if (hasFrames() && cloud->stamp == stamp()) return "";  // this cloud's edge is already there
  Eigen::Isometry3d left, right;
  double stamp = 0.0;
  std::string error = view.lookupFrame(leftFoot, now, left, stamp);
  if (!error.empty()) return "leftFoot: " + error;
  error = view.lookupFrame(rightFoot, now, right, stamp);
  if (!error.empty()) return "rightFoot: " + error;
  // Mid-feet: between the soles, yaw halfway between theirs, level.
  const double yaw_left = std::atan2(left.linear()(1, 0), left.linear()(0, 0));
  const double yaw_right = std::atan2(right.linear()(1, 0), right.linear()(0, 0));
  const double yaw = yaw_right + 0.5 * std::remainder(yaw_left - yaw_right, 2.0 * M_PI);
  Eigen::Isometry3d mid_feet = Eigen::Isometry3d::Identity();
  mid_feet.translation() = 0.5 * (left.translation() + right.translation());
  mid_feet.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Isometry3d to_feet = mid_feet.inverse();
  std::vector<Eigen::Vector3d> points;
  points.reserve(cloud->points.size());
  for (const auto& p : cloud->points) points.push_back(to_feet * p.cast<double>());
  const Eigen::Vector3d viewpoint = to_feet * cloud->viewpoint;
  const EdgeSearch l = searchEdge(points, viewpoint, lateral, *this);
  const EdgeSearch r = searchEdge(points, viewpoint, -lateral, *this);
  if (!l.found || !r.found) {
    const EdgeSearch& missing = l.found ? r : l;
    return std::string("no table edge within ") + format("%.2f m ahead: the ", range) + (l.found ? "right" : "left") +
           format(" capsule held %.0f points at most (minPoints %.0f)", missing.most_points, minPoints);
  }
  // x across the edge, away from the robot: the left-to-right edge vector turned by -90 deg.
  const double turn = std::atan2(r.edge_x - l.edge_x, 2.0 * lateral);
  Eigen::Isometry3d approach = Eigen::Isometry3d::Identity();
  approach.translation() = Eigen::Vector3d(0.5 * (l.edge_x + r.edge_x), 0.0, 0.0);
  approach.linear() = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  auto edgePoint = [&](const EdgeSearch& edge, double y) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = approach.linear();
    pose.translation() = Eigen::Vector3d(edge.edge_x, y, edge.top_z);
    return mid_feet * pose;
  };
  setFrames({{"", mid_feet * approach}, {"left_edge", edgePoint(l, lateral)}, {"right_edge", edgePoint(r, -lateral)}},
            cloud->stamp);
  return "";
}

}  // namespace scene_objects_plugins
