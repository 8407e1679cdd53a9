#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "sections.hpp"

namespace radreg::bench {
namespace {

struct Micro {
  const char* program;
  const char* filter;
  const char* what;
};

/// The standard output of a shell command.
std::string run_output(const std::string& cmd) {
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[4096];
    std::size_t k;
    while ((k = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, k);
    pclose(p);
  }
  return out;
}

}  // namespace

void section_lib(Env& env) {
  namespace fs = std::filesystem;
  std::cout << "\n== lib micro-benchmarks (Google Benchmark, --benchmark_min_time=0.2, " << env.opt.build_dir << "/tests/bench)\n";
  const std::vector<Micro> micro{
      {"bench_tracking", "BM_(Cv|Imm|EmaImm|AlphaBeta)Update$", "filter update per plot"},
      {"bench_association", "BM_AssociateScan(Ingest)?/(100|500)$", "association per scan (100 / 500 targets)"},
      {"bench_registration", "BM_(EstimateBiasCartesian|EstimateBiasPolar|RigidPipeline|Polar)$",
       "bias estimation per 100 tracks (~17k pairs)"},
      {"bench_asterix", "BM_Decode", "ASTERIX decode per record"},
      {"bench_engine", "BM_", "radregd's hot path without DDS: RadarEngine::on_plot, type adapter"},
  };
  for (const auto& mb : micro) {
    const fs::path exe = fs::path(env.opt.build_dir) / "tests" / "bench" / mb.program;
    std::cout << "  " << mb.what << " [" << mb.program << "]\n";
    if (!fs::exists(exe)) {
      std::cout << "    (not built: " << exe.string() << ")\n";
      continue;
    }
    const std::string out = run_output(exe.string() + " --benchmark_filter='" + mb.filter +
                                       "' --benchmark_min_time=0.2 --benchmark_format=json 2>/dev/null");
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(out);
    } catch (const std::exception&) {
      std::cout << "    (no JSON output from " << exe.string() << ")\n";
      continue;
    }
    for (const auto& bm : j.value("benchmarks", nlohmann::json::array())) {
      const std::string name = bm.value("name", "?");
      const std::string unit = bm.value("time_unit", "ns");
      std::ostringstream line;
      line << "    " << pad(name, 30) << rpad(fmt(bm.value("real_time", 0.0), 2) + " " + unit, 14) << "  (cpu "
           << fmt(bm.value("cpu_time", 0.0), 2) << " " << unit << ")";
      if (bm.contains("items_per_second"))
        line << "  = " << fmt(1e9 / bm["items_per_second"].get<double>(), 0) << " ns per item";
      if (bm.contains("records/s")) line << "  = " << fmt(1e9 / bm["records/s"].get<double>(), 0) << " ns per record";
      if (bm.contains("plots_per_scan")) line << "  (" << fmt(bm["plots_per_scan"].get<double>(), 0) << " plots/scan)";
      if (bm.contains("pairs")) line << "  (" << fmt(bm["pairs"].get<double>(), 0) << " pairs)";
      std::cout << line.str() << "\n";
    }
  }
}

}  // namespace radreg::bench
