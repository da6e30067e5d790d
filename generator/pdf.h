// Building PDFs of the generated .tex files with latexmk, several at once, shell escape off.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hamilton {

struct PdfFailure {
    std::string file;   ///< the .tex file name
    std::string error;  ///< the first "! …" line of its log (or why latexmk could not run)
};

/// A line of a built PDF that runs into the margin.
struct PdfWarning {
    std::string file;     ///< the .tex file name
    std::string message;  ///< "exercise 7: a line 81.2pt too wide (line 1202)"
};

struct PdfReport {
    std::vector<std::string> built;  ///< .pdf file names, in the order of the input
    std::vector<PdfFailure> failures;
    std::vector<PdfWarning> warnings;  ///< overfull lines wider than kOverfullReportPt, per built file
};

/// Lines at most this much too wide are TeX's ordinary slack; wider ones are reported.
constexpr double kOverfullReportPt = 10;

/// The overfull \hbox lines of a pdflatex log wider than kOverfullReportPt, each named by
/// the exercise of the .tex text it came from (the last "\exerciseheading{N}" above it).
std::vector<std::string> overfull_lines(const std::string& log, const std::string& tex);

/// The latexmk on PATH, or "" when there is none.
std::string find_latexmk();

/// One pdflatex pass over `tex` in `dir`, for a document that needs no second one (no
/// references: the class summary), about half latexmk's time. Returns "" on success, else
/// the first LaTeX error (the PDF removed); .aux and .log are removed either way.
std::string build_pdf_single_pass(const std::filesystem::path& dir, const std::string& tex);

/// Compiles each .tex file in `dir` (plain names) with
/// `latexmk -pdf -interaction=nonstopmode -halt-on-error -no-shell-escape`, up to `jobs`
/// at a time (0: the number of cores). A failure does not stop the others. Progress goes
/// to stderr: `[12/60] solutions-06.pdf` lines when stderr is a terminal, else nothing (the
/// caller prints a summary). Overfull lines of each built file are collected in
/// `warnings`. Auxiliary files are removed afterwards (`latexmk -c`).
/// Throws std::runtime_error when latexmk is not on PATH.
PdfReport build_pdfs(const std::filesystem::path& dir, const std::vector<std::string>& tex_files, unsigned jobs = 0);

}  // namespace hamilton
