#include "tracking/filter.hpp"

namespace radreg {

namespace {
bool same_models(const std::vector<MotionModel>& a, const std::vector<MotionModel>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].turn_rate_dps != b[i].turn_rate_dps || a[i].q_horizontal != b[i].q_horizontal ||
        a[i].q_vertical != b[i].q_vertical)
      return false;
  return true;
}
}  // namespace

bool FilterSettings::operator==(const FilterSettings& o) const {
  const auto cv_eq = [](const CvConfig& a, const CvConfig& b) {
    return a.q_horizontal == b.q_horizontal && a.q_vertical == b.q_vertical &&
           a.init_speed_sigma_mps == b.init_speed_sigma_mps &&
           a.init_vertical_speed_sigma_mps == b.init_vertical_speed_sigma_mps;
  };
  const auto ema_eq = [](const EmaImmConfig& a, const EmaImmConfig& b) {
    return a.turn_rate_grid_dps == b.turn_rate_grid_dps && a.half_width == b.half_width &&
           a.initial_centre_dps == b.initial_centre_dps && a.expected_model == b.expected_model &&
           a.q_cv_horizontal == b.q_cv_horizontal && a.q_turn_horizontal == b.q_turn_horizontal &&
           a.q_vertical == b.q_vertical && a.p_stay == b.p_stay && a.init_speed_sigma_mps == b.init_speed_sigma_mps &&
           a.init_vertical_speed_sigma_mps == b.init_vertical_speed_sigma_mps;
  };
  const auto imm_eq = [](const ImmConfig& a, const ImmConfig& b) {
    return same_models(a.models, b.models) && a.p_stay == b.p_stay && a.transition.rows() == b.transition.rows() &&
           a.transition.cols() == b.transition.cols() && (a.transition.size() == 0 || a.transition == b.transition) &&
           a.initial_probabilities == b.initial_probabilities && a.init_speed_sigma_mps == b.init_speed_sigma_mps &&
           a.init_vertical_speed_sigma_mps == b.init_vertical_speed_sigma_mps;
  };
  return model == o.model && cv_eq(cv, o.cv) && ema_eq(ema, o.ema) && imm_eq(imm, o.imm) &&
         alpha_beta.alpha == o.alpha_beta.alpha && alpha_beta.beta == o.alpha_beta.beta;
}

TrackFilter::TrackFilter(const FilterSettings& s) : f_(PassThroughFilter{}) {
  switch (s.model) {
    case FilterModel::kEmaImm: f_.emplace<EmaImmFilter>(s.ema); break;
    case FilterModel::kImm: f_.emplace<ImmFilter>(s.imm); break;
    case FilterModel::kCv: f_.emplace<CvFilter>(s.cv); break;
    case FilterModel::kAlphaBeta: f_.emplace<AlphaBetaFilter>(s.alpha_beta); break;
    case FilterModel::kNone: break;
  }
}

bool TrackFilter::initialized() const {
  return std::visit([](const auto& f) { return f.initialized(); }, f_);
}
Time TrackFilter::time() const {
  return std::visit([](const auto& f) { return f.time(); }, f_);
}
void TrackFilter::init(const Measurement& m) {
  std::visit([&](auto& f) { f.init(m); }, f_);
}
bool TrackFilter::update(const Measurement& m) {
  return std::visit([&](auto& f) { return f.update(m) != kRejected; }, f_);
}
Vec3 TrackFilter::position() const {
  return std::visit([](const auto& f) { return Vec3(f.position()); }, f_);
}
Vec3 TrackFilter::velocity() const {
  return std::visit([](const auto& f) { return Vec3(f.velocity()); }, f_);
}
Cov6 TrackFilter::covariance() const {
  return std::visit(
      [](const auto& f) -> Cov6 {
        if constexpr (std::is_same_v<std::decay_t<decltype(f)>, AlphaBetaFilter>) return Cov6::Zero();
        else return Cov6(f.covariance());
      },
      f_);
}

}  // namespace radreg
