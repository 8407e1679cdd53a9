#include "track_filter.hpp"

#include "geo/frames.hpp"
#include "tracking/measurement.hpp"

namespace radreg {

bool parse_filter_model(const std::string& s, FilterModel& out) {
  for (FilterModel m : {FilterModel::kEmaImm, FilterModel::kImm, FilterModel::kCv, FilterModel::kAlphaBeta, FilterModel::kNone})
    if (s == filter_model_name(m)) {
      out = m;
      return true;
    }
  return false;
}

const char* filter_model_name(FilterModel m) {
  switch (m) {
    case FilterModel::kEmaImm: return "ema-imm";
    case FilterModel::kImm: return "imm";
    case FilterModel::kCv: return "cv";
    case FilterModel::kAlphaBeta: return "alpha-beta";
    case FilterModel::kNone: return "none";
  }
  return "?";
}

namespace {
template <class... Ts>
struct overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
overloaded(Ts...) -> overloaded<Ts...>;
}  // namespace

TrackFilter::TrackFilter(const FilterSettings& s) : f_(Raw{}) {
  switch (s.model) {
    case FilterModel::kEmaImm: f_.emplace<EmaImmFilter>(s.ema); break;
    case FilterModel::kImm: f_.emplace<ImmFilter>(s.imm); break;
    case FilterModel::kCv: f_.emplace<CvFilter>(s.cv); break;
    case FilterModel::kAlphaBeta: f_.emplace<AlphaBetaFilter>(s.alpha_beta); break;
    case FilterModel::kNone: break;
  }
}

bool TrackFilter::initialized() const {
  return std::visit(overloaded{[](const Raw& r) { return r.init; }, [](const auto& f) { return f.initialized(); }}, f_);
}

Time TrackFilter::time() const {
  return std::visit(overloaded{[](const Raw& r) { return r.t; }, [](const auto& f) { return f.time(); }}, f_);
}

void TrackFilter::init(Time t, const Polar& z, const MeasurementNoise& n) {
  std::visit(overloaded{[&](Raw& r) {
                          const ConvertedMeasurement m = convert_measurement(z, n);
                          r = Raw{true, t, m.z, Cov6::Zero()};
                          r.P.topLeftCorner<3, 3>() = m.R;
                        },
                        [&](AlphaBetaFilter& f) { f.init(t, z); }, [&](auto& f) { f.init(t, z, n); }},
             f_);
}

bool TrackFilter::update(Time t, const Polar& z, const MeasurementNoise& n) {
  return std::visit(overloaded{[&](Raw& r) {
                                 if (t < r.t) return false;
                                 init(t, z, n);
                                 return true;
                               },
                               [&](AlphaBetaFilter& f) { return f.update(t, z) != kRejected; },
                               [&](auto& f) { return f.update(t, z, n) != kRejected; }},
                    f_);
}

Vec3 TrackFilter::position() const {
  return std::visit(overloaded{[](const Raw& r) { return r.p; }, [](const auto& f) { return Vec3(f.position()); }}, f_);
}

Vec3 TrackFilter::velocity() const {
  return std::visit(overloaded{[](const Raw&) { return Vec3(Vec3::Zero()); }, [](const auto& f) { return Vec3(f.velocity()); }}, f_);
}

Cov6 TrackFilter::covariance() const {
  return std::visit(overloaded{[](const Raw& r) { return r.P; }, [](const AlphaBetaFilter&) { return Cov6(Cov6::Zero()); },
                               [](const auto& f) { return Cov6(f.covariance()); }},
                    f_);
}

}  // namespace radreg
