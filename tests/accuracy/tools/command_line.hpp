// The command lines of the accuracy tools: options with values, numbers that must parse whole,
// and one way to fail, the tool's message and usage on standard error and exit status 2.
#ifndef BGRID_TESTS_ACCURACY_TOOLS_COMMAND_LINE_HPP
#define BGRID_TESTS_ACCURACY_TOOLS_COMMAND_LINE_HPP

#include <cstdlib>
#include <iostream>
#include <string>
#include <utility>

namespace accuracy {

/// Walks argv once: `while (cl.next()) { if (cl.is("--x")) v = cl.number(); ... }`.
class CommandLine {
 public:
  /// `usage` is the one-line synopsis; its first word, the program, starts every message.
  CommandLine(int argc, char** argv, std::string usage)
      : argc_(argc),
        argv_(argv),
        tool_(usage.substr(0, usage.find(' '))),
        usage_(std::move(usage)) {}

  /// Moves to the next argument; false after the last one.
  bool next() {
    if (k_ + 1 >= argc_) return false;
    arg_ = argv_[++k_];
    return true;
  }

  const std::string& arg() const { return arg_; }
  bool is(const char* option) const { return arg_ == option; }
  /// The argument looks like an option (a leading '-').
  bool is_option() const { return !arg_.empty() && arg_[0] == '-'; }

  /// The value after the current option.
  std::string value() {
    if (k_ + 1 >= argc_) fail(arg_ + " needs a value");
    return argv_[++k_];
  }

  /// The value after the current option, as a number (all of it).
  double number() { return parse_number(value()); }

  /// Whether another value follows that is not an option (for lists of values).
  bool value_follows() const { return k_ + 1 < argc_ && argv_[k_ + 1][0] != '-'; }

  /// `text` as a number, or a failure naming it.
  double parse_number(const std::string& text) const {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0') fail("not a number: " + text);
    return v;
  }

  /// The one positional argument (a folder): an unknown option or a second one is a failure.
  void positional(std::string& into) const {
    if (is_option()) fail("unknown option " + arg_);
    if (!into.empty()) fail("one folder only");
    into = arg_;
  }

  [[noreturn]] void fail(const std::string& why) const {
    std::cerr << tool_ << ": " << why << "\nusage: " << usage_ << "\n";
    std::exit(2);
  }

 private:
  int argc_;
  char** argv_;
  std::string tool_, usage_, arg_;
  int k_ = 0;
};

}  // namespace accuracy

#endif  // BGRID_TESTS_ACCURACY_TOOLS_COMMAND_LINE_HPP
