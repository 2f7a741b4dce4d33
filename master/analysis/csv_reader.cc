#include "master/analysis/csv_reader.h"

#include <fmt/format.h>

#include <charconv>

namespace evosig::analysis {
namespace {

std::vector<std::string_view> Split(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.push_back(line.substr(start));
      return fields;
    }
    fields.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

void StripCarriageReturn(std::string& line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
}

}  // namespace

CsvReader::CsvReader(std::filesystem::path path, std::initializer_list<std::string_view> required_columns)
    : path_(std::move(path)), in_(path_) {
  if (!in_) throw CsvError(fmt::format("{}: cannot open", path_.string()));
  ++line_;
  if (!std::getline(in_, current_)) Fail("empty file, expected a header line");
  StripCarriageReturn(current_);
  for (std::string_view name : Split(current_)) header_.emplace_back(name);
  for (std::string_view name : required_columns) Column(name);
}

bool CsvReader::Next() {
  while (std::getline(in_, current_)) {
    ++line_;
    StripCarriageReturn(current_);
    if (current_.empty()) continue;
    fields_ = Split(current_);
    if (fields_.size() != header_.size())
      Fail(fmt::format("{} fields, the header has {}", fields_.size(), header_.size()));
    return true;
  }
  fields_.clear();
  return false;
}

std::size_t CsvReader::Column(std::string_view name) const {
  for (std::size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name) return i;
  throw CsvError(fmt::format("{}: no column '{}' in the header", path_.string(), name));
}

std::string_view CsvReader::Text(std::size_t column) const { return fields_.at(column); }

double CsvReader::Number(std::size_t column) const {
  const std::string_view text = Text(column);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    Fail(fmt::format("column '{}' is not a number: '{}'", header_[column], text));
  return value;
}

long long CsvReader::Integer(std::size_t column) const {
  const std::string_view text = Text(column);
  long long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    Fail(fmt::format("column '{}' is not an integer: '{}'", header_[column], text));
  return value;
}

void CsvReader::Fail(const std::string& what) const {
  throw CsvError(fmt::format("{}:{}: {}", path_.string(), line_, what));
}

}  // namespace evosig::analysis
