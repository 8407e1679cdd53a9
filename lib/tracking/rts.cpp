#include "tracking/rts.hpp"

#include <Eigen/Cholesky>

namespace radreg {

std::vector<KalmanStep> cv_forward(const std::vector<TimedMeasurement>& track, const CvConfig& cfg) {
  std::vector<KalmanStep> steps;
  steps.reserve(track.size());
  for (const TimedMeasurement& tm : track) {
    KalmanStep s;
    s.time = tm.time;
    if (steps.empty()) {
      cv_initial(tm.m, cfg.init_speed_sigma_mps, cfg.init_vertical_speed_sigma_mps, s.x, s.P);
      s.x_pred = s.x;
      s.P_pred = s.P;
      steps.push_back(s);
      continue;
    }
    const KalmanStep& prev = steps.back();
    const double dt = tm.time - prev.time;
    if (dt < 0.0) continue;
    s.F = cv_transition(dt);
    s.x_pred = s.F * prev.x;
    s.P_pred = s.F * prev.P * s.F.transpose();
    if (dt > 0.0) s.P_pred += cv_process_noise(dt, cfg.q_horizontal, cfg.q_vertical);
    s.P_pred = 0.5 * (s.P_pred + s.P_pred.transpose()).eval();
    s.x = s.x_pred;
    s.P = s.P_pred;
    position_update(s.x, s.P, tm.m);
    steps.push_back(s);
  }
  return steps;
}

void rts_smooth(std::vector<KalmanStep>& steps) {
  if (steps.empty()) return;
  const std::size_t n = steps.size();
  steps[n - 1].x_smooth = steps[n - 1].x;
  steps[n - 1].P_smooth = steps[n - 1].P;
  for (std::size_t k = n - 1; k-- > 0;) {
    KalmanStep& s = steps[k];
    const KalmanStep& next = steps[k + 1];
    // C = P F' P_pred^-1  <=>  P_pred C' = F P  (P_pred symmetric)
    const Eigen::LDLT<Cov6> ldlt(next.P_pred);
    const Cov6 fp = next.F * s.P;
    const Cov6 c = ldlt.solve(fp).transpose();
    s.x_smooth = s.x + c * (next.x_smooth - next.x_pred);
    const Cov6 p = s.P + c * (next.P_smooth - next.P_pred) * c.transpose();
    s.P_smooth = 0.5 * (p + p.transpose());
  }
}

}  // namespace radreg
