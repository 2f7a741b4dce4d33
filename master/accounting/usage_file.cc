#include "master/accounting/usage_file.h"

#include <google/protobuf/text_format.h>
#include <sys/resource.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/util/atomic_file.h"

namespace evosig::accounting {

namespace {
double Seconds(const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); }
}  // namespace

double ReapedChildrenCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  return Seconds(usage.ru_utime) + Seconds(usage.ru_stime);
}

std::uint64_t PeakResidentBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::uint64_t>(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

void WriteUsage(const std::filesystem::path& run_dir, const v1::RunUsage& usage) {
  std::string text;
  google::protobuf::TextFormat::PrintToString(usage, &text);
  util::WriteFileAtomically(run_dir / kUsageFileName, "# evosig run usage (proto/usage.proto)\n" + text);
}

v1::RunUsage ReadUsage(const std::filesystem::path& run_dir) {
  const auto path = run_dir / kUsageFileName;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("no " + path.string() + " (written when a run's master ends)");
  std::stringstream text;
  text << in.rdbuf();
  v1::RunUsage usage;
  if (!google::protobuf::TextFormat::ParseFromString(text.str(), &usage))
    throw std::runtime_error(path.string() + " is not a RunUsage in protobuf text format");
  return usage;
}

}  // namespace evosig::accounting
