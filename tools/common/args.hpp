// The command line of the tools: a cursor over argv that names the flag and hands out the value
// that follows it, so that each tool's main lists only its flags.
//
//   for (Args a(argc, argv); a.next();) {
//     if (a.is("--domain")) domain = a.int_value();
//     else if (a.is("--once")) once = true;
//     else throw UsageError("unknown option " + a.flag());
//   }
//
// A missing or malformed value throws UsageError naming the flag.
#pragma once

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

}  // namespace radreg
