// Durable atomic replacement of a file: write a temporary file in the same directory, fsync it,
// rename it over the target, fsync the directory. A crash leaves either the old or the new file,
// never half of one (write to a temporary file, fsync, rename, fsync the directory).
#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

namespace evosig {

// Creates the parent directory if needed. Throws std::runtime_error naming the file on failure.
// `before_rename`, when given, runs between the fsync and the rename (a test hook).
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content,
                         const std::function<void()>& before_rename = {});

// fsync of a directory, so a rename or an unlink in it is durable.
void SyncDirectory(const std::filesystem::path& dir);

}  // namespace evosig
