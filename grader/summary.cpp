// The class summary: counted from the graded report, written as CSV and as data for its document.
#include "grader/summary.h"

#include "common/number_format.h"
#include "families/feedback.h"
#include "grader/cells.h"

#include <algorithm>
#include <map>
#include <ostream>
#include <nlohmann/json.hpp>

#include <sstream>

namespace hamilton {

namespace {

constexpr std::size_t kCommonWrong = 3;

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

nlohmann::ordered_json summary_json(const std::vector<QuestionSummary>& summary, const std::string& title) {
    nlohmann::ordered_json j;
    j["title"] = title;
    nlohmann::ordered_json questions = nlohmann::ordered_json::array();
    for (const QuestionSummary& qs : summary)
        questions.push_back({{"question", qs.question},
                             {"students", qs.students},
                             {"answered", qs.answered},
                             {"max", qs.max},
                             {"mean_score", qs.mean_score},
                             {"share_correct", qs.share_correct},
                             {"score_bins", qs.score_bins},
                             {"feedback", qs.feedback},
                             {"common_wrong", qs.common_wrong}});
    j["questions"] = std::move(questions);
    return j;
}

}  // namespace hamilton
