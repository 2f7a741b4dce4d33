#include "master/analysis/result_schema.h"

namespace evosig::schema {

std::string HeaderLine(const Table& table) {
  std::string line;
  for (const auto column : table.columns) {
    if (!line.empty()) line += ',';
    line += column;
  }
  return line;
}

std::string SchemaJson() {
  // Names are plain identifiers and file names: nothing to escape.
  std::string json = "{\n";
  for (std::size_t t = 0; t < std::size(kTables); ++t) {
    json += "  \"" + std::string(kTables[t]->file) + "\": [";
    for (std::size_t c = 0; c < kTables[t]->columns.size(); ++c)
      json += (c ? ", \"" : "\"") + std::string(kTables[t]->columns[c]) + "\"";
    json += t + 1 < std::size(kTables) ? "],\n" : "]\n";
  }
  return json + "}\n";
}

}  // namespace evosig::schema
