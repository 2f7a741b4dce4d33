#include "master/analysis/csv_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/support/synthetic_run.h"

namespace evosig::analysis {
namespace {

TEST(CsvReader, ReadsColumnsByName) {
  const TempDir dir;
  WriteText(dir.path() / "t.csv", "b,a\n2.5,x\n\n-1e3,y\r\n");
  CsvReader reader(dir.path() / "t.csv", {"a", "b"});
  const std::size_t a = reader.Column("a"), b = reader.Column("b");
  ASSERT_TRUE(reader.Next());
  EXPECT_EQ(reader.Text(a), "x");
  EXPECT_EQ(reader.Number(b), 2.5);
  ASSERT_TRUE(reader.Next());  // the empty line is skipped, the CR stripped
  EXPECT_EQ(reader.Number(b), -1000.0);
  EXPECT_EQ(reader.Text(a), "y");
  EXPECT_EQ(reader.line(), 4u);
  EXPECT_FALSE(reader.Next());
}

// The message of the CsvError thrown by `f`.
template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const CsvError& e) {
    return e.what();
  }
  return "no error";
}

TEST(CsvReader, ErrorsNameFileAndLine) {
  const TempDir dir;
  const auto file = dir.path() / "bad.csv";
  WriteText(file, "n,m\n1,2\n3\n");
  EXPECT_EQ(ErrorOf([&] {
              CsvReader r(file, {});
              while (r.Next()) {
              }
            }),
            file.string() + ":3: 1 fields, the header has 2");
  WriteText(file, "n,m\n1,2\n1.5x,2\n");
  EXPECT_EQ(ErrorOf([&] {
              CsvReader r(file, {});
              while (r.Next()) r.Number(0);
            }),
            file.string() + ":3: column 'n' is not a number: '1.5x'");
  EXPECT_EQ(ErrorOf([&] {
              CsvReader r(file, {});
              while (r.Next()) r.Integer(0);
            }),
            file.string() + ":3: column 'n' is not an integer: '1.5x'");
  EXPECT_EQ(ErrorOf([&] { CsvReader r(file, {"missing"}); }), file.string() + ": no column 'missing' in the header");
  WriteText(file, "");
  EXPECT_EQ(ErrorOf([&] { CsvReader r(file, {}); }), file.string() + ":1: empty file, expected a header line");
  EXPECT_EQ(ErrorOf([&] { CsvReader r(dir.path() / "absent.csv", {}); }),
            (dir.path() / "absent.csv").string() + ": cannot open");
}

}  // namespace
}  // namespace evosig::analysis
