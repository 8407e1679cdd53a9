#include "sync/spline.hpp"

#include <algorithm>
#include <array>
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

namespace {

// Second derivatives m[0..n) of the not-a-knot cubic spline through the knots (t, y), n >= 1.
// Scratch a, b, c, r: n entries each.
void fit_not_a_knot(const double* t, const Eigen::Vector3d* y, Eigen::Vector3d* m, std::size_t n,
                    double* a, double* b, double* c, Eigen::Vector3d* r) {
  for (std::size_t i = 0; i < n; ++i) m[i].setZero();
  if (n <= 2) return;  // single knot (no value) or straight line (second derivatives zero)
  auto h = [&](std::size_t i) { return t[i + 1] - t[i]; };
  auto d = [&](std::size_t i) -> Eigen::Vector3d { return (y[i + 1] - y[i]) / h(i); };

  if (n == 3) {  // not-a-knot on 3 knots = the interpolating parabola: constant curvature
    const Eigen::Vector3d cc = 2.0 * (d(1) - d(0)) / (h(0) + h(1));
    for (std::size_t i = 0; i < 3; ++i) m[i] = cc;
    return;
  }

  // Unknowns M_1..M_{n-2}; continuity of the first derivative at each interior knot:
  //   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1}),
  // with M_0 and M_{n-1} eliminated through the not-a-knot conditions
  //   (M_1 - M_0)/h_0 = (M_2 - M_1)/h_1   and the mirror condition at the right end.
  // The reduced system is tridiagonal and strictly diagonally dominant: Thomas algorithm.
  const std::size_t k = n - 2;
  for (std::size_t j = 0; j < k; ++j) {
    const std::size_t i = j + 1;
    a[j] = h(i - 1);
    b[j] = 2.0 * (h(i - 1) + h(i));
    c[j] = h(i);
    r[j] = 6.0 * (d(i) - d(i - 1));
  }
  const double h0 = h(0), h1 = h(1);
  b[0] += h0 * (h0 + h1) / h1;
  c[0] -= h0 * h0 / h1;
  a[0] = 0.0;
  const double hl = h(n - 2), hp = h(n - 3);  // last and previous interval
  b[k - 1] += hl * (hp + hl) / hp;
  a[k - 1] -= hl * hl / hp;
  c[k - 1] = 0.0;
  for (std::size_t j = 1; j < k; ++j) {
    const double w = a[j] / b[j - 1];
    b[j] -= w * c[j - 1];
    r[j] -= w * r[j - 1];
  }
  r[k - 1] /= b[k - 1];
  for (std::size_t j = k - 1; j-- > 0;) r[j] = (r[j] - c[j] * r[j + 1]) / b[j];
  for (std::size_t j = 0; j < k; ++j) m[j + 1] = r[j];
  m[0] = ((h0 + h1) * r[0] - h0 * r[1]) / h1;
  m[n - 1] = ((hp + hl) * r[k - 1] - hl * r[k - 2]) / hp;
}

// The spline on interval [t[i], t[i+1]] at x.
SplineState evaluate(const double* t, const Eigen::Vector3d* y, const Eigen::Vector3d* m,
                     std::size_t i, double x) {
  const double h = t[i + 1] - t[i];
  const double A = (t[i + 1] - x) / h, B = (x - t[i]) / h;
  SplineState s;
  s.position_m = A * y[i] + B * y[i + 1] +
                 ((A * A * A - A) * m[i] + (B * B * B - B) * m[i + 1]) * (h * h / 6.0);
  s.velocity_mps = (y[i + 1] - y[i]) / h - (3.0 * A * A - 1.0) / 6.0 * h * m[i] +
                   (3.0 * B * B - 1.0) / 6.0 * h * m[i + 1];
  return s;
}

}  // namespace

void TrackSpline::fit_run(const Run& run) {
  const std::size_t n = run.last - run.first + 1;
  std::vector<double> a(n), b(n), c(n);
  std::vector<Eigen::Vector3d> r(n);
  fit_not_a_knot(t_.data() + run.first, y_.data() + run.first, m_.data() + run.first, n, a.data(),
                 b.data(), c.data(), r.data());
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
  return evaluate(t_.data(), y_.data(), m_.data(), i, t);
}

bool TrackSpline::covers(Time t) const { return at(t).has_value(); }

std::optional<SplineState> interpolate(std::span<const TimedPosition> samples, Time t,
                                       const SplineConfig& config) {
  constexpr std::size_t kMax = 32;
  if (samples.size() > kMax) return TrackSpline(samples, config).at(t);
  if (!std::isfinite(t)) return std::nullopt;
  std::array<TimedPosition, kMax> s;
  std::size_t ns = 0;
  for (const auto& p : samples) {
    if (!std::isfinite(p.time) || !p.position_m.allFinite()) continue;
    // Stable insertion sort (the samples are usually sorted already).
    std::size_t j = ns++;
    while (j > 0 && s[j - 1].time > p.time) {
      s[j] = s[j - 1];
      --j;
    }
    s[j] = p;
  }
  // Merge duplicates exactly as TrackSpline does.
  std::array<double, kMax> tt;
  std::array<Eigen::Vector3d, kMax> yy;
  std::size_t n = 0;
  for (std::size_t i = 0; i < ns;) {
    std::size_t j = i + 1;
    while (j < ns && s[j].time - s[i].time <= config.duplicate_tolerance_s) ++j;
    double dt = 0.0;
    Eigen::Vector3d y = Eigen::Vector3d::Zero();
    for (std::size_t k = i; k < j; ++k) {
      dt += s[k].time - s[i].time;
      y += s[k].position_m;
    }
    const double cnt = static_cast<double>(j - i);
    tt[n] = s[i].time + dt / cnt;
    yy[n] = y / cnt;
    ++n;
    i = j;
  }
  // The run (piece between gaps) that covers t, if any.
  for (std::size_t first = 0; first < n;) {
    std::size_t last = first;
    while (last + 1 < n && tt[last + 1] - tt[last] <= config.max_gap_s) ++last;
    if (last > first && tt[first] <= t && t <= tt[last]) {
      const std::size_t len = last - first + 1;
      std::array<Eigen::Vector3d, kMax> m, r;
      std::array<double, kMax> a, b, c;
      fit_not_a_knot(tt.data() + first, yy.data() + first, m.data(), len, a.data(), b.data(),
                     c.data(), r.data());
      const auto it = std::upper_bound(tt.begin() + static_cast<std::ptrdiff_t>(first),
                                       tt.begin() + static_cast<std::ptrdiff_t>(last + 1), t);
      std::size_t i = static_cast<std::size_t>(it - tt.begin());
      i = std::clamp<std::size_t>(i == 0 ? 0 : i - 1, first, last - 1);
      return evaluate(tt.data() + first, yy.data() + first, m.data(), i - first, t);
    }
    first = last + 1;
  }
  return std::nullopt;
}

}  // namespace radreg
