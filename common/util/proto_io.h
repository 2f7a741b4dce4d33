// Reading and writing protobuf messages as JSON (genomes, results) and text format (configs),
// with errors that name the file and what was wrong.
#pragma once

#include <google/protobuf/message.h>

#include <stdexcept>
#include <string>

namespace evosig::util {

class ProtoIoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string ToJson(const google::protobuf::Message& message, bool multiline = true);
void ParseJson(const std::string& json, google::protobuf::Message& message, const std::string& what);
void ParseText(const std::string& text, google::protobuf::Message& message, const std::string& what);
std::string ReadWholeFile(const std::string& path);

template <typename M>
M ReadJsonFile(const std::string& path) {
  M message;
  ParseJson(ReadWholeFile(path), message, path);
  return message;
}
template <typename M>
M ReadTextFile(const std::string& path) {
  M message;
  ParseText(ReadWholeFile(path), message, path);
  return message;
}
void WriteJsonFile(const std::string& path, const google::protobuf::Message& message);

}  // namespace evosig::util
