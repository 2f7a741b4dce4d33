#include "master/analysis/result_schema.h"

#include "common/genome/encoding.h"

namespace evosig::analysis::schema {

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
    json += "],\n";
  }
  // The encodings the tables may name, in the order and with the labels the report shows them.
  json += "  \"" + std::string(kEncodingsKey) + "\": [";
  const auto encodings = genome::RegisteredEncodings();
  for (std::size_t i = 0; i < encodings.size(); ++i)
    json += (i ? ", " : "") + std::string("{\"name\": \"") + std::string(encodings[i]->name) + "\", \"label\": \"" +
            std::string(encodings[i]->label.empty() ? encodings[i]->name : encodings[i]->label) + "\"}";
  return json + "]\n}\n";
}

}  // namespace evosig::analysis::schema
