#include "options.hpp"

#include <algorithm>
#include <iostream>
#include <vector>

#include "common/args.hpp"

namespace radreg::bench {

void usage() {
  std::cerr << "usage: radreg-bench [--quick] [--only dds|daemon|throughput|memory|lib] [--build-dir DIR]\n"
               "                    [--profiles XML] [--participant-profile NAME] [--domain N] [--pingpong N]\n"
               "                    [--duration S] [--keep]\n"
               "  --quick        shorter runs (throughput 10 s per rate, smaller memory window)\n"
               "  --only S       one section (daemon also runs dds, for the ratio)\n"
               "  --build-dir    the build tree (default: the one this program is in)\n"
               "  --profiles     Fast DDS profile (default: <source>/config/fastdds-loopback.xml)\n"
               "  --participant-profile  its participant profile, for radreg-bench and radregd (default:\n"
               "                 the file's is_default_profile)\n"
               "  --domain       DDS domain (default 207)\n"
               "  --pingpong     round trips of the bare DDS ping-pong (default 5000)\n"
               "  --duration     seconds per rate of the sustained-throughput section (default 60)\n"
               "  --keep         keep the temporary folder with configs and radregd logs\n";
}

Options parse_options(int argc, char** argv) {
  Options o;
  for (Args a(argc, argv); a.next();) {
    if (a.is("--quick")) o.quick = true;
    else if (a.is("--only")) o.only = a.value();
    else if (a.is("--build-dir")) o.build_dir = a.value();
    else if (a.is("--profiles")) o.profiles = a.value();
    else if (a.is("--participant-profile")) o.participant_profile = a.value();
    else if (a.is("--domain")) o.domain = a.int_value();
    else if (a.is("--pingpong")) o.pingpong_n = a.int_value();
    else if (a.is("--duration")) o.duration_s = a.double_value();
    else if (a.is("--keep")) o.keep = true;
    else if (a.is("--pong")) o.pong = true;
    else if (a.is("--help") || a.is("-h")) o.help = true;
    else throw UsageError("unknown option " + a.flag());
  }
  static const std::vector<std::string> sections{"", "dds", "daemon", "throughput", "memory", "lib"};
  if (std::find(sections.begin(), sections.end(), o.only) == sections.end()) throw UsageError("--only: no section " + o.only);
  if (o.domain < 0 || o.domain > 232) throw UsageError("--domain: 0..232");
  if (o.pingpong_n <= 0 || o.duration_s < 0) throw UsageError("--pingpong > 0, --duration >= 0");
  return o;
}

}  // namespace radreg::bench
