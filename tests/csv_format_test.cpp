// Text outputs: doubles that read back exactly, and CSV fields quoted only
// where they must be and split back to what was written.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "rbfnav/base/csv_format.hpp"

namespace rbfnav {
namespace {

TEST(TextFormat, DoublesReadBackExactly) {
  for (const double v : {0.1, 1.0 / 3.0, 250.0, -1e-300, 12345678.901234567})
    EXPECT_EQ(std::stod(format_double(v)), v) << format_double(v);
  EXPECT_EQ(format_double(0.5), "0.5");
  EXPECT_EQ(format_double(3.0), "3");
}

TEST(TextFormat, CsvFieldsQuoteOnlyWhatNeedsIt) {
  EXPECT_EQ(csv_field("0.5"), "0.5");
  EXPECT_EQ(csv_field("50.5,57.5"), "\"50.5,57.5\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  const std::vector<std::string> fields = {"0", "50.5,57.5", "", "a\"b", "last"};
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) line += ',';
    line += csv_field(fields[i]);
  }
  EXPECT_EQ(line, "0,\"50.5,57.5\",,\"a\"\"b\",last");
  EXPECT_EQ(split_csv_line(line), fields);
  EXPECT_EQ(split_csv_line("a,"), (std::vector<std::string>{"a", ""}));
}

}  // namespace
}  // namespace rbfnav
