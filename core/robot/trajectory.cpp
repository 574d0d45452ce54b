#include "robot/trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace nesy::robot {
namespace {

// Two segments whose directions differ by less than this (per joint, directions scaled to a
// largest component of 1) form one straight run and are traversed without stopping. The
// velocity then turns by at most this fraction at the waypoint between them: ~3e-9 rad/s at
// full speed, far below anything a controller resolves, while a planner's interpolated
// states (collinear up to rounding) no longer make the arm stop at each of them.
constexpr double kSameDirection = 1e-9;

// Path coordinate: the largest joint displacement (∞-norm). Unlike the Euclidean norm it
// cannot underflow to 0 for two distinct waypoints, and a direction's largest component is 1.
double path_length(const Joints& from, const Joints& to) {
  double m = 0;
  for (std::size_t j = 0; j < kUrJoints; ++j) m = std::max(m, std::abs(to[j] - from[j]));
  return m;
}

Joints direction(const Joints& from, const Joints& to, double length) {
  Joints u;
  for (std::size_t j = 0; j < kUrJoints; ++j) u[j] = (to[j] - from[j]) / length;
  return u;
}

bool same_direction(const Joints& a, const Joints& b) {
  for (std::size_t j = 0; j < kUrJoints; ++j)
    if (std::abs(a[j] - b[j]) > kSameDirection) return false;
  return true;
}

bool finite(const Joints& q) {
  return std::all_of(q.begin(), q.end(), [](double v) { return std::isfinite(v); });
}

void check_limits(const Joints& limit, const char* what) {
  for (double v : limit)
    if (!std::isfinite(v) || v <= 0)
      throw std::invalid_argument(std::string("time_parameterise: ") + what + " must be positive and finite");
}

void check_scale(double scale, const char* what) {
  if (!(scale > 0 && scale <= 1))  // also rejects NaN
    throw std::invalid_argument(std::string("time_parameterise: ") + what + " must be in (0, 1]");
}

// A straight run of segments: the distinct waypoints first..last, traversed with one
// trapezoidal path-speed profile (peak `peak`, acceleration ±accel) from rest to rest.
struct Profile {
  double length, accel, peak;
  double ramp_time, ramp_length, cruise_time, total_time;

  Profile(double l, double v, double a) : length(l), accel(a) {
    if (l * a >= v * v) {  // reaches v: trapezoid
      peak = v;
      ramp_time = v / a;
      ramp_length = v * v / (2 * a);
      cruise_time = (l - 2 * ramp_length) / v;
    } else {  // too short to reach v: triangle
      ramp_time = std::sqrt(l / a);
      peak = a * ramp_time;
      ramp_length = l / 2;
      cruise_time = 0;
    }
    total_time = 2 * ramp_time + cruise_time;
  }

  // When the path coordinate s ∈ [0, length] is reached; each phase inverted in closed form,
  // the deceleration from the end so that s = length gives total_time exactly.
  double time_at(double s) const {
    if (s <= ramp_length) return std::sqrt(2 * s / accel);
    if (s < length - ramp_length) return ramp_time + (s - ramp_length) / peak;
    return total_time - std::sqrt(2 * std::max(0.0, length - s) / accel);
  }
  // Path speed at time t and the acceleration of the phase that contains path coordinate s_mid.
  double speed_at(double t) const {
    if (t <= ramp_time) return accel * t;
    if (t < ramp_time + cruise_time) return peak;
    return accel * std::max(0.0, total_time - t);
  }
  double accel_at(double s_mid) const {
    if (s_mid < ramp_length) return accel;
    if (s_mid > length - ramp_length) return -accel;
    return 0;
  }
};

}  // namespace

JointDynamicsLimits ur5e_dynamics_limits() noexcept {
  constexpr double kPi = std::numbers::pi;
  return {{kPi, kPi, kPi, kPi, kPi, kPi}, {4, 4, 4, 6, 6, 6}};
}

TrajectoryPoint Trajectory::evaluate(std::size_t i, double t) const {
  const Piece& p = pieces_[i];
  const double tau = t - knots_[i].time;
  // Clamped, so rounding can never leave the segment: the point is a convex combination of
  // its ends, exactly `from` at λ = 0 and exactly `to` at λ = 1.
  const double lambda = std::clamp((p.offset + p.speed * tau + 0.5 * p.accel * tau * tau) / p.length, 0.0, 1.0);
  const double speed = (p.speed + p.accel * tau) / p.length;
  const double accel = p.accel / p.length;
  TrajectoryPoint out;
  out.time = t;
  for (std::size_t j = 0; j < kUrJoints; ++j) {
    const double d = p.to[j] - p.from[j];
    out.position[j] = (1 - lambda) * p.from[j] + lambda * p.to[j];
    out.velocity[j] = speed * d;
    out.acceleration[j] = accel * d;
  }
  return out;
}

TrajectoryPoint Trajectory::sample(double t) const {
  if (knots_.empty()) return {};
  if (!(t > 0)) return knots_.front();  // also NaN
  if (t >= duration()) return knots_.back();
  const auto after =
      std::upper_bound(knots_.begin(), knots_.end(), t, [](double x, const TrajectoryPoint& k) { return x < k.time; });
  const auto i = static_cast<std::size_t>(after - knots_.begin()) - 1;
  if (t == knots_[i].time) return knots_[i];  // a waypoint knot is the waypoint, bit for bit
  return evaluate(i, t);
}

Trajectory time_parameterise(std::span<const Joints> path, const JointDynamicsLimits& limits, double velocity_scale,
                             double acceleration_scale) {
  if (path.empty()) throw std::invalid_argument("time_parameterise: empty path");
  for (const Joints& q : path)
    if (!finite(q)) throw std::invalid_argument("time_parameterise: non-finite joint value in the path");
  check_limits(limits.max_velocity, "velocity limits");
  check_limits(limits.max_acceleration, "acceleration limits");
  check_scale(velocity_scale, "velocity_scale");
  check_scale(acceleration_scale, "acceleration_scale");

  // Distinct waypoints, and which one each input waypoint is.
  std::vector<Joints> points{path.front()};
  std::vector<std::size_t> distinct_of(path.size(), 0);
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (path[i] != points.back()) points.push_back(path[i]);
    distinct_of[i] = points.size() - 1;
  }

  Trajectory out;
  std::vector<double> point_time(points.size(), 0.0);
  const std::size_t segments = points.size() - 1;
  std::vector<double> length(segments);
  std::vector<Joints> dir(segments);
  for (std::size_t k = 0; k < segments; ++k) {
    length[k] = path_length(points[k], points[k + 1]);
    if (!std::isfinite(length[k])) throw std::invalid_argument("time_parameterise: segment too long");
    dir[k] = direction(points[k], points[k + 1], length[k]);
  }

  double run_start_time = 0;
  for (std::size_t first = 0; first < segments;) {
    std::size_t last = first + 1;  // segments [first, last) form one straight run
    while (last < segments && same_direction(dir[last - 1], dir[last])) ++last;

    // The run's path speed and acceleration limits: the tightest joint over its segments
    // (they differ only by rounding), so every joint of every segment stays within its own.
    std::vector<double> seg_start{0};  // path coordinate of each waypoint along the run
    double v = std::numeric_limits<double>::infinity(), a = v;
    for (std::size_t k = first; k < last; ++k) {
      seg_start.push_back(seg_start.back() + length[k]);
      for (std::size_t j = 0; j < kUrJoints; ++j) {
        const double u = std::abs(dir[k][j]);
        if (u == 0) continue;
        v = std::min(v, limits.max_velocity[j] * velocity_scale / u);
        a = std::min(a, limits.max_acceleration[j] * acceleration_scale / u);
      }
    }
    const Profile profile(seg_start.back(), v, a);

    // Knot interval boundaries along the run: the waypoints and the phase changes.
    std::vector<double> cuts = seg_start;
    cuts.push_back(profile.ramp_length);
    cuts.push_back(profile.length - profile.ramp_length);
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());

    std::size_t seg = 0;  // index within the run
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
      const double s0 = cuts[c], s1 = cuts[c + 1];
      if (!(s0 >= 0 && s1 <= profile.length && s0 < s1)) continue;
      while (seg + 1 < last - first && seg_start[seg + 1] <= s0) ++seg;
      // Monotone even where rounding at a phase change would step back by an ulp.
      const double t0 =
          std::max(profile.time_at(s0), out.knots_.empty() ? 0.0 : out.knots_.back().time - run_start_time);
      Trajectory::Piece piece;
      piece.from = points[first + seg];
      piece.to = points[first + seg + 1];
      piece.length = length[first + seg];
      piece.offset = s0 - seg_start[seg];  // exactly 0 at a waypoint
      piece.speed = profile.speed_at(t0);
      piece.accel = profile.accel_at(0.5 * (s0 + s1));
      out.pieces_.push_back(piece);
      out.knots_.push_back({run_start_time + t0, {}, {}, {}});
      out.knots_.back() = out.evaluate(out.pieces_.size() - 1, run_start_time + t0);
    }
    for (std::size_t k = 1; k < seg_start.size(); ++k)
      point_time[first + k] = run_start_time + profile.time_at(seg_start[k]);
    run_start_time += profile.total_time;
    first = last;
  }
  // The end, at rest.
  out.knots_.push_back({run_start_time, points.back(), {}, {}});

  out.waypoint_times_.resize(path.size());
  for (std::size_t i = 0; i < path.size(); ++i) out.waypoint_times_[i] = point_time[distinct_of[i]];
  return out;
}

}  // namespace nesy::robot
