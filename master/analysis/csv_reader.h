// Streaming reader of the result CSVs: a header line of column names, then comma-separated rows
// without quoting. Streaming because signature.csv holds two 2004-bit gaits per mutant (hundreds of
// MB at the paper's scale) that the statistics never need.
#pragma once

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace evosig::analysis {

// Every problem in a CSV, with the file and the 1-based line in the message.
class CsvError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CsvReader {
 public:
  // Opens the file and reads its header; throws CsvError if it cannot be opened, is empty, or
  // lacks one of `required_columns`.
  CsvReader(std::filesystem::path path, std::initializer_list<std::string_view> required_columns);

  // Advances to the next non-empty line; false at the end. Throws CsvError if the line's field
  // count differs from the header's.
  bool Next();

  std::size_t Column(std::string_view name) const;  // index in the header; CsvError if absent
  std::string_view Text(std::size_t column) const;
  double Number(std::size_t column) const;      // CsvError unless the whole field is a number
  long long Integer(std::size_t column) const;  // CsvError unless the whole field is an integer

  std::size_t line() const { return line_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  [[noreturn]] void Fail(const std::string& what) const;

  std::filesystem::path path_;
  std::ifstream in_;
  std::vector<std::string> header_;
  std::string current_;
  std::vector<std::string_view> fields_;
  std::size_t line_ = 0;
};

}  // namespace evosig::analysis
