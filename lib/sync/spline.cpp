#include "sync/spline.hpp"

#include <algorithm>
#include <cmath>

namespace radreg {

TrackSpline::TrackSpline(std::span<const TimedPosition> samples, const SplineConfig& config) {
  std::vector<TimedPosition> s;
  s.reserve(samples.size());
  for (const auto& p : samples) {
    if (std::isfinite(p.time) && p.position_m.allFinite()) s.push_back(p);
  }
  std::stable_sort(s.begin(), s.end(),
                   [](const TimedPosition& a, const TimedPosition& b) { return a.time < b.time; });

  // Merge duplicates: a group starts at a sample and takes every following sample within the
  // tolerance of that first one; the knot is the group's mean time and mean position.
  t_.reserve(s.size());
  y_.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    std::size_t j = i + 1;
    while (j < s.size() && s[j].time - s[i].time <= config.duplicate_tolerance_s) ++j;
    double t = 0.0;
    Eigen::Vector3d y = Eigen::Vector3d::Zero();
    for (std::size_t k = i; k < j; ++k) {
      t += s[k].time - s[i].time;
      y += s[k].position_m;
    }
    const double n = static_cast<double>(j - i);
    t_.push_back(s[i].time + t / n);
    y_.push_back(y / n);
    i = j;
  }

  m_.assign(t_.size(), Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < t_.size();) {
    std::size_t j = i;
    while (j + 1 < t_.size() && t_[j + 1] - t_[j] <= config.max_gap_s) ++j;
    runs_.push_back({i, j});
    fit_run(runs_.back());
    i = j + 1;
  }
}

void TrackSpline::fit_run(const Run& run) {
  const std::size_t n = run.last - run.first + 1;
  if (n <= 2) return;  // single knot (no value) or straight line (second derivatives zero)
  const std::size_t o = run.first;
  auto h = [&](std::size_t i) { return t_[o + i + 1] - t_[o + i]; };
  auto d = [&](std::size_t i) -> Eigen::Vector3d { return (y_[o + i + 1] - y_[o + i]) / h(i); };

  if (n == 3) {  // not-a-knot on 3 knots = the interpolating parabola: constant curvature
    const Eigen::Vector3d c = 2.0 * (d(1) - d(0)) / (h(0) + h(1));
    for (std::size_t i = 0; i < 3; ++i) m_[o + i] = c;
    return;
  }

  // Unknowns M_1..M_{n-2}; continuity of the first derivative at each interior knot:
  //   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1}),
  // with M_0 and M_{n-1} eliminated through the not-a-knot conditions
  //   (M_1 - M_0)/h_0 = (M_2 - M_1)/h_1   and the mirror condition at the right end.
  // The reduced system is tridiagonal and strictly diagonally dominant: Thomas algorithm.
  const std::size_t m = n - 2;
  std::vector<double> a(m, 0.0), b(m, 0.0), c(m, 0.0);
  std::vector<Eigen::Vector3d> r(m);
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t i = k + 1;
    a[k] = h(i - 1);
    b[k] = 2.0 * (h(i - 1) + h(i));
    c[k] = h(i);
    r[k] = 6.0 * (d(i) - d(i - 1));
  }
  {
    const double h0 = h(0), h1 = h(1);
    b[0] += h0 * (h0 + h1) / h1;
    c[0] -= h0 * h0 / h1;
    a[0] = 0.0;
  }
  {
    const double hl = h(n - 2), hp = h(n - 3);  // last and previous interval
    b[m - 1] += hl * (hp + hl) / hp;
    a[m - 1] -= hl * hl / hp;
    c[m - 1] = 0.0;
  }
  for (std::size_t k = 1; k < m; ++k) {
    const double w = a[k] / b[k - 1];
    b[k] -= w * c[k - 1];
    r[k] -= w * r[k - 1];
  }
  std::vector<Eigen::Vector3d> x(m);
  x[m - 1] = r[m - 1] / b[m - 1];
  for (std::size_t k = m - 1; k-- > 0;) x[k] = (r[k] - c[k] * x[k + 1]) / b[k];
  for (std::size_t k = 0; k < m; ++k) m_[o + k + 1] = x[k];
  {
    const double h0 = h(0), h1 = h(1);
    m_[o] = ((h0 + h1) * x[0] - h0 * x[1]) / h1;
  }
  {
    const double hl = h(n - 2), hp = h(n - 3);
    m_[o + n - 1] = ((hp + hl) * x[m - 1] - hl * x[m - 2]) / hp;
  }
}

std::optional<SplineState> TrackSpline::at(Time t) const {
  if (t_.empty() || !(t >= t_.front()) || !(t <= t_.back())) return std::nullopt;
  // Interval [t_i, t_{i+1}] containing t (t equal to the last knot uses the last interval).
  auto it = std::upper_bound(t_.begin(), t_.end(), t);
  std::size_t i = static_cast<std::size_t>(it - t_.begin());
  i = i == 0 ? 0 : i - 1;
  if (i + 1 >= t_.size()) {
    if (t_.size() < 2) return std::nullopt;
    i = t_.size() - 2;
  }
  // Find the run of knot i; the interval must lie inside that run.
  auto rit = std::upper_bound(runs_.begin(), runs_.end(), i,
                              [](std::size_t v, const Run& r) { return v < r.first; });
  const Run& run = *(rit - 1);
  if (i + 1 > run.last) {
    // t sits on the last knot of a run (t == t_i exactly) or in the gap after it.
    if (t == t_[i] && run.last > run.first) {
      i -= 1;  // evaluate at the end of the run's last interval
    } else {
      return std::nullopt;
    }
  }
  const double h = t_[i + 1] - t_[i];
  const double A = (t_[i + 1] - t) / h, B = (t - t_[i]) / h;
  SplineState s;
  s.position_m = A * y_[i] + B * y_[i + 1] +
                 ((A * A * A - A) * m_[i] + (B * B * B - B) * m_[i + 1]) * (h * h / 6.0);
  s.velocity_mps = (y_[i + 1] - y_[i]) / h - (3.0 * A * A - 1.0) / 6.0 * h * m_[i] +
                   (3.0 * B * B - 1.0) / 6.0 * h * m_[i + 1];
  return s;
}

bool TrackSpline::covers(Time t) const { return at(t).has_value(); }

}  // namespace radreg
