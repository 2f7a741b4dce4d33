// The master's console (stderr): log lines and, on a terminal, one progress line kept below them and
// rewritten in place. Elsewhere (a batch job's output file) it holds only log lines.
#pragma once

#include <spdlog/details/log_msg.h>
#include <spdlog/sinks/base_sink.h>

#include <mutex>
#include <string>

namespace evosig::run {

class ConsoleSink : public spdlog::sinks::base_sink<std::mutex> {
 public:
  // `terminal`: whether stderr is one (progress lines are shown only then).
  explicit ConsoleSink(bool terminal) : terminal_(terminal) {}
  bool terminal() const { return terminal_; }
  // Replaces the progress line (no-op off a terminal); an empty line removes it.
  void ShowProgress(const std::string& line);

 protected:
  void sink_it_(const spdlog::details::log_msg& message) override;
  void flush_() override;

 private:
  void Clear();
  bool terminal_;
  std::string progress_;
};

}  // namespace evosig::run
