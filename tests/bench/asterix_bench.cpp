// Decode throughput of lib/asterix on the bundled recordings (tests/data/asterix), in records/s,
// plus encoder and container-parser throughput. The data directory is found from this source
// file's path, or from the RADREG_TEST_DATA environment variable.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "asterix/decoder.hpp"
#include "asterix/encoder.hpp"
#include "asterix/recording.hpp"

using namespace radreg::asterix;

namespace {

std::string data_dir() {
  if (const char* env = std::getenv("RADREG_TEST_DATA")) return std::string(env) + "/asterix";
  return (std::filesystem::path(__FILE__).parent_path().parent_path() / "data" / "asterix").string();
}

std::vector<std::uint8_t> read(const std::string& name) {
  std::ifstream f(data_dir() + "/" + name, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(f), {});
}

/// Every datagram (pcap UDP payload) or data block (.gps/.ast) of the given recordings.
struct Corpus {
  std::vector<std::vector<std::uint8_t>> units;
  std::size_t bytes = 0;
};

Corpus load(const std::vector<std::string>& names) {
  Corpus c;
  for (const auto& n : names) {
    const auto f = read(n);
    if (n.ends_with(".pcap")) {
      for (const auto& d : parse_pcap(f).datagrams) c.units.emplace_back(d.payload.begin(), d.payload.end());
    } else {
      const auto rec = n.ends_with(".gps") ? parse_gps(f) : parse_ast(f);
      for (const auto& b : rec.blocks) c.units.emplace_back(b.bytes.begin(), b.bytes.end());
    }
  }
  for (const auto& u : c.units) c.bytes += u.size();
  return c;
}

const std::vector<std::string> kAll = {
    "spain_sac20_sic4_cat048_cat034_79min.gps", "spain_sac20_multiradar_6s.gps",
    "croatiacontrol_cat034_048.pcap", "croatiacontrol_cat062.pcap", "croatiacontrol_cat021_re.ast"};

void run_decode(benchmark::State& state, const Corpus& c) {
  if (c.units.empty()) {
    state.SkipWithError(("no recordings found in " + data_dir()).c_str());
    return;
  }
  DecodeResult r;
  std::size_t records = 0;
  for (auto _ : state) {
    for (const auto& u : c.units) {
      r.clear();
      decode(u, r);
      records += r.records.size();
      benchmark::DoNotOptimize(r.records.data());
    }
  }
  state.counters["records/s"] = benchmark::Counter(static_cast<double>(records), benchmark::Counter::kIsRate);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * c.bytes));
}

void BM_DecodeAllRecordings(benchmark::State& state) {
  static const Corpus c = load(kAll);
  run_decode(state, c);
}
BENCHMARK(BM_DecodeAllRecordings)->Unit(benchmark::kMillisecond);

void BM_DecodeCat048Multiradar(benchmark::State& state) {
  static const Corpus c = load({"spain_sac20_multiradar_6s.gps"});
  run_decode(state, c);
}
BENCHMARK(BM_DecodeCat048Multiradar)->Unit(benchmark::kMillisecond);

void BM_DecodeCat001Plots(benchmark::State& state) {
  // The Spanish CAT001/CAT002 slice: 5255 CAT001 plots, 136 CAT002 north markers.
  static const Corpus c = load({"spain_sac20_cat001_cat002_9min.gps"});
  run_decode(state, c);
}
BENCHMARK(BM_DecodeCat001Plots)->Unit(benchmark::kMillisecond);

void BM_EncodeCat048(benchmark::State& state) {
  // Re-encode the CAT048 records of the 6-s multi-radar file, 20 per block.
  static const Corpus c = load({"spain_sac20_multiradar_6s.gps"});
  std::vector<cat048::Record> recs;
  for (const auto& u : c.units)
    for (const auto& d : decode(u).records)
      if (const auto* p = std::get_if<cat048::Record>(&d.value)) recs.push_back(*p);
  std::vector<std::uint8_t> out;
  std::size_t n = 0;
  for (auto _ : state) {
    out.clear();
    for (std::size_t i = 0; i < recs.size(); i += 20) {
      const std::size_t k = std::min<std::size_t>(20, recs.size() - i);
      if (encode_block(std::span<const cat048::Record>(recs.data() + i, k), out))
        state.SkipWithError("encode failed");
      n += k;
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["records/s"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EncodeCat048)->Unit(benchmark::kMillisecond);

void BM_ParseGps79Min(benchmark::State& state) {
  static const auto f = read("spain_sac20_sic4_cat048_cat034_79min.gps");
  std::size_t blocks = 0;
  for (auto _ : state) {
    const auto r = parse_gps(f);
    blocks += r.blocks.size();
    benchmark::DoNotOptimize(r.blocks.data());
  }
  state.counters["blocks/s"] = benchmark::Counter(static_cast<double>(blocks), benchmark::Counter::kIsRate);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * f.size()));
}
BENCHMARK(BM_ParseGps79Min)->Unit(benchmark::kMicrosecond);

}  // namespace
