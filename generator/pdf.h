// Building PDFs of the generated .tex files with pdflatex: a precompiled preamble, only the passes needed, in parallel.
#pragma once

#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace hamilton {

struct PdfFailure {
    std::string file;   ///< the .tex file name
    std::string error;  ///< the first "! …" line of its log (or why pdflatex could not run)
};

/// Something in a built PDF a lecturer would fix before handing it out: a line into the
/// margin, or a LaTeX warning (an undefined reference, a substituted font, …).
struct PdfWarning {
    std::string file;     ///< the .tex file name
    std::string message;  ///< "exercise 7: a line 81.2pt too wide (line 1202)"
};

struct PdfBuilt {
    std::string pdf;  ///< the .pdf file name
    int pages = 0;
    int passes = 0;  ///< pdflatex runs it took (1 when no reference changed)
};

struct PdfReport {
    std::vector<std::string> built;  ///< .pdf file names, in the order of the input
    std::vector<PdfBuilt> details;   ///< the same files with their pages and passes
    std::vector<PdfFailure> failures;
    std::vector<PdfWarning> warnings;  ///< per built file, in the order of its log
    int formats = 0;                   ///< preambles precompiled
    std::size_t shared_pictures = 0;   ///< recurring pictures typeset once (generator/shared_pictures.h)
    std::size_t placed_pictures = 0;   ///< the places in the files that show one of them
};

/// An overfull line at most this much too wide is invisible; a wider one is reported.
constexpr double kOverfullReportPt = 1;

/// The problems of a final pdflatex log: each Overfull \hbox or \vbox more than
/// kOverfullReportPt too wide (or high) and each LaTeX, class, package or font warning,
/// each named by the exercise of the .tex text it came from (the last
/// "\exerciseheading{N}" above its line) and the line, in the order of the log.
std::vector<std::string> log_warnings(const std::string& log, const std::string& tex);

/// The same for overfull lines alone.
std::vector<std::string> overfull_lines(const std::string& log, const std::string& tex);

/// True when a pdflatex log asks for another pass ("Label(s) may have changed. Rerun …",
/// "Table widths have changed. Rerun LaTeX.", any package's "Rerun" hint).
bool log_asks_rerun(const std::string& log);

/// The pdflatex on PATH, or "" when there is none.
std::string find_pdflatex();

/// The name of the build folder inside the output directory: precompiled preambles, and
/// the .aux and .log of each file's last pass.
inline constexpr const char* kBuildFolder = "build";

/// A format made in the background while the sheet is still being solved: from a preamble
/// known before the files are (template_preamble). build_pdfs takes it for the files whose
/// preamble turns out to be the same, and makes its own for any other.
class EarlyFormat {
public:
    /// Starts making `build`/preamble-early.fmt of `preamble` (its text up to and with the
    /// \endofdump line); nothing when it is empty or pdftex is not on PATH.
    EarlyFormat(const std::filesystem::path& build, const std::string& preamble);
    ~EarlyFormat();  ///< waits for it
    EarlyFormat(const EarlyFormat&) = delete;
    EarlyFormat& operator=(const EarlyFormat&) = delete;

    /// Waits until it is made; true when it was.
    bool wait();
    const std::string& key() const { return key_; }  ///< the preamble as files are grouped by it
    static constexpr const char* kName = "preamble-early";

private:
    std::string key_;
    bool made_ = false;
    std::thread thread_;
};

struct PdfOptions {
    unsigned jobs = 0;  ///< how many pdflatex at once; 0: the number of cores
    /// A build folder of an earlier run: the .aux of a file there is its first pass's
    /// guess at the references, so an unchanged file takes one pass.
    std::filesystem::path earlier;
    /// A picture that recurs among the files of one template is typeset once, in a pictures
    /// document, and placed as an image (generator/shared_pictures.h).
    bool share_pictures = true;
    /// A format started before the files were written, or nullptr.
    EarlyFormat* early = nullptr;
};

/// Compiles each .tex file in `dir` (plain names) with pdflatex (-interaction=nonstopmode
/// -halt-on-error -no-shell-escape), up to `jobs` at a time, in dir/build, and moves each
/// PDF into `dir`. Files whose preambles agree up to the line with
/// `\csname endofdump\endcsname` (or up to \begin{document}; comment lines aside) share
/// one format made once with mylatexformat, so the preamble (TikZ…) is read once per run.
/// Pages are held until the end of each document, so that "Page k of \pageref{LastPage}"
/// in a head or foot is right in the first pass; a file runs again only while its log asks
/// for a rerun (a reference in the body changed; at most 4 passes), its first pass starting
/// from the .aux of its last run (opts.earlier). A failure does not stop the others.
/// Progress goes to stderr as `[12/60] solutions-06.pdf` when stderr is a terminal.
/// Throws std::runtime_error when pdflatex is not on PATH.
PdfReport build_pdfs(const std::filesystem::path& dir, const std::vector<std::string>& tex_files,
                     const PdfOptions& opts = {});

/// One pdflatex pass over `tex` in `dir`, for a document that needs no second one (no
/// references: the class summary, the combined sheets). Returns "" on success, else the
/// first LaTeX error (the PDF removed); .aux and .log are removed either way.
std::string build_pdf_single_pass(const std::filesystem::path& dir, const std::string& tex);

/// Writes `out` (a plain name in `dir`): every PDF of `pdfs` (in `dir`) one after the
/// other, each padded with a blank page to an even count so that, printed on both sides,
/// each starts on a sheet of its own (pdfpages). `pages` gives each one's page count.
/// Returns "" on success, else the error.
std::string build_combined_pdf(const std::filesystem::path& dir, const std::vector<std::string>& pdfs,
                               const std::vector<int>& pages, const std::string& out);

}  // namespace hamilton
