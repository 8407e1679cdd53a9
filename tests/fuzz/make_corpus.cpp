// Seed corpus for asterix_fuzz: writes every data block (.gps, .ast) and every UDP payload
// (.pcap) of the given recordings as one file each into the output directory, plus the small
// files whole (so the container parsers get valid seeds too). Usage: make_corpus OUTDIR FILE...
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "asterix/recording.hpp"

using namespace radreg::asterix;

namespace {
int written = 0;
void write(const std::string& dir, const std::string& stem, std::span<const std::uint8_t> b) {
  std::ofstream f(dir + "/" + stem + "_" + std::to_string(written++), std::ios::binary);
  f.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s OUTDIR RECORDING...\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  for (int i = 2; i < argc; ++i) {
    const std::string path = argv[i];
    std::ifstream f(path, std::ios::binary);
    const std::vector<std::uint8_t> d((std::istreambuf_iterator<char>(f)), {});
    const std::string stem = path.substr(path.find_last_of('/') + 1);
    if (d.size() <= 16384) write(dir, stem + "_whole", d);
    if (path.ends_with(".pcap")) {
      for (const auto& g : parse_pcap(d).datagrams) write(dir, stem, g.payload);
    } else if (path.ends_with(".gps")) {
      for (const auto& b : parse_gps(d).blocks) write(dir, stem, b.bytes);
    } else if (path.ends_with(".ast")) {
      for (const auto& b : parse_ast(d).blocks) write(dir, stem, b.bytes);
    }
  }
  std::printf("make_corpus: %d seed files in %s\n", written, dir.c_str());
  return 0;
}
