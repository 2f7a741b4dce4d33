#include "master/run/console_sink.h"

#include <cstdio>

namespace evosig::run {

void ConsoleSink::Clear() {
  if (!progress_.empty()) std::fputs("\r\033[K", stderr);  // carriage return, erase to the end of the line
}

void ConsoleSink::ShowProgress(const std::string& line) {
  if (!terminal_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  Clear();
  progress_ = line;
  std::fputs(progress_.c_str(), stderr);
  std::fflush(stderr);
}

void ConsoleSink::sink_it_(const spdlog::details::log_msg& message) {
  spdlog::memory_buf_t formatted;
  formatter_->format(message, formatted);
  Clear();
  std::fwrite(formatted.data(), 1, formatted.size(), stderr);
  if (!progress_.empty()) std::fputs(progress_.c_str(), stderr);
  std::fflush(stderr);
}

void ConsoleSink::flush_() { std::fflush(stderr); }

}  // namespace evosig::run
