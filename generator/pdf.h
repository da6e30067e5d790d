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

struct PdfReport {
    std::vector<std::string> built;  ///< .pdf file names, in the order of the input
    std::vector<PdfFailure> failures;
};

/// The latexmk on PATH, or "" when there is none.
std::string find_latexmk();

/// Compiles each .tex file in `dir` (plain names) with
/// `latexmk -pdf -interaction=nonstopmode -halt-on-error -no-shell-escape`, up to `jobs`
/// at a time (0: the number of cores). A failure does not stop the others. Progress goes
/// to stderr: `[12/60] solutions-06.pdf` lines when stderr is a terminal, else nothing (the
/// caller prints a summary). Auxiliary files are removed afterwards (`latexmk -c`).
/// Throws std::runtime_error when latexmk is not on PATH.
PdfReport build_pdfs(const std::filesystem::path& dir, const std::vector<std::string>& tex_files, unsigned jobs = 0);

}  // namespace hamilton
