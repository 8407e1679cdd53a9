// The command line of the tools: a cursor over argv that names the flag and hands out the value
// that follows it, so that each tool's main lists only its flags.
//
//   for (Args a(argc, argv); a.next();) {
//     if (a.is("--domain")) domain = a.int_value();
//     else if (a.is("--once")) once = true;
//     else throw UsageError("unknown option " + a.flag());
//   }
//
// A missing or malformed value throws UsageError naming the flag. parse_command_line() turns
// that, and --help, into the tool's exit.
#pragma once

#include <iostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace radreg {

/// A command line the tool cannot take (print the usage, exit 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  Args(int argc, char** argv) : argc_(argc), argv_(argv) {}

  /// Moves to the next flag; false after the last one.
  bool next() {
    if (i_ + 1 >= argc_) return false;
    flag_ = argv_[++i_];
    return true;
  }
  const std::string& flag() const { return flag_; }
  bool is(std::string_view name) const { return flag_ == name; }

  /// The argument after the flag (consumed).
  std::string value() {
    if (i_ + 1 >= argc_) throw UsageError(flag_ + " needs a value");
    return argv_[++i_];
  }
  int int_value() { return number<int>("an integer"); }
  double double_value() { return number<double>("a number"); }

 private:
  template <class T>
  T number(const char* what) {
    const std::string v = value();
    try {
      std::size_t end = 0;
      T x;
      if constexpr (std::is_same_v<T, int>) x = std::stoi(v, &end);
      else x = std::stod(v, &end);
      if (end == v.size()) return x;
    } catch (const std::exception&) {
    }
    throw UsageError(flag_ + ": expected " + what + ", got \"" + v + "\"");
  }

  int argc_;
  char** argv_;
  int i_ = 0;
  std::string flag_;
};

/// Runs `parse` (which throws UsageError). Returns 2 after printing "<tool>: <why>" and the
/// usage on stderr when it throws (the tool's exit code), -1 when the tool goes on.
template <class Parse>
int parse_arguments(const char* tool, void (*usage)(), Parse parse) {
  try {
    parse();
  } catch (const UsageError& e) {
    std::cerr << tool << ": " << e.what() << "\n";
    usage();
    return 2;
  }
  return -1;
}

/// The same for a `parse` that returns the tool's options into `out`; with out.help set (--help)
/// it prints the usage and returns 0.
template <class Options, class Parse>
int parse_command_line(const char* tool, void (*usage)(), Parse parse, Options& out) {
  if (const int rc = parse_arguments(tool, usage, [&] { out = parse(); }); rc >= 0) return rc;
  if (out.help) {
    usage();
    return 0;
  }
  return -1;
}

}  // namespace radreg
