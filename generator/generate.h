// `generate` as a pipeline: a spec becomes staged sheets, solutions, answers and key (and
// their PDFs), committed into the output folder together or not at all.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hamilton {

/// What a teacher asks `hamilton generate` for.
struct GenerateRequest {
    std::string spec;                    ///< the sheet spec (YAML)
    std::optional<std::uint64_t> seed;   ///< overrides the spec's
    std::optional<int> variants;         ///< overrides the spec's
    std::string out = "out";             ///< the output folder
    std::string templates;               ///< a folder of the teacher's own templates; "" for the built-in ones
    std::string roster;                  ///< a class list CSV: one personal variant per student
    bool pdf = false;                    ///< also every PDF, answers.pdf included
    bool combined = false;               ///< with pdf, sheets.pdf too
};

/// What it came to: the line to print, the problems met on the way (each a file of the output
/// folder and what went wrong with it), and whether every file was made.
struct GenerateReport {
    std::string summary;                ///< "wrote 4 problem sheets, … to out; built 9 of 9 PDFs"
    std::vector<std::string> errors;    ///< "out/sheet-02.tex: ! Undefined control sequence."
    std::vector<std::string> warnings;  ///< TeX warnings, per file
    std::string note;                   ///< files of an earlier run left in the folder, or ""
    bool complete = true;               ///< false when a PDF (or sheets.pdf) could not be built
};

/// Runs the whole pipeline. Throws SpecError, RosterError, TemplateError (a usage error for
/// the teacher's own templates, a failure for the built-in ones), SystemError; on a throw the
/// output folder is as it was. A PDF that fails is reported, not thrown: the rest are kept.
GenerateReport generate(const GenerateRequest& request);

}  // namespace hamilton
