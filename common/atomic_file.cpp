// write_file_atomically: temporary file, fsync, rename.
#include "common/atomic_file.h"

#include "common/error.h"
#include "common/interrupt.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace hamilton {

namespace fs = std::filesystem;

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write, Folders folders) {
    const fs::path target = fs::absolute(path).lexically_normal();
    if (target.filename().empty()) throw SystemError(path.string() + ": not a file name");
    std::error_code ec;
    if (fs::is_directory(target, ec)) throw SystemError(path.string() + " is a directory");
    const fs::path dir = target.parent_path();
    if (folders == Folders::create) {
        fs::create_directories(dir, ec);
        if (ec) throw SystemError("cannot create " + dir.string() + ": " + ec.message());
    }

    std::string tmpl = (dir / ("." + target.filename().string() + ".hamilton-XXXXXX")).string();
    std::vector<char> buf(tmpl.begin(), tmpl.end());
    buf.push_back('\0');
    const int fd = ::mkstemp(buf.data());
    if (fd < 0) throw SystemError("cannot create a temporary file in " + dir.string() + ": " + std::strerror(errno));
    const std::string tmp(buf.data());
    const OnInterrupt remove_tmp([tmp] { ::unlink(tmp.c_str()); });  // after a rename, nothing to remove
    const auto fail = [&](const std::string& what, int err) {
        ::unlink(tmp.c_str());
        throw SystemError(what + (err ? std::string(": ") + std::strerror(err) : std::string()));
    };
    // mkstemp makes 0600; an output is an ordinary file (0666 less the umask)
    const mode_t mask = ::umask(0);
    ::umask(mask);
    if (::fchmod(fd, 0666 & ~mask) != 0) {
        const int err = errno;
        ::close(fd);
        fail("cannot set the mode of " + tmp, err);
    }
    ::close(fd);
    try {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        write(out);
        out.flush();
        if (!out) throw SystemError("cannot write " + path.string() + " (disk full?)");
    } catch (...) {
        ::unlink(tmp.c_str());  // whatever stopped the writer, no temporary file stays behind
        throw;
    }
    // on disk before the rename makes it visible: a crash leaves the old file or the new one
    const int sync_fd = ::open(tmp.c_str(), O_RDONLY);
    if (sync_fd < 0 || ::fsync(sync_fd) != 0) {
        const int err = errno;
        if (sync_fd >= 0) ::close(sync_fd);
        fail("cannot write " + path.string(), err);
    }
    ::close(sync_fd);
    if (std::rename(tmp.c_str(), target.c_str()) != 0) fail("cannot write " + path.string(), errno);
}

void write_file_atomically(const fs::path& path, const std::string& content, Folders folders) {
    write_file_atomically(
        path, [&](std::ostream& out) { out.write(content.data(), static_cast<std::streamsize>(content.size())); }, folders);
}

}  // namespace hamilton
