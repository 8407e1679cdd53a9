#include "common/eval_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "association/pairing.hpp"

namespace radreg {

std::string hex24(Icao24 a) {
  char b[16];
  std::snprintf(b, sizeof b, "%06x", static_cast<unsigned>(a & 0xffffffu));
  return b;
}

namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
std::string sig(double v, int digits = 4) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}
std::string pct(double v) { return fmt("%.2f %%", 100.0 * v); }


std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

double normal_pdf(double x, double mean, double sigma) {
  const double z = (x - mean) / sigma;
  return std::exp(-0.5 * z * z) / (sigma * std::sqrt(2.0 * M_PI));
}

/// A 1-2-5 step giving about `target` intervals over `span`.
double nice_step(double span, int target) {
  if (!(span > 0.0)) return 1.0;
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0) * mag;
}

std::string tick_label(double v, double step) {
  if (std::abs(v) < step * 1e-6) v = 0.0;
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

const char* kComponentColours[] = {"#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2",
                                   "#17becf", "#bcbd22", "#7f7f7f"};

AssociationScoreConfig score_config_for(const AssociatorConfig& a) {
  AssociationScoreConfig s;
  s.gate_window_s = a.gate.scan_period_s;
  s.min_plots = a.tmp.min_votes;
  return s;
}

nlohmann::json axis_json(const AxisErrorModel& a) {
  const GaussianMixture1d& m = a.gmm.best.mixture;
  nlohmann::json j;
  j["unit"] = a.unit;
  j["n"] = a.gmm.best.n;
  j["k"] = a.gmm.k;
  j["weights"] = m.weights;
  j["means"] = m.means;
  j["sigmas"] = m.sigmas;
  j["log_likelihood"] = a.gmm.best.log_likelihood;
  j["bic"] = a.gmm.best.bic;
  j["converged"] = a.gmm.best.converged;
  nlohmann::json per_k = nlohmann::json::array();
  for (std::size_t i = 0; i < a.gmm.fits.size(); ++i)
    per_k.push_back({{"k", a.gmm.fits[i].mixture.k()}, {"bic", a.gmm.bic[i]}});
  j["bic_per_k"] = per_k;
  j["summary"] = {{"median", a.summary.median},   {"mad_sigma", a.summary.mad_sigma},
                  {"mean", a.summary.mean},       {"stddev", a.summary.stddev},
                  {"q25", a.summary.q25},         {"q75", a.summary.q75},
                  {"clipped_mean", a.summary.clipped_mean},
                  {"clipped_sigma", a.summary.clipped_sigma}};
  const Histogram& h = a.histogram;
  j["histogram"] = {{"lo", h.lo},         {"hi", h.hi},       {"width", h.width},
                    {"counts", h.counts}, {"below", h.below}, {"above", h.above}};
  return j;
}

}  // namespace

EvalReport run_eval_report(const Scenario& scenario, const SimOutput& sim,
                           const EvalReportOptions& options) {
  EvalReport r;
  r.scenario = scenario.name;
  if (options.associator) {
    r.associator = *options.associator;
  } else {
    r.associator = AssociatorConfig{};
    r.associator.gate.scan_period_s = scenario.radars.at(0).scan_period_s;
  }
  r.score_config = options.score ? *options.score : score_config_for(r.associator);

  std::vector<RadarPlot> plots;
  plots.reserve(sim.radars.at(0).plots.size());
  for (const auto& p : sim.radars.at(0).plots) plots.push_back(p.plot);  // the first radar
  std::vector<AdsbReport> reports;
  reports.reserve(sim.adsb.size());
  for (const auto& a : sim.adsb) reports.push_back(a.report);
  r.association = associate_recording(RadarFrame(scenario.radars.at(0).site), r.associator, plots, reports);

  AssociationTimeline timeline;
  timeline.apply(r.association.events);
  r.score = score_association(sim, timeline, r.score_config);
  r.error_model = error_model_report(r.association.pairs, options.error_model);
  if (!options.plots_dir.empty())
    r.plot_files = write_error_model_svgs(r.error_model, options.plots_dir,
                                          options.title.empty() ? scenario.name : options.title);
  return r;
}

nlohmann::json association_json(const EvalReport& r) {
  const AssociationScore& s = r.score;
  nlohmann::json j;
  j["method"] = "associate_recording (offline, fed in time order)";
  j["config"] = {{"scan_period_s", r.associator.gate.scan_period_s},
                 {"horizontal_radius_m", r.associator.gate.horizontal_radius_m},
                 {"tmp_threshold", r.associator.tmp.threshold},
                 {"tmp_window_s", r.associator.tmp.window_s},
                 {"min_votes", r.associator.tmp.min_votes},
                 {"gate_window_s", r.score_config.gate_window_s},
                 {"min_plots", r.score_config.min_plots},
                 {"majority_fraction", r.score_config.majority_fraction}};
  j["per_track"] = {{"precision", s.track_precision},
                    {"recall", s.track_recall},
                    {"majority_recall", s.track_majority_recall},
                    {"tracks", s.tracks},
                    {"cooperative", s.cooperative_tracks},
                    {"non_cooperative", s.noncooperative_tracks},
                    {"eligible", s.eligible_tracks},
                    {"short_excluded", s.short_tracks},
                    {"associations", s.associations},
                    {"correct_associations", s.correct_associations},
                    {"recalled", s.recalled_tracks},
                    {"majority", s.majority_tracks},
                    {"intervals", s.intervals},
                    {"wrong_intervals", s.wrong_intervals}};
  j["per_plot"] = {{"precision", s.plot_precision},
                   {"recall", s.plot_recall},
                   {"plots", s.plots},
                   {"plots_with_adsb", s.plots_with_adsb},
                   {"associated", s.associated_plots},
                   {"correct", s.correct_plots},
                   {"correct_with_adsb", s.correct_plots_with_adsb},
                   {"non_cooperative_associated", s.noncoop_associated_plots}};
  j["tracks_associated"] = s.tracks_associated;
  j["non_cooperative_tracks_associated"] = s.noncoop_tracks_associated;
  nlohmann::json missed = nlohmann::json::array(), wrong = nlohmann::json::array();
  for (const auto& t : s.per_track) {
    if (t.eligible && !t.recalled)
      missed.push_back({{"track", t.track}, {"plots", t.plots}, {"plots_with_adsb", t.plots_with_adsb}});
    if (t.wrong_plots > 0) {
      nlohmann::json fl = nlohmann::json::array();
      for (Icao24 a : t.flights) fl.push_back(hex24(a));
      wrong.push_back({{"track", t.track}, {"cooperative", t.cooperative},
                       {"true_icao24", t.cooperative ? nlohmann::json(hex24(t.icao24)) : nlohmann::json()},
                       {"flights", fl},
                       {"wrong_plots", t.wrong_plots}});
    }
  }
  j["missed_tracks"] = missed;
  j["wrong_tracks"] = wrong;
  j["matched_pairs"] = r.association.pairs.size();
  const AssociatorStats& st = r.association.stats;
  j["stats"] = {{"plots_processed", st.plots_processed}, {"votes", st.votes},
                {"ambiguous", st.ambiguous},             {"no_candidate", st.no_candidate},
                {"clusterings", st.clusterings},         {"pairs_unsynced", st.pairs_unsynced},
                {"address_agreements", st.address_agreements}, {"address_decided", st.address_decided},
                {"address_disagreements", st.address_disagreements}, {"address_out_of_gate", st.address_out_of_gate}};
  return j;
}

nlohmann::json error_model_json(const ErrorModelReport& e, const std::vector<std::string>& plot_files) {
  nlohmann::json j;
  j["source"] = "raw residuals radar - synced ADS-B of the associated pairs (no bias removed)";
  j["pairs"] = e.pairs;
  j["range"] = axis_json(e.range);
  j["azimuth"] = axis_json(e.azimuth);
  j["elevation"] = axis_json(e.elevation);
  if (!plot_files.empty()) j["plots"] = plot_files;
  return j;
}

nlohmann::json error_model_json(const EvalReport& r) { return error_model_json(r.error_model, r.plot_files); }

void print_eval_report(const EvalReport& r, std::ostream& out) {
  const AssociationScore& s = r.score;
  out << "association (offline; TMP threshold " << sig(r.associator.tmp.threshold) << ", min votes "
      << r.associator.tmp.min_votes << ", window " << sig(r.associator.tmp.window_s) << " s, scan "
      << sig(r.associator.gate.scan_period_s) << " s), against the truth:\n";
  out << "  " << std::left << std::setw(18) << "" << std::right << std::setw(11) << "precision"
      << std::setw(11) << "recall" << "\n";
  out << "  " << std::left << std::setw(18) << "per radar track" << std::right << std::setw(11)
      << pct(s.track_precision) << std::setw(11) << pct(s.track_recall) << "   " << s.correct_associations
      << " of " << s.associations << " (track, flight) associations correct; " << s.recalled_tracks
      << " of " << s.eligible_tracks << " eligible tracks recalled\n";
  out << "  " << std::left << std::setw(18) << "per plot" << std::right << std::setw(11)
      << pct(s.plot_precision) << std::setw(11) << pct(s.plot_recall) << "   " << s.correct_plots << " of "
      << s.associated_plots << " associated plots correct; " << s.plots_with_adsb
      << " plots with ADS-B\n";
  out << "  tracks associated: " << s.tracks_associated << " of " << s.tracks << " radar tracks ("
      << s.cooperative_tracks << " cooperative, " << s.short_tracks << " of them excluded as short (< "
      << r.score_config.min_plots << " plots with ADS-B); " << s.noncooperative_tracks
      << " non-cooperative, " << s.noncoop_tracks_associated << " of them associated)\n";
  out << "  majority recall (correct on >= " << sig(100.0 * r.score_config.majority_fraction)
      << " % of a track's plots): " << pct(s.track_majority_recall) << " (" << s.majority_tracks << " of "
      << s.eligible_tracks << ")\n";
  out << "  association intervals " << s.intervals << " (" << s.wrong_intervals << " wrong); matched pairs "
      << r.association.pairs.size() << "\n";
  std::size_t shown = 0;
  for (const auto& t : s.per_track) {
    if (shown >= 20) break;
    if (t.eligible && !t.recalled) {
      out << "  missed: track " << t.track << " (" << t.plots_with_adsb << " plots with ADS-B)\n";
      ++shown;
    }
    if (t.wrong_plots > 0) {
      out << "  wrong: track " << t.track << (t.cooperative ? "" : " (non-cooperative)") << " associated with";
      for (Icao24 a : t.flights) out << " " << hex24(a);
      out << " on " << t.wrong_plots << " plots";
      if (t.cooperative) out << " (true flight " << hex24(t.icao24) << ")";
      out << "\n";
      ++shown;
    }
  }

  out << "\n";
  print_error_model(r.error_model, r.plot_files, out);
}

void print_error_model(const ErrorModelReport& e, const std::vector<std::string>& plot_files, std::ostream& out) {
  out << "error model: raw residuals radar - ADS-B of " << e.pairs
      << " matched pairs; Gaussian mixture, K by BIC\n";
  out << "  " << std::left << std::setw(16) << "axis" << std::right << std::setw(3) << "K" << std::setw(9)
      << "weight" << std::setw(12) << "mean" << std::setw(12) << "sigma" << "   robust: median, MAD-sigma\n";
  for (const AxisErrorModel* a : {&e.range, &e.azimuth, &e.elevation}) {
    const GaussianMixture1d& m = a->gmm.best.mixture;
    const std::string name = a->name + " (" + a->unit + ")";
    if (m.k() == 0) {
      out << "  " << std::left << std::setw(16) << name << std::right << std::setw(3) << 0 << "   (no data)\n";
      continue;
    }
    for (int k = 0; k < m.k(); ++k) {
      const auto i = static_cast<std::size_t>(k);
      out << "  " << std::left << std::setw(16) << (k == 0 ? name : "") << std::right << std::setw(3)
          << (k == 0 ? std::to_string(m.k()) : "") << std::setw(9) << fmt("%.3f", m.weights[i]) << std::setw(12)
          << sig(m.means[i], 5) << std::setw(12) << sig(m.sigmas[i], 5);
      if (k == 0) out << "   " << sig(a->summary.median, 5) << ", " << sig(a->summary.mad_sigma, 5);
      out << "\n";
    }
  }
  for (const auto& f : plot_files) out << "  picture: " << f << "\n";
}

std::string error_model_svg(const AxisErrorModel& axis, const std::string& title) {
  const double W = 800, H = 500, left = 80, right = 20, top = 56, bottom = 64;
  const double x0 = left, x1 = W - right, y0 = H - bottom, y1 = top;  // plot area (y0 = bottom)
  const Histogram& h = axis.histogram;
  const GaussianMixture1d& m = axis.gmm.best.mixture;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << W << "\" height=\"" << H
    << "\" viewBox=\"0 0 " << W << " " << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<rect x=\"0\" y=\"0\" width=\"" << W << "\" height=\"" << H << "\" fill=\"white\"/>\n";
  o << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << xml_escape(title)
    << "</text>\n";
  const std::string xlabel = axis.name + " error, radar - ADS-B (" + axis.unit + ")";
  if (h.bins() == 0) {
    o << "<text x=\"" << W / 2 << "\" y=\"" << H / 2 << "\" text-anchor=\"middle\">no data: "
      << xml_escape(xlabel) << "</text>\n</svg>\n";
    return o.str();
  }

  // scales
  const double lo = h.lo, hi = h.hi;
  const int samples = 400;
  std::vector<double> xs(samples + 1), total(samples + 1, 0.0);
  std::vector<std::vector<double>> comp(static_cast<std::size_t>(m.k()), std::vector<double>(samples + 1));
  double ymax = 0.0;
  for (double d : h.density) ymax = std::max(ymax, d);
  for (int i = 0; i <= samples; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    xs[ii] = lo + (hi - lo) * i / samples;
    for (std::size_t k = 0; k < comp.size(); ++k) {
      comp[k][ii] = m.weights[k] * normal_pdf(xs[ii], m.means[k], m.sigmas[k]);
      total[ii] += comp[k][ii];
    }
    ymax = std::max(ymax, total[ii]);
  }
  if (!(ymax > 0.0)) ymax = 1.0;
  const double ystep = nice_step(ymax * 1.05, 5);
  const double ytop = std::ceil(ymax * 1.05 / ystep) * ystep;
  auto X = [&](double v) { return x0 + (v - lo) / (hi - lo) * (x1 - x0); };
  auto Y = [&](double v) { return y0 - std::min(v, ytop) / ytop * (y0 - y1); };
  auto P = [](double v) { return fmt("%.2f", v); };

  // grid and ticks
  o << "<g stroke=\"#dddddd\" stroke-width=\"1\">\n";
  for (double v = ystep; v <= ytop * (1 + 1e-9); v += ystep)
    o << "<line x1=\"" << P(x0) << "\" y1=\"" << P(Y(v)) << "\" x2=\"" << P(x1) << "\" y2=\"" << P(Y(v)) << "\"/>\n";
  o << "</g>\n";
  // bars
  o << "<g fill=\"#9ecae1\" stroke=\"#3182bd\" stroke-width=\"0.5\">\n";
  for (std::size_t i = 0; i < h.bins(); ++i) {
    const double bx = X(h.edge(i)), bw = X(h.edge(i + 1)) - bx, by = Y(h.density[i]);
    o << "<rect class=\"bar\" x=\"" << P(bx) << "\" y=\"" << P(by) << "\" width=\"" << P(bw) << "\" height=\""
      << P(y0 - by) << "\"/>\n";
  }
  o << "</g>\n";
  // components and mixture
  auto polyline = [&](const std::vector<double>& ys, const char* cls, const char* colour, double width,
                      bool dashed) {
    o << "<polyline class=\"" << cls << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << width
      << "\"" << (dashed ? " stroke-dasharray=\"6,4\"" : "") << " points=\"";
    for (std::size_t i = 0; i < ys.size(); ++i) o << (i ? " " : "") << P(X(xs[i])) << "," << P(Y(ys[i]));
    o << "\"/>\n";
  };
  for (std::size_t k = 0; k < comp.size(); ++k)
    polyline(comp[k], "component", kComponentColours[k % std::size(kComponentColours)], 1.5, true);
  if (m.k() > 0) polyline(total, "mixture", "#d62728", 2.5, false);

  // axes
  o << "<g stroke=\"black\" stroke-width=\"1\">\n";
  o << "<line x1=\"" << P(x0) << "\" y1=\"" << P(y0) << "\" x2=\"" << P(x1) << "\" y2=\"" << P(y0) << "\"/>\n";
  o << "<line x1=\"" << P(x0) << "\" y1=\"" << P(y0) << "\" x2=\"" << P(x0) << "\" y2=\"" << P(y1) << "\"/>\n";
  const double xstep = nice_step(hi - lo, 8);
  for (double v = std::ceil(lo / xstep) * xstep; v <= hi + xstep * 1e-9; v += xstep)
    o << "<line x1=\"" << P(X(v)) << "\" y1=\"" << P(y0) << "\" x2=\"" << P(X(v)) << "\" y2=\"" << P(y0 + 5)
      << "\"/>\n";
  for (double v = 0.0; v <= ytop * (1 + 1e-9); v += ystep)
    o << "<line x1=\"" << P(x0 - 5) << "\" y1=\"" << P(Y(v)) << "\" x2=\"" << P(x0) << "\" y2=\"" << P(Y(v))
      << "\"/>\n";
  o << "</g>\n";
  o << "<g fill=\"black\">\n";
  for (double v = std::ceil(lo / xstep) * xstep; v <= hi + xstep * 1e-9; v += xstep)
    o << "<text x=\"" << P(X(v)) << "\" y=\"" << P(y0 + 18) << "\" text-anchor=\"middle\">"
      << tick_label(v, xstep) << "</text>\n";
  for (double v = 0.0; v <= ytop * (1 + 1e-9); v += ystep)
    o << "<text x=\"" << P(x0 - 8) << "\" y=\"" << P(Y(v) + 4) << "\" text-anchor=\"end\">" << sig(v, 3)
      << "</text>\n";
  o << "<text x=\"" << P((x0 + x1) / 2) << "\" y=\"" << P(H - 18) << "\" text-anchor=\"middle\">"
    << xml_escape(xlabel) << "</text>\n";
  o << "<text transform=\"translate(18," << P((y0 + y1) / 2) << ") rotate(-90)\" text-anchor=\"middle\">"
    << xml_escape("probability density (1/" + axis.unit + ")") << "</text>\n";
  o << "</g>\n";

  // legend
  const double lx = x1 - 270, ly = y1 + 8;
  const auto lines = 2 + comp.size();
  o << "<rect x=\"" << P(lx) << "\" y=\"" << P(ly) << "\" width=\"262\" height=\"" << P(16.0 * lines + 10)
    << "\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#999999\"/>\n";
  double yy = ly + 17;
  o << "<rect x=\"" << P(lx + 8) << "\" y=\"" << P(yy - 9) << "\" width=\"18\" height=\"10\" fill=\"#9ecae1\" "
    << "stroke=\"#3182bd\"/>\n";
  o << "<text x=\"" << P(lx + 32) << "\" y=\"" << P(yy) << "\">histogram, n = " << h.n;
  if (h.below + h.above > 0) o << " (" << (h.below + h.above) << " outside)";
  o << "</text>\n";
  yy += 16;
  o << "<line x1=\"" << P(lx + 8) << "\" y1=\"" << P(yy - 4) << "\" x2=\"" << P(lx + 26) << "\" y2=\"" << P(yy - 4)
    << "\" stroke=\"#d62728\" stroke-width=\"2.5\"/>\n";
  o << "<text x=\"" << P(lx + 32) << "\" y=\"" << P(yy) << "\">Gaussian mixture, K = " << m.k() << " (BIC)</text>\n";
  for (std::size_t k = 0; k < comp.size(); ++k) {
    yy += 16;
    o << "<line x1=\"" << P(lx + 8) << "\" y1=\"" << P(yy - 4) << "\" x2=\"" << P(lx + 26) << "\" y2=\""
      << P(yy - 4) << "\" stroke=\"" << kComponentColours[k % std::size(kComponentColours)]
      << "\" stroke-width=\"1.5\" stroke-dasharray=\"6,4\"/>\n";
    o << "<text x=\"" << P(lx + 32) << "\" y=\"" << P(yy) << "\">w " << fmt("%.3f", m.weights[k])
      << ", \xce\xbc " << sig(m.means[k]) << ", \xcf\x83 " << sig(m.sigmas[k]) << " " << xml_escape(axis.unit)
      << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

std::vector<std::string> write_error_model_svgs(const ErrorModelReport& report, const std::string& dir,
                                                const std::string& title) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create directory: " + ec.message());
  std::vector<std::string> files;
  for (const AxisErrorModel* a : {&report.range, &report.azimuth, &report.elevation}) {
    const std::string path = (std::filesystem::path(dir) / ("error_" + a->name + ".svg")).string();
    const std::string t = (title.empty() ? "" : title + ": ") + a->name + " error (radar - ADS-B), " +
                          std::to_string(report.pairs) + " matched pairs";
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error(path + ": cannot open for writing");
    f << error_model_svg(*a, t);
    f.close();
    if (!f) throw std::runtime_error(path + ": write error");
    files.push_back(path);
  }
  return files;
}

EvalReport add_association_report(const Scenario& scenario, const SimOutput& sim, nlohmann::json& j,
                                  std::ostream& text, const std::string& plots_dir, EvalReportOptions options) {
  options.plots_dir = plots_dir;
  EvalReport r = run_eval_report(scenario, sim, options);
  j["association"] = association_json(r);
  j["error_model"] = error_model_json(r);
  print_eval_report(r, text);
  return r;
}

}  // namespace radreg
