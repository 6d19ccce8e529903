// Outputs are written to a temporary name beside the target and renamed into
// place, so a reader (or a crash) never sees a half-written file under the
// final name.
#pragma once

#include <string>

namespace rbfnav {

/// Writes `content` to `path` atomically (same directory, then rename).
/// The folder must exist (it is not created); the bytes are written as they
/// are. Throws std::runtime_error naming the path on failure.
void write_file_atomic(const std::string& path, const std::string& content);

/// Removes what interrupted writes left in `dir` (files named
/// NAME.tmp-PID, not in subfolders); returns how many. For a folder one
/// process writes at a time (a run's), at its start.
int remove_interrupted_writes(const std::string& dir);

/// Reads a whole file, bytes as they are (binary); throws InputError naming
/// the path if it cannot.
std::string read_file(const std::string& path);

}  // namespace rbfnav
