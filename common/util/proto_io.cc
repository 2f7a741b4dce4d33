#include "common/util/proto_io.h"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>
#include <google/protobuf/util/json_util.h>

#include <fstream>
#include <sstream>

#include "common/util/atomic_file.h"
#include "common/util/disk_full.h"

namespace evosig::util {

std::string ToJson(const google::protobuf::Message& message, bool multiline) {
  google::protobuf::util::JsonPrintOptions options;
  options.add_whitespace = multiline;
  options.always_print_primitive_fields = true;
  options.preserve_proto_field_names = true;
  std::string out;
  auto status = google::protobuf::util::MessageToJsonString(message, &out, options);
  if (!status.ok()) throw ProtoIoError("cannot print " + message.GetTypeName() + " as JSON: " + status.ToString());
  return out;
}

void ParseJson(const std::string& json, google::protobuf::Message& message, const std::string& what) {
  google::protobuf::util::JsonParseOptions options;
  auto status = google::protobuf::util::JsonStringToMessage(json, &message, options);
  if (!status.ok())
    throw ProtoIoError(what + ": not a valid " + message.GetTypeName() + " in JSON: " + std::string(status.message()));
}

namespace {
// Collects the parser's messages with their line and column.
class ErrorCollector : public google::protobuf::io::ErrorCollector {
 public:
  void AddError(int line, int column, const std::string& message) override {
    if (text.empty())
      text = "line " + std::to_string(line + 1) + ", column " + std::to_string(column + 1) + ": " + message;
  }
  std::string text;
};
}  // namespace

void ParseText(const std::string& text, google::protobuf::Message& message, const std::string& what) {
  google::protobuf::TextFormat::Parser parser;
  ErrorCollector errors;
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(text, &message))
    throw ProtoIoError(what + ": not a valid " + message.GetTypeName() + ": " + errors.text);
}

std::string ReadWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ProtoIoError("cannot open " + path);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

void WriteJsonFile(const std::string& path, const google::protobuf::Message& message) {
  // Atomic and durable: a champion or recovered individual is never left half written (a full
  // disk raises DiskFull and leaves any earlier file whole).
  try {
    WriteFileAtomically(path, ToJson(message) + "\n");
  } catch (const DiskFull&) {
    throw;
  } catch (const std::exception& e) {
    throw ProtoIoError(e.what());
  }
}

}  // namespace evosig::util
