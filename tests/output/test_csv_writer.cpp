#include "output/csv_writer.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace shearbox {
namespace {

using test::lines_of;
using test::read_text;
using test::split;
using test::ScratchDir;

TEST(CsvWriter, RoundTripIsBitIdentical) {
  ScratchDir dir;
  const auto path = dir / "t.csv";
  const std::vector<double> values = {0.1,
                                      1.0 / 3.0,
                                      std::numbers::pi,
                                      -0.0,
                                      1e-300,
                                      std::numeric_limits<double>::denorm_min(),
                                      std::numeric_limits<double>::max(),
                                      -2.2250738585072014e-308,
                                      123456789.12345679,
                                      std::nextafter(1.0, 2.0)};
  const std::int64_t big = std::numeric_limits<std::int64_t>::min();
  {
    CsvWriter csv(path, {"k", "value_m", "label", "count"});
    for (std::size_t k = 0; k < values.size(); ++k)
      csv.row({std::int64_t(k), values[k], std::string("shear_2.37mm"), big + std::int64_t(k)});
  }
  const auto lines = lines_of(path);
  ASSERT_EQ(lines.size(), values.size() + 1);
  EXPECT_EQ(lines[0], "k,value_m,label,count");
  for (std::size_t k = 0; k < values.size(); ++k) {
    const auto cells = split(lines[k + 1], ',');
    ASSERT_EQ(cells.size(), 4u) << lines[k + 1];
    EXPECT_EQ(cells[0], std::to_string(k));
    const double back = std::strtod(cells[1].c_str(), nullptr);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(values[k]))
        << cells[1] << " does not read back as " << values[k];
    EXPECT_EQ(cells[2], "shear_2.37mm");
    EXPECT_EQ(std::strtoll(cells[3].c_str(), nullptr, 10), big + std::int64_t(k));
  }
}

// The fewest digits that read back as the same double, not 17 always (docs/outputs.md): the
// files stay short and say 0.1 where 17 digits say 0.10000000000000001.
TEST(CsvWriter, DoublesAreWrittenInTheirShortestExactForm) {
  ScratchDir dir;
  const auto path = dir / "s.csv";
  {
    CsvWriter csv(path, {"a_m", "b_m", "c_m", "d_m", "e_m"});
    csv.row({0.1, 1.0 / 3.0, 2.0, 1e-5, 0.1 + 0.2});
  }
  EXPECT_EQ(read_text(path), "a_m,b_m,c_m,d_m,e_m\n0.1,0.3333333333333333,2,1e-05,0.30000000000000004\n");
}

// What a killed run leaves is what is on disk after each row() returns.
TEST(CsvWriter, EachRowIsOnDiskWhenRowReturns) {
  ScratchDir dir;
  const auto path = dir / "t.csv";
  CsvWriter csv(path, {"a", "b"});
  EXPECT_EQ(read_text(path), "a,b\n");
  csv.row({1.5, std::int64_t{2}});
  EXPECT_EQ(read_text(path), "a,b\n1.5,2\n");
  csv.row(std::vector<CsvValue>{0.25, std::int64_t{-3}});
  EXPECT_EQ(read_text(path), "a,b\n1.5,2\n0.25,-3\n");
}

TEST(CsvWriter, NanIsRefusedNamingFileColumnAndValue) {
  ScratchDir dir;
  const auto path = dir / "series.csv";
  CsvWriter csv(path, {"time_s", "shear_force_N_per_m"});
  csv.row({0.0, 1.0});
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    try {
      csv.row({0.1, bad});
      FAIL() << "a non-finite value was accepted";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("series.csv"), std::string::npos) << what;
      EXPECT_NE(what.find("shear_force_N_per_m"), std::string::npos) << what;
      EXPECT_NE(what.find(std::isnan(bad) ? "nan" : "inf"), std::string::npos) << what;
    }
  }
  EXPECT_EQ(read_text(path), "time_s,shear_force_N_per_m\n0,1\n") << "no part of a refused row";
}

TEST(CsvWriter, WrongValueCountIsRefused) {
  ScratchDir dir;
  const auto path = dir / "t.csv";
  CsvWriter csv(path, {"a", "b", "c"});
  try {
    csv.row({1.0, 2.0});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'c'"), std::string::npos) << e.what();
  }
  try {
    csv.row({1.0, 2.0, 3.0, std::string("extra")});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("extra"), std::string::npos) << e.what();
  }
  EXPECT_THROW(csv.row({1.0, 2.0, std::string("a,b")}), std::runtime_error);
  EXPECT_EQ(read_text(path), "a,b,c\n");
}

TEST(CsvWriter, AppendRepairsTruncatedLastLine) {
  ScratchDir dir;
  const auto path = dir / "t.csv";
  {
    CsvWriter csv(path, {"a", "b"});
    csv.row({1.0, 2.0});
    csv.row({3.0, 4.0});
  }
  // A run killed in the middle of a row (or a crash that lost the tail).
  test::write_text(path, read_text(path) + "5.0000");
  {
    CsvWriter csv(path, {"a", "b"}, CsvMode::append);
    csv.row({5.0, 6.0});
  }
  EXPECT_EQ(read_text(path), "a,b\n1,2\n3,4\n5,6\n");

  // A file that ends cleanly is left as it is.
  {
    CsvWriter csv(path, {"a", "b"}, CsvMode::append);
    csv.row({7.0, 8.0});
  }
  EXPECT_EQ(read_text(path), "a,b\n1,2\n3,4\n5,6\n7,8\n");
}

TEST(CsvWriter, AppendChecksHeader) {
  ScratchDir dir;
  const auto path = dir / "t.csv";
  { CsvWriter csv(path, {"a", "b"}); }
  EXPECT_THROW(CsvWriter(path, {"a", "c"}, CsvMode::append), std::runtime_error);
  EXPECT_EQ(read_text(path), "a,b\n") << "a refused append must not touch the file";
}

TEST(CsvWriter, AppendToMissingOrHeaderlessFileStartsAfresh) {
  ScratchDir dir;
  { CsvWriter csv(dir / "new.csv", {"a"}, CsvMode::append); }
  EXPECT_EQ(read_text(dir / "new.csv"), "a\n");
  test::write_text(dir / "cut.csv", "a,");
  {
    CsvWriter csv(dir / "cut.csv", {"a", "b"}, CsvMode::append);
    csv.row({1.0, 2.0});
  }
  EXPECT_EQ(read_text(dir / "cut.csv"), "a,b\n1,2\n");
}

}  // namespace
}  // namespace shearbox
