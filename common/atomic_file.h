// The one way hamilton writes a file: whole or not at all, and on disk before it is announced.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>

namespace hamilton {

/// Writes `path` so that it appears complete or not at all: the folders on the way are
/// created if missing, the content goes to a temporary file beside the target (mode 0666
/// less the umask), is flushed to disk (fsync), and the temporary file is renamed over the
/// target. Throws std::runtime_error with a one-line message naming the path (a directory,
/// an uncreatable folder, a full disk); no temporary file is left behind either way.
/// With Folders::must_exist a missing folder is that error instead: a staging folder
/// removed on an interrupt is not made again by a late write.
enum class Folders { create, must_exist };
void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write,
                           Folders folders = Folders::create);
void write_file_atomically(const std::filesystem::path& path, const std::string& content, Folders folders = Folders::create);

}  // namespace hamilton
