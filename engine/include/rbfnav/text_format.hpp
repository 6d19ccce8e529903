// Number formatting for every text output: the shortest text that reads
// back to the same double (std::to_chars), the same on every run and
// platform, so outputs compare byte for byte.
#pragma once

#include <string>

namespace rbfnav {

/// The shortest text that reads back to exactly v.
std::string format_double(double v);

}  // namespace rbfnav
