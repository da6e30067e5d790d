// latexmk runs in parallel worker threads; each run is a spawned process in the output directory.
#include "generator/pdf.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace hamilton {

namespace fs = std::filesystem;

namespace {

/// The executable `name` on PATH, or "".
std::string find_on_path(const std::string& name) {
    const char* path = std::getenv("PATH");
    if (!path) return "";
    std::stringstream ss(path);
    std::string d;
    while (std::getline(ss, d, ':')) {
        if (d.empty()) continue;
        const fs::path p = fs::path(d) / name;
        if (::access(p.c_str(), X_OK) == 0) return p.string();
    }
    return "";
}

}  // namespace

std::string find_latexmk() { return find_on_path("latexmk"); }

namespace {

constexpr int kTimeoutSeconds = 600;

/// Runs argv in `dir` with stdin/stdout/stderr on /dev/null; the exit status, or -1.
int run(const std::string& exe, const std::vector<std::string>& args, const fs::path& dir) {
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addchdir_np(&fa, dir.c_str());
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(exe.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);  // its own group, so a timeout ends pdflatex too
    posix_spawnattr_setpgroup(&attr, 0);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, exe.c_str(), &fa, &attr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    posix_spawnattr_destroy(&attr);
    if (rc != 0) return -1;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kTimeoutSeconds);
    int status = 0;
    for (;;) {
        const pid_t r = ::waitpid(pid, &status, WNOHANG);
        if (r == pid) break;
        if (r < 0) return -1;
        if (std::chrono::steady_clock::now() > deadline) {
            ::kill(-pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            return -2;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(40));
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string first_error(const fs::path& log) {
    std::ifstream in(log);
    std::string line, error;
    while (std::getline(in, line)) {
        if (error.empty()) {
            if (!line.empty() && line[0] == '!') error = line;
            continue;
        }
        // TeX follows the error with "l.42 <the line so far>": say where it was
        if (line.size() > 2 && line[0] == 'l' && line[1] == '.' && std::isdigit(static_cast<unsigned char>(line[2]))) {
            const std::size_t end = line.find_first_not_of("0123456789", 2);
            return error + " (line " + line.substr(2, end - 2) + ")";
        }
    }
    return error;
}

std::string file_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// The number of the exercise whose text holds line `line` of the .tex ("" before the first).
std::string exercise_at(const std::string& tex, long line) {
    static const std::string heading = "\\exerciseheading{";
    std::string number;
    long at = 1;
    std::size_t pos = 0;
    while (pos < tex.size() && at <= line) {
        const std::size_t end = std::min(tex.find('\n', pos), tex.size());
        if (tex.compare(pos, heading.size(), heading) == 0) {
            const std::size_t close = tex.find('}', pos);
            if (close != std::string::npos && close < end) number = tex.substr(pos + heading.size(), close - pos - heading.size());
        }
        pos = end + 1;
        ++at;
    }
    return number;
}

std::string stem(const std::string& tex) {
    const auto dot = tex.rfind('.');
    return dot == std::string::npos ? tex : tex.substr(0, dot);
}

}  // namespace

std::vector<std::string> overfull_lines(const std::string& log, const std::string& tex) {
    // pdflatex writes "Overfull \hbox (81.2pt too wide) in paragraph at lines 120--125"
    // or "... detected at line 130" (an alignment row)
    static const std::string overfull = "Overfull \\hbox (";
    std::vector<std::string> out;
    std::istringstream in(log);
    std::string l;
    while (std::getline(in, l)) {
        if (l.rfind(overfull, 0) != 0) continue;
        const double pt = std::strtod(l.c_str() + overfull.size(), nullptr);
        if (pt <= kOverfullReportPt) continue;
        long line = 0;
        const std::size_t at = l.find("line");
        if (at != std::string::npos) {
            const std::size_t digits = l.find_first_of("0123456789", at);
            if (digits != std::string::npos) line = std::strtol(l.c_str() + digits, nullptr, 10);
        }
        std::ostringstream msg;
        const std::string exercise = line > 0 ? exercise_at(tex, line) : "";
        if (!exercise.empty()) msg << "exercise " << exercise << ": ";
        msg << "a line " << l.substr(overfull.size(), l.find("pt") - overfull.size()) << "pt too wide";
        if (line > 0) msg << " (line " << line << ")";
        out.push_back(msg.str());
    }
    return out;
}

PdfReport build_pdfs(const fs::path& dir, const std::vector<std::string>& tex_files, unsigned jobs) {
    const std::string latexmk = find_latexmk();
    if (latexmk.empty())
        throw std::runtime_error("--pdf needs latexmk, which is not on PATH (Debian: apt install latexmk texlive-latex-extra)");
    if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
    jobs = std::min<unsigned>(jobs, static_cast<unsigned>(std::max<std::size_t>(1, tex_files.size())));

    const bool tty = ::isatty(2) != 0;
    std::vector<int> ok(tex_files.size(), 0);
    std::vector<std::string> errors(tex_files.size());
    std::vector<std::vector<std::string>> overfull(tex_files.size());
    std::atomic<std::size_t> next{0};
    std::size_t done = 0;
    std::mutex mu;

    auto worker = [&] {
        for (;;) {
            const std::size_t k = next++;
            if (k >= tex_files.size()) return;
            const std::string& tex = tex_files[k];
            const int rc = run(latexmk, {"-pdf", "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape",
                                         "-silent", tex},
                               dir);
            const fs::path pdf = dir / (stem(tex) + ".pdf");
            std::error_code ec;
            if (rc == 0 && fs::exists(pdf, ec)) {
                ok[k] = 1;
                overfull[k] = overfull_lines(file_text(dir / (stem(tex) + ".log")), file_text(dir / tex));
                run(latexmk, {"-c", "-silent", tex}, dir);
            } else {
                std::string err = first_error(dir / (stem(tex) + ".log"));
                if (err.empty())
                    err = rc == -2   ? "latexmk took longer than " + std::to_string(kTimeoutSeconds) + " s and was stopped"
                          : rc == -1 ? "latexmk could not be run"
                                     : "latexmk failed (exit " + std::to_string(rc) + ") without a LaTeX error in the log";
                errors[k] = err;
                fs::remove(pdf, ec);  // never leave a PDF that does not match its .tex
            }
            std::lock_guard<std::mutex> lock(mu);
            ++done;
            if (tty) {
                std::cerr << "\r[" << done << "/" << tex_files.size() << "] " << stem(tex) << ".pdf\x1b[K" << std::flush;
                if (done == tex_files.size()) std::cerr << "\n";
            }
        }
    };
    std::vector<std::thread> threads;
    for (unsigned t = 0; t < jobs; ++t) threads.emplace_back(worker);
    for (auto& t : threads) t.join();

    PdfReport report;
    for (std::size_t k = 0; k < tex_files.size(); ++k) {
        if (ok[k]) report.built.push_back(stem(tex_files[k]) + ".pdf");
        else report.failures.push_back({tex_files[k], errors[k]});
        for (const std::string& w : overfull[k]) report.warnings.push_back({tex_files[k], w});
    }
    return report;
}

std::string build_pdf_single_pass(const fs::path& dir, const std::string& tex) {
    const std::string pdflatex = find_on_path("pdflatex");
    if (pdflatex.empty()) return "pdflatex is not on PATH (Debian: apt install texlive-latex-base)";
    const int rc = run(pdflatex, {"-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape", tex}, dir);
    const fs::path pdf = dir / (stem(tex) + ".pdf");
    std::error_code ec;
    std::string error;
    if (rc != 0 || !fs::exists(pdf, ec)) {
        error = first_error(dir / (stem(tex) + ".log"));
        if (error.empty()) error = rc == -2 ? "pdflatex took too long and was stopped" : "pdflatex failed without a LaTeX error in the log";
        fs::remove(pdf, ec);  // never a PDF that does not match its .tex
    }
    for (const char* ext : {".aux", ".log"}) fs::remove(dir / (stem(tex) + ext), ec);
    return error;
}

}  // namespace hamilton
