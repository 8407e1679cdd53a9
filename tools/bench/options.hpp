// radreg-bench's command line.
#pragma once

#include <string>

namespace radreg::bench {

struct Options {
  bool quick = false;
  std::string only;          ///< empty: every section
  std::string build_dir;     ///< where radregd and the bench_* programs are
  std::string profiles;      ///< Fast DDS profile (the loopback one)
  /// participant profile in that file, for this program and radregd; empty: the file's default
  std::string participant_profile;
  int domain = 207;
  int pingpong_n = 5000;
  double duration_s = 0;     ///< sustained-throughput duration per rate (0: 60 s, quick 10 s)
  bool keep = false;         ///< keep the temporary folder (configs, logs)
  bool pong = false;         ///< --pong (child) mode
  bool help = false;
};

void usage();
/// Throws UsageError (tools/common/args.hpp) on a command line it cannot take.
Options parse_options(int argc, char** argv);

}  // namespace radreg::bench
