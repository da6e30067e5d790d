// pdflatex in parallel worker threads; each run a spawned process in the build folder, the preamble precompiled once.
#include "generator/pdf.h"

#include "common/error.h"
#include "generator/shared_pictures.h"

#include "common/interrupt.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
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

std::string find_pdflatex() { return find_on_path("pdflatex"); }

namespace {

constexpr int kTimeoutSeconds = 600;
/// Pages held before they are shipped (kOnePassTex): about 10,000 words of TeX's memory
/// each (5,000,000 in TeX Live), so a long document stays far from its end.
constexpr int kHeldPages = 150;
constexpr const char* kOnePassFile = "hamilton-onepass.tex";
/// Loaded before each document's preamble (in its format, or on the command line): the
/// pages are held as boxes until the end of the document, when its last page is known, and
/// only then get their heads and feet and are shipped, so that "Page 3 of \pageref{LastPage}"
/// is right in the first pass. \pageref{LastPage} in the body (typeset before the end) still
/// needs the .aux of a pass before: every reference goes through \@setref, which notes it,
/// and then the label is left as read, so that LaTeX's own check asks for a rerun when it
/// changed. Past kHeldPages pages (TeX's memory), or when a package (hyperref) has replaced
/// the kernel's references, the pages go out as they come, as without it. Holding a page is
/// a "dead cycle" of the output routine, and so is each longtable's start, so LaTeX's limit
/// of 100 in a row is raised (an answer table of 300 students passed it).
constexpr const char* kOnePassTex = R"TEX(\makeatletter
\maxdeadcycles=10000 % a held page is an output cycle that ships nothing: 100 in a row stopped TeX
\newcount\hamilton@held \newcount\hamilton@k
\newif\ifhamilton@replaying \newif\ifhamilton@bodyref
\def\hamilton@LastPage{LastPage}
\let\hamilton@kernelpageref\@kernel@pageref
\let\hamilton@setref\@setref
\def\hamilton@noteref#1{%
  \ifhamilton@replaying\else
    \edef\hamilton@ref{#1}\ifx\hamilton@ref\hamilton@LastPage\global\hamilton@bodyreftrue\fi
  \fi}
\def\hamilton@hold{%
  \global\advance\hamilton@held\@ne
  \ifcsname hamilton@page\the\hamilton@held\endcsname\else
    {\let\wlog\@gobble\expandafter\newbox\csname hamilton@page\the\hamilton@held\endcsname}\fi
  \global\expandafter\setbox\csname hamilton@page\the\hamilton@held\endcsname\box\@outputbox
  \expandafter\xdef\csname hamilton@state\the\hamilton@held\endcsname{%
    \global\c@page=\the\c@page\relax
    \if@specialpage\global\noexpand\@specialpagetrue
      \gdef\noexpand\@specialstyle{\@specialstyle}\else\global\noexpand\@specialpagefalse\fi
    \def\noexpand\hamilton@topmark{\unexpanded\expandafter{\topmark}}%
    \def\noexpand\hamilton@firstmark{\unexpanded\expandafter{\firstmark}}%
    \def\noexpand\hamilton@botmark{\unexpanded\expandafter{\botmark}}}%
  \xdef\hamilton@lastthepage{\thepage}%
  \global\@specialpagefalse
  \global\@colht\textheight
  \stepcounter{page}%
  \let\firstmark\botmark
  \ifnum\hamilton@held=@HELD@\relax \hamilton@ship \global\let\@outputpage\hamilton@outputpage \fi}
\def\hamilton@ship{%
  \begingroup
  \global\hamilton@replayingtrue
  \edef\hamilton@after{\the\c@page}%
  \hamilton@k\z@
  \loop\ifnum\hamilton@k<\hamilton@held
    \advance\hamilton@k\@ne
    \begingroup
      \csname hamilton@state\the\hamilton@k\endcsname
      \let\topmark\hamilton@topmark \let\firstmark\hamilton@firstmark \let\botmark\hamilton@botmark
      \setbox\@outputbox\box\csname hamilton@page\the\hamilton@k\endcsname
      \hamilton@outputpage
    \endgroup
  \repeat
  \global\hamilton@held\z@
  \global\c@page\hamilton@after\relax
  \global\hamilton@replayingfalse
  \endgroup}
\def\hamilton@begin{%
  \ifx\@kernel@pageref\hamilton@kernelpageref\ifx\@setref\hamilton@setref
    \let\hamilton@outputpage\@outputpage
    \let\@outputpage\hamilton@hold
    \def\@setref##1##2##3{\hamilton@noteref{##3}\hamilton@setref##1##2{##3}}%
  \fi\fi}
\def\hamilton@end{%
  \ifx\@outputpage\hamilton@hold
    \let\hamilton@found\@empty
    \ifcsname r@LastPage\endcsname\expandafter\ifx\csname r@LastPage\endcsname\relax\else
      \edef\hamilton@found{\expandafter\@secondoftwo\r@LastPage}\fi\fi
    \ifcsname r@LastPage\endcsname\expandafter\let\expandafter\hamilton@read\csname r@LastPage\endcsname
    \else\let\hamilton@read\relax\fi
    \ifdefined\hamilton@lastthepage\ifx\hamilton@found\hamilton@lastthepage\else
      \expandafter\gdef\expandafter\r@LastPage\expandafter{\expandafter{\expandafter}\expandafter{\hamilton@lastthepage}}%
    \fi\fi
    \hamilton@ship
    \global\let\@outputpage\hamilton@outputpage
    \ifhamilton@bodyref\global\expandafter\let\csname r@LastPage\endcsname\hamilton@read\fi
  \fi}
\AddToHook{begindocument/end}{\hamilton@begin}
\AddToHook{enddocument/afterlastpage}{\hamilton@end}
\makeatother
)TEX";

/// latexmk's own limit is 5; a document that still asks after 4 passes never settles.
constexpr int kMaxPasses = 4;

/// The environment of a TeX run: ours, with the log's lines left unwrapped (TeX breaks
/// them at 79 characters by default, which would cut warnings in two).
std::vector<std::string> tex_environment() {
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e)
        if (std::strncmp(*e, "max_print_line=", 15) != 0) env.emplace_back(*e);
    env.emplace_back("max_print_line=100000");
    return env;
}

/// Runs argv in `dir` with stdin/stdout/stderr on /dev/null; the exit status, -1 when it
/// could not run, -2 when stopped after kTimeoutSeconds.
int run(const std::string& exe, const std::vector<std::string>& args, const fs::path& dir) {
    static const std::vector<std::string> env_strings = tex_environment();
    std::vector<char*> envp;
    for (const std::string& e : env_strings) envp.push_back(const_cast<char*>(e.c_str()));
    envp.push_back(nullptr);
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
    // its own group, so that a timeout or an interrupt ends all of it; no signal blocked,
    // whatever this process blocks (stop_cleanly_on_interrupt)
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK);
    posix_spawnattr_setpgroup(&attr, 0);
    sigset_t none;
    sigemptyset(&none);
    posix_spawnattr_setsigmask(&attr, &none);
    pid_t pid = 0;
    int rc = -1;
    std::optional<OnInterrupt> stop_child;
    {
        // an interrupt waits until the child is started and known, so none is left running
        const InterruptDeferred starting;
        if (!interrupted()) rc = posix_spawn(&pid, exe.c_str(), &fa, &attr, argv.data(), envp.data());
        if (rc == 0) stop_child.emplace([pid] { ::kill(-pid, SIGKILL); });
    }
    posix_spawn_file_actions_destroy(&fa);
    posix_spawnattr_destroy(&attr);
    if (rc != 0) return -1;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kTimeoutSeconds);
    int status = 0;
    for (auto wait = std::chrono::milliseconds(2);; wait = std::min(wait * 2, std::chrono::milliseconds(20))) {
        const pid_t r = ::waitpid(pid, &status, WNOHANG);
        if (r == pid) break;
        if (r < 0) return -1;
        if (std::chrono::steady_clock::now() > deadline) {
            ::kill(-pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            return -2;
        }
        std::this_thread::sleep_for(wait);
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string file_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void write_text(const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw SystemError("cannot write " + p.string());
}

std::string first_error(const std::string& log) {
    std::istringstream in(log);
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

/// The first line number after `word` in `text` ("lines 120--125" → 120), or 0.
long number_after(const std::string& text, const std::string& word) {
    const std::size_t at = text.rfind(word);
    if (at == std::string::npos) return 0;
    const std::size_t digits = text.find_first_of("0123456789", at + word.size());
    if (digits == std::string::npos || digits > at + word.size() + 2) return 0;
    return std::strtol(text.c_str() + digits, nullptr, 10);
}

/// "exercise 3: " for line `line` of the .tex, or "".
std::string exercise_prefix(const std::string& tex, long line) {
    const std::string exercise = line > 0 ? exercise_at(tex, line) : "";
    return exercise.empty() ? "" : "exercise " + exercise + ": ";
}

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

/// A warning's first line: "LaTeX Warning: …", "LaTeX Font Warning: …", "Package x Warning: …",
/// "Class x Warning: …", "pdfTeX warning …".
bool is_warning_line(const std::string& l) {
    if (starts_with(l, "LaTeX Warning:") || starts_with(l, "LaTeX Font Warning:") || starts_with(l, "pdfTeX warning"))
        return true;
    if (starts_with(l, "Package ") || starts_with(l, "Class ")) {
        const std::size_t w = l.find(" Warning: ");
        return w != std::string::npos && l.find(' ', l.find(' ') + 1) == w;  // "Package name Warning: "
    }
    return false;
}

}  // namespace

std::vector<std::string> log_warnings(const std::string& log, const std::string& tex) {
    // pdflatex writes "Overfull \hbox (81.2pt too wide) in paragraph at lines 120--125"
    // or "... detected at line 130" (an alignment row), "Overfull \vbox (3.0pt too high) has
    // occurred while \output is active", and warnings that go on over lines beginning
    // "(package)" and end with "on input line 42."
    std::vector<std::string> out;
    std::vector<std::string> lines;
    {
        std::istringstream in(log);
        for (std::string l; std::getline(in, l);) lines.push_back(l);
    }
    for (std::size_t k = 0; k < lines.size(); ++k) {
        const std::string& l = lines[k];
        for (const char* box : {"Overfull \\hbox (", "Overfull \\vbox ("}) {
            if (!starts_with(l, box)) continue;
            const std::size_t n = std::strlen(box);
            const double pt = std::strtod(l.c_str() + n, nullptr);
            if (pt <= kOverfullReportPt) continue;
            const long line = std::max(number_after(l, "lines"), number_after(l, "line"));
            const bool h = box[10] == 'h';
            std::ostringstream msg;
            // TeX writes 2.58301pt; a tenth of a point says enough
            msg << exercise_prefix(tex, line) << (h ? "a line " : "a page ") << std::fixed << std::setprecision(1) << pt
                << (h ? "pt too wide" : "pt too high");
            if (line > 0) msg << " (line " << line << ")";
            out.push_back(msg.str());
        }
        for (const char* box : {"Underfull \\hbox (badness ", "Underfull \\vbox (badness "}) {
            if (!starts_with(l, box)) continue;
            const long badness = std::strtol(l.c_str() + std::strlen(box), nullptr, 10);
            const long line = std::max(number_after(l, "lines"), number_after(l, "line"));
            const bool h = box[11] == 'h';
            std::string msg = exercise_prefix(tex, line) + (h ? "a line underfull" : "a page underfull") +
                              " (badness " + std::to_string(badness) + ")";
            if (line > 0) msg += " (line " + std::to_string(line) + ")";
            out.push_back(std::move(msg));
        }
        if (!is_warning_line(l)) continue;
        std::string msg = l;
        // the continuation lines: "(hyperref)                Rerun …"
        while (k + 1 < lines.size() && starts_with(lines[k + 1], "(") && lines[k + 1].find(")  ") != std::string::npos) {
            const std::string& c = lines[++k];
            msg += " " + c.substr(c.find_first_not_of(' ', c.find(')') + 1));
        }
        long line = number_after(msg, "input line");
        if (line > 0) {
            // "…undefined on input line 42." → "…undefined (line 42)"
            const std::size_t on = msg.rfind(" on input line");
            msg = msg.substr(0, on) + " (line " + std::to_string(line) + ")";
        }
        out.push_back(exercise_prefix(tex, line) + msg);
    }
    return out;
}

std::vector<std::string> overfull_lines(const std::string& log, const std::string& tex) {
    std::vector<std::string> out;
    for (std::string& w : log_warnings(log, tex))
        if (w.find("pt too wide") != std::string::npos && w.find("Warning") == std::string::npos) out.push_back(std::move(w));
    return out;
}

bool log_asks_rerun(const std::string& log) {
    std::istringstream in(log);
    for (std::string l; std::getline(in, l);) {
        if (l.find("Rerun") == std::string::npos) continue;
        if (is_warning_line(l) || starts_with(l, "(")) return true;
    }
    return false;
}

namespace {

/// The text mylatexformat dumps of a .tex file: its lines up to the one holding
/// `\endofdump` (as `\csname endofdump\endcsname`) or `\begin{document}`, the line where
/// mylatexformat stops, without comment lines (they do nothing). nullopt when the file
/// has no such line.
std::optional<std::string> dumped_preamble(const std::string& tex) {
    std::string key;
    std::istringstream in(tex);
    for (std::string l; std::getline(in, l);) {
        if (l.find("endofdump") != std::string::npos || l.find("\\begin{document}") != std::string::npos) return key;
        const std::size_t first = l.find_first_not_of(" \t");
        if (first != std::string::npos && l[first] == '%') continue;
        key += l + "\n";
    }
    return std::nullopt;
}

/// "Output written on x.pdf (17 pages, 118686 bytes)." → 17.
int pages_of(const std::string& log) {
    const std::size_t at = log.rfind("Output written on ");
    if (at == std::string::npos) return 0;
    const std::size_t open = log.find(" (", at);
    return open == std::string::npos ? 0 : std::atoi(log.c_str() + open + 2);
}

/// One precompiled preamble and the files that use it.
struct Group {
    std::string format;            ///< "preamble-1", the .fmt's name in the build folder ("" for none)
    std::size_t first = 0;         ///< the file it is made from
    bool ready = false;            ///< made (or given up: format cleared)
    bool claimed = false;          ///< a worker is making it
};

/// A pictures document being typeset (generator/shared_pictures.h).
struct PicturesTask {
    bool claimed = false;
    bool ready = false;
    PictureLog log;  ///< log.ok: its PDF is there to be placed
};

/// The page-holding macros (kOnePassTex) as a file in `build`.
void write_onepass(const fs::path& build) {
    std::string onepass = kOnePassTex;
    onepass.replace(onepass.find("@HELD@"), 6, std::to_string(kHeldPages));
    write_text(build / kOnePassFile, onepass);
}

/// Makes build/`name`.fmt with mylatexformat, which dumps what is read up to the \endofdump
/// of `source` (a file in build): the held pages, then that preamble. True when it was made.
bool make_format_file(const std::string& pdftex, const fs::path& build, const std::string& name, const std::string& source) {
    const std::string wrapper = name + "-source.tex";
    write_text(build / wrapper, std::string("\\input{") + kOnePassFile + "}\\input{" + source + "}\n");
    const int rc = run(pdftex,
                       {"-ini", "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape", "-jobname=" + name,
                        "&pdflatex", "mylatexformat.ltx", wrapper},
                       build);
    std::error_code ec;
    return rc == 0 && fs::exists(build / (name + ".fmt"), ec);
}

}  // namespace

EarlyFormat::EarlyFormat(const fs::path& build, const std::string& preamble) {
    const std::string pdftex = find_on_path("pdftex");
    const std::optional<std::string> key = dumped_preamble(preamble);
    if (pdftex.empty() || !key) return;
    key_ = *key;
    thread_ = std::thread([this, build, preamble, pdftex] {
        try {
            fs::create_directory(build);  // not its parents: a staging folder removed on an interrupt stays removed
            write_onepass(build);
            write_text(build / (std::string(kName) + "-preamble.tex"), preamble);
            made_ = make_format_file(pdftex, build, kName, std::string(kName) + "-preamble.tex");
        } catch (const std::exception&) {
            made_ = false;  // build_pdfs makes its own
        }
    });
}

EarlyFormat::~EarlyFormat() { wait(); }

bool EarlyFormat::wait() {
    if (thread_.joinable()) thread_.join();
    return made_;
}

namespace {

/// One run of build_pdfs, in named stages: plan the formats (files of one preamble), plan
/// the shared pictures, then workers take tasks (a format, a pictures document, a file) until
/// every one is claimed; report() gathers what they left.
class PdfBuild {
public:
    PdfBuild(const fs::path& dir, const std::vector<std::string>& tex_files, const PdfOptions& opts)
        : dir_(dir), tex_files_(tex_files), opts_(opts), build_(dir / kBuildFolder), n_(tex_files.size()),
          texts_(n_), group_of_(n_, -1), ok_(n_, 0), passes_(n_, 0), pages_(n_, 0), errors_(n_), warnings_(n_),
          taken_(n_, false) {
        pdflatex_ = find_pdflatex();
        if (pdflatex_.empty())
            throw SystemError("--pdf needs pdflatex, which is not on PATH (Debian: apt install texlive-latex-extra)");
        pdftex_ = find_on_path("pdftex");
    }

    PdfReport run() {
        unsigned jobs = opts_.jobs ? opts_.jobs : std::max(1u, std::thread::hardware_concurrency());
        jobs = std::min<unsigned>(jobs, static_cast<unsigned>(std::max<std::size_t>(1, n_)));
        const bool early_made = opts_.early && opts_.early->wait();  // before the folder's files are written again
        fs::create_directory(build_);                                  // in `dir`, which must be there
        plan_formats(early_made);
        plan_pictures();
        order_longest_first();
        write_onepass(build_);
        std::vector<std::thread> threads;
        for (unsigned t = 0; t < jobs; ++t) threads.emplace_back([this] { work(); });
        for (auto& t : threads) t.join();
        return report();
    }

private:
    enum class Task { none, format, pictures, file };

    /// Files with the same preamble share a format; one alone is not worth making one.
    void plan_formats(bool early_made) {
        std::map<std::string, std::vector<std::size_t>> by_preamble;
        for (std::size_t k = 0; k < n_; ++k) {
            texts_[k] = file_text(dir_ / tex_files_[k]);
            if (const auto p = dumped_preamble(texts_[k])) by_preamble[*p].push_back(k);
        }
        for (const auto& [preamble, files] : by_preamble) {
            if (files.size() < 2 || pdftex_.empty()) continue;
            Group g;
            g.first = files.front();
            g.format = "preamble-" + std::to_string(groups_.size() + 1);
            if (early_made && preamble == opts_.early->key()) {
                g.format = EarlyFormat::kName;
                g.claimed = g.ready = true;
            }
            for (std::size_t k : files) group_of_[k] = static_cast<int>(groups_.size());
            groups_.push_back(g);
        }
    }

    /// Pictures that recur among the files of one template and preamble, typeset once.
    void plan_pictures() {
        shared_.document_of.assign(n_, -1);
        shared_.places.resize(n_);
        if (opts_.share_pictures) {
            std::vector<std::string> kinds(n_);
            for (std::size_t k = 0; k < n_; ++k) kinds[k] = file_kind(tex_files_[k]) + "/" + std::to_string(group_of_[k]);
            shared_ = find_shared_pictures(texts_, kinds);
            if (!shared_.documents.empty()) write_text(build_ / kSharedPicturesTexFile, shared_pictures_kernel());
        }
        pictures_.assign(shared_.documents.size(), PicturesTask{});
    }

    /// The longest first, so that no core is left with one long file at the end.
    void order_longest_first() {
        order_.resize(n_);
        for (std::size_t k = 0; k < n_; ++k) order_[k] = k;
        std::stable_sort(order_.begin(), order_.end(),
                         [&](std::size_t a, std::size_t b) { return texts_[a].size() > texts_[b].size(); });
    }

    bool format_ready(int g) const { return g < 0 || groups_[static_cast<std::size_t>(g)].ready; }

    /// What a worker does next, under the lock: a format not made yet, else a pictures
    /// document whose format is ready, else the longest file left whose format and pictures are.
    Task next_task(std::size_t& which) {
        for (std::size_t g = 0; g < groups_.size(); ++g)
            if (!groups_[g].claimed) {
                groups_[g].claimed = true;
                which = g;
                return Task::format;
            }
        for (std::size_t d = 0; d < pictures_.size(); ++d)
            if (!pictures_[d].claimed && format_ready(group_of_[shared_.documents[d].preamble_from])) {
                pictures_[d].claimed = true;
                which = d;
                return Task::pictures;
            }
        for (std::size_t k : order_) {
            if (taken_[k] || !format_ready(group_of_[k])) continue;
            const int d = shared_.document_of[k];
            if (d >= 0 && !pictures_[static_cast<std::size_t>(d)].ready) continue;
            which = k;
            return Task::file;
        }
        return Task::none;
    }

    bool all_claimed() const {
        return std::all_of(taken_.begin(), taken_.end(), [](bool t) { return t; }) &&
               std::all_of(groups_.begin(), groups_.end(), [](const Group& g) { return g.claimed; }) &&
               std::all_of(pictures_.begin(), pictures_.end(), [](const PicturesTask& p) { return p.claimed; });
    }

    std::string format_of(std::size_t file) {
        const int g = group_of_[file];
        if (g < 0) return std::string();
        std::lock_guard<std::mutex> lock(mu_);
        return groups_[static_cast<std::size_t>(g)].format;
    }

    /// pdflatex's arguments for `input` (a path from the build folder) named `job`: with its
    /// format, which holds the held pages already, or with them read first.
    static std::vector<std::string> tex_args(const std::string& format, const std::string& job, const std::string& input) {
        std::vector<std::string> args = {"-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape"};
        if (!format.empty()) {
            args.push_back("-fmt=" + format);
            args.push_back(input);
        } else {
            args.push_back("-jobname=" + job);
            args.push_back(std::string("\\input{") + kOnePassFile + "}\\input{" + input + "}");
        }
        return args;
    }

    void make_format(std::size_t g) {
        const bool made = make_format_file(pdftex_, build_, groups_[g].format, "../" + tex_files_[groups_[g].first]);
        std::lock_guard<std::mutex> lock(mu_);
        if (!made) groups_[g].format.clear();  // its files are compiled as they are (and report the error)
        groups_[g].ready = true;
        changed_.notify_all();
    }

    void make_pictures(std::size_t d) {
        const PictureDocument& doc = shared_.documents[d];
        write_text(build_ / (doc.name + ".tex"), pictures_document_text(doc, texts_[doc.preamble_from]));
        std::error_code ec;
        const fs::path pdf = build_ / (doc.name + ".pdf");
        fs::remove(pdf, ec);
        const int rc = hamilton::run(pdflatex_, tex_args(format_of(doc.preamble_from), doc.name, doc.name + ".tex"), build_);
        PictureLog log;
        if (rc == 0 && fs::exists(pdf, ec)) log = read_picture_log(file_text(build_ / (doc.name + ".log")), doc.pictures.size());
        std::lock_guard<std::mutex> lock(mu_);
        pictures_[d].log = std::move(log);  // not ok: its files typeset their pictures as they stand
        pictures_[d].ready = true;
        changed_.notify_all();
    }

    /// The file pdflatex reads for file k: with shared pictures, a copy in the build folder
    /// that places them (its lines the original's); else the original.
    std::string input_of(std::size_t k) {
        const std::string& tex = tex_files_[k];
        if (const int d = shared_.document_of[k]; d >= 0) {
            const PictureLog& log = pictures_[static_cast<std::size_t>(d)].log;  // ready, so no longer written
            if (log.ok) {
                write_text(build_ / tex, with_shared_pictures(texts_[k], shared_.places[k],
                                                              shared_.documents[static_cast<std::size_t>(d)].name + ".pdf", log));
                return tex;
            }
        }
        return "../" + tex;
    }

    /// The .aux of the last run: its references (other than the last page, which the held
    /// pages get right) are the first pass's.
    void start_from_earlier_aux(const std::string& name) {
        std::error_code ec;
        const fs::path aux = build_ / (name + ".aux");
        const fs::path earlier = opts_.earlier.empty() ? fs::path() : opts_.earlier / (name + ".aux");
        if (!earlier.empty() && fs::exists(earlier, ec)) fs::copy_file(earlier, aux, fs::copy_options::overwrite_existing, ec);
        else fs::remove(aux, ec);
    }

    /// What the passes over one file came to.
    struct Typeset {
        bool built = false;
        int rc = 0;
        int passes = 0;
        std::string log;
    };

    /// pdflatex over and over while the log asks for a rerun, at most kMaxPasses times.
    Typeset typeset(const std::string& name, const std::vector<std::string>& args) {
        Typeset t;
        std::error_code ec;
        const fs::path pdf = build_ / (name + ".pdf");
        while (t.passes < kMaxPasses) {
            ++t.passes;
            t.rc = hamilton::run(pdflatex_, args, build_);
            t.log = file_text(build_ / (name + ".log"));
            if (t.rc != 0 || !fs::exists(pdf, ec)) break;
            if (!log_asks_rerun(t.log) || t.passes == kMaxPasses) {
                t.built = true;
                break;
            }
        }
        return t;
    }

    /// The PDF moved out into `dir`, or the error said and every trace of a PDF removed;
    /// "" when the file was built.
    std::string settle(const std::string& name, Typeset& t) {
        std::error_code ec;
        if (t.built) {
            fs::rename(build_ / (name + ".pdf"), dir_ / (name + ".pdf"), ec);
            if (!ec) return "";
            t.built = false;
            return "cannot move " + name + ".pdf out of the build folder: " + ec.message();
        }
        std::string error = first_error(t.log);
        if (error.empty())
            error = t.rc == -2   ? "pdflatex took longer than " + std::to_string(kTimeoutSeconds) + " s and was stopped"
                    : t.rc == -1 ? "pdflatex could not be run"
                                 : "pdflatex failed (exit " + std::to_string(t.rc) + ") without a LaTeX error in the log";
        fs::remove(build_ / (name + ".pdf"), ec);
        fs::remove(dir_ / (name + ".pdf"), ec);  // never leave a PDF that does not match its .tex
        fs::copy_file(build_ / (name + ".log"), dir_ / (name + ".log"), fs::copy_options::overwrite_existing, ec);
        return error;
    }

    void compile(std::size_t k) {
        const std::string& tex = tex_files_[k];
        const std::string name = stem(tex);
        const std::string input = input_of(k);
        start_from_earlier_aux(name);
        Typeset t = typeset(name, tex_args(format_of(k), name, input));
        std::error_code ec;
        if (input == tex) fs::remove(build_ / tex, ec);  // the copy: its lines are the original's, for the log
        const std::string error = settle(name, t);
        std::vector<std::string> found = t.built ? log_warnings(t.log, texts_[k]) : std::vector<std::string>{};

        std::lock_guard<std::mutex> lock(mu_);
        ok_[k] = t.built;
        passes_[k] = t.passes;
        pages_[k] = t.built ? pages_of(t.log) : 0;
        errors_[k] = error;
        warnings_[k] = std::move(found);
        finished_one(name);
    }

    /// Under the lock: one more file done, and the progress line on a terminal.
    void finished_one(const std::string& name) {
        ++done_;
        if (tty_) {
            std::cerr << "\r[" << done_ << "/" << n_ << "] " << name << ".pdf\x1b[K" << std::flush;
            if (done_ == n_) std::cerr << "\n";
        }
        changed_.notify_all();
    }

    /// Under the lock: a task that threw (a file that cannot be written, a full disk) fails
    /// alone, and the others go on.
    void failed(Task task, std::size_t which, const std::string& why) {
        if (task == Task::format) {
            groups_[which].format.clear();
            groups_[which].ready = true;
        } else if (task == Task::pictures) {
            pictures_[which].ready = true;
        } else {
            errors_[which] = why;
            ++done_;
        }
        changed_.notify_all();
    }

    /// One worker: tasks until every one is claimed.
    void work() {
        for (;;) {
            std::size_t which = 0;
            Task task = Task::none;
            {
                std::unique_lock<std::mutex> lock(mu_);
                for (;;) {
                    if (all_claimed()) return;
                    task = next_task(which);
                    if (task != Task::none) break;
                    changed_.wait(lock);  // the files left wait for a format being made
                }
                if (task == Task::file) taken_[which] = true;
            }
            try {
                if (task == Task::format) make_format(which);
                else if (task == Task::pictures) make_pictures(which);
                else compile(which);
            } catch (const std::exception& e) {
                std::lock_guard<std::mutex> lock(mu_);
                failed(task, which, e.what());
            }
        }
    }

    PdfReport report() const {
        PdfReport r;
        for (const Group& g : groups_)
            if (!g.format.empty()) ++r.formats;
        for (std::size_t d = 0; d < pictures_.size(); ++d)
            if (pictures_[d].log.ok) r.shared_pictures += shared_.documents[d].pictures.size();
        for (std::size_t k = 0; k < n_; ++k)
            if (const int d = shared_.document_of[k]; d >= 0 && pictures_[static_cast<std::size_t>(d)].log.ok)
                r.placed_pictures += shared_.places[k].size();
        for (std::size_t k = 0; k < n_; ++k) {
            if (ok_[k]) {
                r.built.push_back(stem(tex_files_[k]) + ".pdf");
                r.details.push_back({stem(tex_files_[k]) + ".pdf", pages_[k], passes_[k]});
            } else {
                r.failures.push_back({tex_files_[k], errors_[k]});
            }
            for (const std::string& w : warnings_[k]) r.warnings.push_back({tex_files_[k], w});
        }
        return r;
    }

    const fs::path dir_;
    const std::vector<std::string>& tex_files_;
    const PdfOptions& opts_;
    const fs::path build_;
    const std::size_t n_;
    const bool tty_ = ::isatty(2) != 0;
    std::string pdflatex_, pdftex_;

    std::vector<std::string> texts_;
    std::vector<int> group_of_;
    std::vector<Group> groups_;
    SharedPictures shared_;
    std::vector<PicturesTask> pictures_;
    std::vector<std::size_t> order_;

    // written by the workers, under mu_
    std::vector<int> ok_, passes_, pages_;
    std::vector<std::string> errors_;
    std::vector<std::vector<std::string>> warnings_;
    std::vector<bool> taken_;
    std::size_t done_ = 0;
    std::mutex mu_;
    std::condition_variable changed_;
};

}  // namespace

PdfReport build_pdfs(const fs::path& dir, const std::vector<std::string>& tex_files, const PdfOptions& opts) {
    return PdfBuild(dir, tex_files, opts).run();
}

namespace {

/// One pdflatex pass in `dir` over `input`, named `job`: "" or the error (PDF removed).
std::string single_pass(const fs::path& dir, const std::string& input, const std::string& job) {
    const std::string pdflatex = find_pdflatex();
    if (pdflatex.empty()) return "pdflatex is not on PATH (Debian: apt install texlive-latex-base)";
    const int rc =
        run(pdflatex, {"-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape", "-jobname=" + job, input}, dir);
    const fs::path pdf = dir / (job + ".pdf");
    std::error_code ec;
    std::string error;
    if (rc != 0 || !fs::exists(pdf, ec)) {
        error = first_error(file_text(dir / (job + ".log")));
        if (error.empty()) error = rc == -2 ? "pdflatex took too long and was stopped" : "pdflatex failed without a LaTeX error in the log";
        fs::remove(pdf, ec);  // never a PDF that does not match its .tex
    }
    for (const char* ext : {".aux", ".log"}) fs::remove(dir / (job + ext), ec);
    return error;
}

}  // namespace

std::string build_pdf_single_pass(const fs::path& dir, const std::string& tex) {
    return single_pass(dir, tex, stem(tex));
}

std::string build_combined_pdf(const fs::path& dir, const std::vector<std::string>& pdfs, const std::vector<int>& pages,
                               const std::string& out) {
    // pdfpages places each page as it is (no scaling, no frame); `{}` is a blank page
    std::string tex = "\\documentclass[a4paper]{article}\n\\usepackage{pdfpages}\n\\begin{document}\n";
    for (std::size_t k = 0; k < pdfs.size(); ++k) {
        const bool odd = k < pages.size() && pages[k] % 2 == 1;
        tex += "\\includepdf[pages={-" + std::string(odd ? ",{}" : "") + "}]{" + pdfs[k] + "}\n";
    }
    tex += "\\end{document}\n";
    const fs::path build = dir / kBuildFolder;
    std::error_code ec;
    fs::create_directory(build, ec);
    const std::string wrapper = std::string(kBuildFolder) + "/" + stem(out) + "-wrapper.tex";
    write_text(dir / wrapper, tex);
    const std::string error = single_pass(dir, wrapper, stem(out));
    fs::remove(dir / wrapper, ec);
    return error;
}

}  // namespace hamilton
