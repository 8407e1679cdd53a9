// Starting and stopping real processes from a test (radregd, radreg-sim, radreg-record).
#pragma once

#include <cstdlib>
#include <string>
#include <vector>

#include "common/child_process.hpp"

namespace radreg::test {

inline const std::vector<std::string>& without_default_xml(const std::vector<std::string>& argv) {
  setenv("SKIP_DEFAULT_XML_FILE", "1", 1);  // inherited: Fast DDS's default XML file is never loaded
  return argv;
}

/// A child process of a test.
class Process : public ChildProcess {
 public:
  Process(const std::vector<std::string>& argv, const std::string& log_path)
      : ChildProcess(without_default_xml(argv), log_path) {}
};

}  // namespace radreg::test
