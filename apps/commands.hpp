// The subcommands of the rbfnav program. Each registers its flags on the
// app and returns the function that runs it (exit status as returned).
#pragma once

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <functional>
#include <string>

namespace rbfnav::app {

using Command = std::function<int()>;

/// CLI11 would wrap "-5" into a huge unsigned value, and clamp a number past
/// 2^64 - 1 to it: refuse a sign, and numbers out of range.
inline CLI::Validator unsigned_integer() {
  return CLI::Validator(
      [](std::string& s) {
        if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
          return std::string("expected an unsigned integer, got '") + s + "'";
        const std::string digits = s.substr(std::min(s.find_first_not_of('0'), s.size() - 1));
        const std::string max = "18446744073709551615";
        if (digits.size() > max.size() || (digits.size() == max.size() && digits > max))
          return std::string("out of range: ") + s + " is more than " + max;
        return std::string();
      },
      "UINT");
}

/// An integer option of at least `least` (CLI11's PositiveNumber names a
/// range up to 1.8e308 in its message).
inline CLI::Validator at_least(long long least) {
  return CLI::Validator(
      [least](std::string& s) {
        long long v = 0;
        std::size_t used = 0;
        try {
          v = std::stoll(s, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != s.size() || used == 0) return std::string("expected an integer, got '") + s + "'";
        return v < least ? "must be >= " + std::to_string(least) + ", got " + s : std::string();
      },
      "INT >= " + std::to_string(least));
}

/// A path option given empty ('--out ""') is refused, not taken for the
/// default (train wrote into runs/MAP-seedS on an empty --out).
inline CLI::Validator non_empty_path() {
  return CLI::Validator([](std::string& s) { return s.empty() ? std::string("must not be empty") : std::string(); },
                        "PATH");
}

/// An error message on one line, as the README promises: a control
/// character (a quoted value holding a newline, say) is escaped (\n, \r,
/// \t, \xHH).
inline std::string one_line(const std::string& message) {
  std::string out;
  out.reserve(message.size());
  for (const char c : message) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (u < 0x20 || u == 0x7f) {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", u);
      out += hex;
    } else {
      out += c;
    }
  }
  return out;
}

/// Parses argv into app: true to go on; false with *status set (0 after
/// --help, 1 after a parse error, reported in one line naming the option).
inline bool parse_command_line(CLI::App& app, int argc, char** argv, int* status) {
  try {
    app.parse(argc, argv);
    return true;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help
      *status = app.exit(e);
      return false;
    }
    std::string message = e.what();
    for (char& c : message)
      if (c == '\n' || c == '\r') c = ' ';
    std::fprintf(stderr, "rbfnav: error: %s (rbfnav %s--help)\n", one_line(message).c_str(),
                 app.get_subcommands().empty() ? "" : (app.get_subcommands().front()->get_name() + " ").c_str());
    *status = 1;
    return false;
  }
}

Command add_train_command(CLI::App& app);
Command add_eval_command(CLI::App& app);
Command add_params_command(CLI::App& app);
Command add_bench_map_command(CLI::App& app);
Command add_sweep_command(CLI::App& app);
Command add_render_command(CLI::App& app);

}  // namespace rbfnav::app
