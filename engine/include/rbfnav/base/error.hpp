// The two kinds of user error rbfnav reports: bad input files and bad
// options. Both carry a complete one-line message (file and line, or the
// option's key) that the program prints as it is. Internal invariants use
// assert, not these.
#pragma once

#include <stdexcept>
#include <string>

namespace rbfnav {

/// A malformed input file. what() is "FILE:LINE: MESSAGE" (or "FILE: MESSAGE"
/// when no line applies).
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, int line, const std::string& message)
      : std::runtime_error(line > 0 ? file + ":" + std::to_string(line) + ": " + message
                                    : file + ": " + message),
        file_(file),
        line_(line) {}
  /// The file as named by the thrower (a path, or a source name).
  const std::string& file() const { return file_; }
  /// 1-based line; 0 when no line applies.
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

/// An impossible option value. what() is "option 'KEY': MESSAGE".
class OptionError : public std::runtime_error {
 public:
  OptionError(const std::string& key, const std::string& message)
      : std::runtime_error("option '" + key + "': " + message), key_(key) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

}  // namespace rbfnav
