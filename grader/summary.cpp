// The class summary: counted from the graded report, written as CSV and as pgfplots charts.
#include "grader/summary.h"

#include "algebra/format.h"
#include "common/number_format.h"
#include "families/feedback.h"
#include "grader/cells.h"

#include <algorithm>
#include <map>
#include <ostream>
#include <sstream>

namespace hamilton {

namespace {

constexpr std::size_t kCommonWrong = 3;
constexpr std::size_t kShownAnswerLength = 40;

/// The contract's codes in the contract's order (families/feedback.h), for stable columns.
const std::vector<std::string>& all_codes() {
    static const std::vector<std::string> codes = [] {
        std::vector<std::string> out;
#define HAMILTON_FEEDBACK_LIST(id, name) out.push_back(name);
        HAMILTON_FEEDBACK_CODES(HAMILTON_FEEDBACK_LIST)
#undef HAMILTON_FEEDBACK_LIST
        return out;
    }();
    return codes;
}

bool answered(const GradedAnswer& a) {
    return a.verdict && !(a.verdict->feedback.size() == 1 && a.verdict->feedback[0] == feedback::missing);
}

std::size_t bin_of(double score, double max) {
    if (max <= 0 || score <= 0) return 0;
    const double f = score / max;
    return f <= 0.25 ? 1 : f <= 0.5 ? 2 : f <= 0.75 ? 3 : 4;
}

/// A typed answer for the PDF: cut short, and ASCII only (a student's emoji must not stop
/// pdflatex; the CSV keeps the answer as typed).
std::string shorten(const std::string& s) {
    std::string out;
    for (unsigned char c : s.substr(0, kShownAnswerLength)) {
        if (c < 0x80) out += static_cast<char>(c < 0x20 ? ' ' : c);
        else if ((c & 0xC0) != 0x80) out += '?';
    }
    return s.size() > kShownAnswerLength ? out + "..." : out;
}

}  // namespace

std::vector<QuestionSummary> summarise(const GradeReport& report) {
    std::vector<QuestionSummary> out;
    std::map<std::string, std::size_t> index;
    std::vector<std::map<std::string, std::size_t>> codes, wrong;
    std::vector<double> score_sum;
    for (const StudentReport& s : report.students)
        for (const GradedAnswer& a : s.answers) {
            auto [it, fresh] = index.emplace(a.question, out.size());
            if (fresh) {
                out.push_back({});
                out.back().question = a.question;
                out.back().score_bins.assign(5, 0);
                codes.emplace_back();
                wrong.emplace_back();
                score_sum.push_back(0);
            }
            const std::size_t q = it->second;
            QuestionSummary& qs = out[q];
            ++qs.students;
            qs.max = std::max(qs.max, a.max);
            if (!answered(a)) continue;
            ++qs.answered;
            score_sum[q] += a.score;
            if (a.verdict->correct) qs.share_correct += 1;
            for (const std::string& c : a.verdict->feedback) ++codes[q][c];
            if (!a.verdict->correct) ++wrong[q][trim(a.answer)];
            ++qs.score_bins[bin_of(a.score, a.max)];
        }
    for (std::size_t q = 0; q < out.size(); ++q) {
        QuestionSummary& qs = out[q];
        if (qs.answered) {
            qs.mean_score = score_sum[q] / static_cast<double>(qs.answered);
            qs.share_correct /= static_cast<double>(qs.answered);
        }
        for (const std::string& c : all_codes())
            if (auto it = codes[q].find(c); it != codes[q].end()) qs.feedback.emplace_back(c, it->second);
        std::vector<std::pair<std::string, std::size_t>> w(wrong[q].begin(), wrong[q].end());
        std::stable_sort(w.begin(), w.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
        if (w.size() > kCommonWrong) w.resize(kCommonWrong);
        qs.common_wrong = std::move(w);
    }
    return out;
}

void write_summary_csv(const std::vector<QuestionSummary>& summary, std::ostream& out) {
    std::vector<std::string> used;
    for (const std::string& c : all_codes())
        for (const QuestionSummary& qs : summary)
            if (std::any_of(qs.feedback.begin(), qs.feedback.end(), [&](const auto& f) { return f.first == c; })) {
                used.push_back(c);
                break;
            }
    out << "question,students,answered,mean_score,max,share_correct";
    for (const std::string& c : used) out << ',' << c;
    out << ",wrong_1,wrong_2,wrong_3\r\n";
    for (const QuestionSummary& qs : summary) {
        out << csv_cell(qs.question) << ',' << qs.students << ',' << qs.answered << ',' << format_decimal(qs.mean_score) << ','
            << format_decimal(qs.max) << ',' << format_decimal(qs.share_correct);
        for (const std::string& c : used) {
            std::size_t n = 0;
            for (const auto& [code, count] : qs.feedback)
                if (code == c) n = count;
            out << ',' << n;
        }
        for (std::size_t k = 0; k < kCommonWrong; ++k)
            out << ',' << (k < qs.common_wrong.size() ? csv_cell(qs.common_wrong[k].first + " (" + std::to_string(qs.common_wrong[k].second) + ")") : "");
        out << "\r\n";
    }
}

std::string summary_latex(const std::vector<QuestionSummary>& summary, const std::string& title) {
    std::ostringstream t;
    t << "% hamilton grade --summary: the class at a glance (pgfplots).\n"
      << "\\documentclass[11pt,a4paper]{article}\n\\usepackage[T1]{fontenc}\n\\usepackage[utf8]{inputenc}\n"
      << "\\usepackage[margin=2cm]{geometry}\n\\usepackage{pgfplots}\n\\pgfplotsset{compat=1.18}\n"
      << "\\usepackage{needspace}\n\\setlength{\\parindent}{0pt}\n\\begin{document}\n"
      << "{\\Large\\bfseries " << latex_escape(title.empty() ? "Class summary" : title) << " --- class summary\\par}\\medskip\n";
    for (const QuestionSummary& qs : summary) {
        t << "\\needspace{7cm}\\subsection*{" << latex_escape(qs.question) << "}\n"
          << qs.answered << " of " << qs.students << " answered; mean score " << format_decimal(qs.mean_score) << " of "
          << format_decimal(qs.max) << "; " << format_decimal(100 * qs.share_correct, 1) << "\\,\\% correct.\\par\\smallskip\n";
        if (qs.answered == 0) {
            t << "Nobody answered this question.\\par\n";
            continue;
        }
        // the score distribution; integer ticks, and room above the tallest bar for its count
        const std::size_t tallest = *std::max_element(qs.score_bins.begin(), qs.score_bins.end());
        t << "\\begin{tikzpicture}[baseline=(current bounding box.north)]\n\\begin{axis}[ybar, width=7.5cm, height=4.5cm, ymin=0, ymax="
          << static_cast<double>(tallest) * 1.3 + 0.5 << ", ytick distance=" << std::max<std::size_t>(1, (tallest + 3) / 4)
          << ", bar width=12pt, symbolic x coords={0,25,50,75,100}, xtick=data,"
          << " xticklabels={0, 1--25, 26--50, 51--75, 76--100}, xticklabel style={font=\\footnotesize},"
          << " xlabel={\\% of the marks}, ylabel={students}, title={scores}, nodes near coords, enlarge x limits=0.15]\n"
          << "\\addplot coordinates {";
        const char* bins[5] = {"0", "25", "50", "75", "100"};
        for (std::size_t b = 0; b < 5; ++b) t << "(" << bins[b] << "," << qs.score_bins[b] << ") ";
        t << "};\n\\end{axis}\n\\end{tikzpicture}\\hfill\n";
        // the feedback codes
        if (!qs.feedback.empty()) {
            t << "\\begin{tikzpicture}[baseline=(current bounding box.north)]\n\\begin{axis}[xbar, width=7cm, height=" << 1.6 + 0.55 * static_cast<double>(qs.feedback.size())
              << "cm, xmin=0, bar width=8pt, symbolic y coords={";
            for (std::size_t k = 0; k < qs.feedback.size(); ++k) t << (k ? "," : "") << qs.feedback[k].first;
            t << "}, ytick=data, title={feedback}, nodes near coords, enlarge y limits=0.2,"
              << " yticklabel style={font=\\footnotesize\\ttfamily}]\n\\addplot coordinates {";
            for (const auto& [code, n] : qs.feedback) t << "(" << n << "," << code << ") ";
            t << "};\n\\end{axis}\n\\end{tikzpicture}\n";
        }
        if (!qs.common_wrong.empty()) {
            t << "\\par\\smallskip Most common wrong answers: ";
            for (std::size_t k = 0; k < qs.common_wrong.size(); ++k)
                t << (k ? "; " : "") << "\\texttt{" << latex_escape(shorten(qs.common_wrong[k].first)) << "} ("
                  << qs.common_wrong[k].second << ")";
            t << ".\\par\n";
        }
    }
    t << "\\end{document}\n";
    return t.str();
}

}  // namespace hamilton
