// Shared by the tests that run the real `hamilton` binary or write files: run it with
// arguments, read and write whole files, make a fresh scratch folder.
#pragma once

#include <doctest/doctest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace hamilton::test {

struct Run {
    int status;       ///< exit status, -1 if killed by a signal
    std::string out;  ///< stdout
    std::string err;  ///< stderr
};

/// Runs HAMILTON_BINARY with a shell command line of arguments.
inline Run run_hamilton(const std::string& args) {
    static int n = 0;
    const std::filesystem::path err = std::filesystem::temp_directory_path() /
                                      ("hamilton-test-err-" + std::to_string(::getpid()) + "-" + std::to_string(n++));
    const std::string cmd = std::string(HAMILTON_BINARY) + " " + args + " 2>" + err.string();
    FILE* p = ::popen(cmd.c_str(), "r");
    REQUIRE(p != nullptr);
    std::string out;
    std::array<char, 4096> buf{};
    for (std::size_t got; (got = std::fread(buf.data(), 1, buf.size(), p)) > 0;) out.append(buf.data(), got);
    const int raw = ::pclose(p);
    std::ifstream e(err);
    std::stringstream es;
    es << e.rdbuf();
    std::filesystem::remove(err);
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, out, es.str()};
}

/// An empty folder of this test process: TMP/hamilton-<prefix>-<pid>/<name>.
inline std::filesystem::path scratch(const std::string& prefix, const std::string& name) {
    const std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("hamilton-" + prefix + "-" + std::to_string(::getpid())) / name;
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void spit(const std::filesystem::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

}  // namespace hamilton::test
