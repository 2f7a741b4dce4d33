// Output files appear whole or not at all: a crash (or a report rebuilt while another reads it)
// never leaves half a table.
#pragma once

#include <filesystem>
#include <string_view>

namespace evosig::analysis {

// Writes `content` to `path`.tmp, flushes and closes it, then renames it over `path`. Creates the
// parent directory. Throws std::runtime_error naming the file on any I/O failure.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

}  // namespace evosig::analysis
