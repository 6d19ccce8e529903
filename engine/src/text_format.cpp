#include "rbfnav/text_format.hpp"

#include <charconv>

namespace rbfnav {

std::string format_double(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace rbfnav
