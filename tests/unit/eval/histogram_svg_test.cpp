// Histogram binning and the SVG pictures of the error model.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/eval_report.hpp"
#include "eval/error_model_report.hpp"

using namespace radreg;

namespace {

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

// Minimal XML well-formedness: every element closed in order, attributes quoted, nothing after
// the root. Returns "" when well formed, else what went wrong.
std::string xml_problem(const std::string& s) {
  std::vector<std::string> stack;
  std::size_t i = 0;
  bool root_done = false;
  while (i < s.size()) {
    if (s[i] != '<') {
      if (stack.empty() && !std::isspace(static_cast<unsigned char>(s[i]))) return "text outside the root";
      if (s[i] == '&') {
        const auto semi = s.find(';', i);
        if (semi == std::string::npos || semi - i > 6) return "bare &";
      }
      ++i;
      continue;
    }
    const auto close = s.find('>', i);
    if (close == std::string::npos) return "unterminated tag";
    std::string tag = s.substr(i + 1, close - i - 1);
    i = close + 1;
    if (count(tag, "\"") % 2 != 0) return "unbalanced quotes in <" + tag + ">";
    if (tag.find('<') != std::string::npos) return "< inside a tag";
    if (!tag.empty() && tag[0] == '/') {
      if (stack.empty() || stack.back() != tag.substr(1)) return "mismatched </" + tag.substr(1) + ">";
      stack.pop_back();
      if (stack.empty()) root_done = true;
      continue;
    }
    if (root_done) return "second root element";
    const bool self = !tag.empty() && tag.back() == '/';
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
    if (!self) stack.push_back(name);
  }
  return stack.empty() && root_done ? "" : "unclosed elements";
}

AxisErrorModel two_component_axis() {
  std::mt19937_64 g(7);
  std::normal_distribution<double> a(-0.1, 0.03), b(0.2, 0.08);
  std::vector<double> x;
  for (int i = 0; i < 3000; ++i) x.push_back(a(g));
  for (int i = 0; i < 2000; ++i) x.push_back(b(g));
  ErrorModelReportConfig cfg;
  cfg.histogram.bins = 40;
  return axis_error_model(ResidualComponent::kAzimuth, x, cfg);
}

}  // namespace

TEST(Histogram, BinsCountEveryValueOnce) {
  std::vector<double> x;
  for (int i = 0; i < 1000; ++i) x.push_back(i * 0.01);  // uniform on [0, 9.99]
  x.push_back(1e6);                                      // one far outlier
  x.push_back(std::nan(""));                             // ignored
  const Histogram h = make_histogram(x);
  EXPECT_EQ(h.n, 1001u);
  ASSERT_GE(h.bins(), 10u);
  ASSERT_LE(h.bins(), 80u);
  std::size_t total = h.below + h.above;
  double area = 0.0;
  for (std::size_t i = 0; i < h.bins(); ++i) {
    total += h.counts[i];
    area += h.density[i] * h.width;
  }
  EXPECT_EQ(total, 1001u);
  EXPECT_EQ(h.above, 1u);  // the outlier is beyond the widened 99.5 % quantile
  EXPECT_EQ(h.below, 0u);  // clipped to the data's minimum: nothing below
  EXPECT_DOUBLE_EQ(h.lo, 0.0);
  EXPECT_NEAR(area, 1000.0 / 1001.0, 1e-12);
  EXPECT_NEAR(h.edge(h.bins()), h.hi, 1e-9);

  HistogramConfig fixed;
  fixed.bins = 7;
  EXPECT_EQ(make_histogram(x, fixed).bins(), 7u);
  const Histogram one = make_histogram(std::vector<double>{3.0, 3.0, 3.0});
  EXPECT_DOUBLE_EQ(one.lo, 2.5);
  EXPECT_DOUBLE_EQ(one.hi, 3.5);
  EXPECT_EQ(make_histogram(std::vector<double>{}).bins(), 0u);
}

TEST(ErrorModelSvg, WellFormedWithOneBarPerBinAndTheMixture) {
  const AxisErrorModel axis = two_component_axis();
  ASSERT_EQ(axis.gmm.k, 2);  // the BIC finds the two sources
  EXPECT_NEAR(axis.gmm.best.mixture.means[0], -0.1, 0.01);
  EXPECT_NEAR(axis.gmm.best.mixture.means[1], 0.2, 0.01);
  const std::string svg = error_model_svg(axis, "test <&> title");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(count(svg, "<rect class=\"bar\""), 40u);
  EXPECT_EQ(count(svg, "class=\"mixture\""), 1u);
  EXPECT_EQ(count(svg, "class=\"component\""), 2u);
  EXPECT_NE(svg.find("test &lt;&amp;&gt; title"), std::string::npos);
  EXPECT_NE(svg.find("azimuth error, radar - ADS-B (deg)"), std::string::npos);
  EXPECT_NE(svg.find("K = 2"), std::string::npos);

  // no data: still a well-formed picture, without bars
  const AxisErrorModel empty = axis_error_model(ResidualComponent::kRange, {});
  const std::string e = error_model_svg(empty, "empty");
  EXPECT_EQ(e.rfind("<svg", 0), 0u);
  EXPECT_EQ(xml_problem(e), "");
  EXPECT_EQ(count(e, "<rect class=\"bar\""), 0u);
}

TEST(ErrorModelSvg, WritesOneFilePerAxis) {
  ErrorModelReport rep;
  rep.pairs = 5000;
  rep.range = axis_error_model(ResidualComponent::kRange, two_component_axis().values);
  rep.azimuth = two_component_axis();
  rep.elevation = axis_error_model(ResidualComponent::kElevation, two_component_axis().values);
  const auto dir = std::filesystem::temp_directory_path() / "radreg_eval_svg_test" / "sub";
  std::filesystem::remove_all(dir.parent_path());
  const auto files = write_error_model_svgs(rep, dir.string(), "t");
  ASSERT_EQ(files.size(), 3u);
  const char* names[] = {"error_range.svg", "error_azimuth.svg", "error_elevation.svg"};
  const AxisErrorModel* axes[] = {&rep.range, &rep.azimuth, &rep.elevation};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(std::filesystem::path(files[i]).filename(), names[i]);
    std::ifstream in(files[i]);
    ASSERT_TRUE(in.good()) << files[i];
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string svg = ss.str();
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    EXPECT_EQ(xml_problem(svg), "");
    EXPECT_EQ(count(svg, "<rect class=\"bar\""), axes[i]->histogram.bins());
  }
  std::filesystem::remove_all(dir.parent_path());
}
