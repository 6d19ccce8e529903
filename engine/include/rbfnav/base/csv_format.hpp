// Number formatting for every text output: the shortest text that reads
// back to the same double (std::to_chars), the same on every run and
// platform, so outputs compare byte for byte.
#pragma once

#include <string>
#include <vector>

namespace rbfnav {

/// The shortest text that reads back to exactly v.
std::string format_double(double v);

/// A CSV field (RFC 4180): as it is, or in double quotes (inner quotes
/// doubled) if it holds a comma, a quote or a line break (a sweep axis of
/// map.target values "X,Y").
std::string csv_field(const std::string& text);
/// The fields of one CSV line, quotes undone (the inverse of csv_field).
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace rbfnav
