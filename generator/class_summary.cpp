// The class summary typeset: the charts' numbers worked out here, the page in templates/summary.tex.
#include "generator/class_summary.h"

#include "algebra/format.h"
#include "common/number_format.h"
#include "generator/sheet.h"
#include "generator/templating.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <sstream>

namespace hamilton {

namespace {

using kainjow::mustache::data;
using kainjow::mustache::list;
using nlohmann::ordered_json;

constexpr std::size_t kShownAnswerLength = 40;

/// A typed answer for the PDF: cut short, and ASCII only.
std::string shorten(const std::string& s) {
    std::string out;
    for (unsigned char c : s.substr(0, kShownAnswerLength)) {
        if (c < 0x80) out += static_cast<char>(c < 0x20 ? ' ' : c);
        else if ((c & 0xC0) != 0x80) out += '?';
    }
    return s.size() > kShownAnswerLength ? out + "..." : out;
}

/// A chart's number as TeX reads it (the stream's shortest form: 36.9, 3.25).
std::string chart_number(double x) {
    std::ostringstream o;
    o << x;
    return o.str();
}

data question_data(const ordered_json& q) {
    data d;
    const std::size_t answered = q["answered"].get<std::size_t>();
    d.set("question", latex_escape(q["question"].get<std::string>()));
    d.set("answered", std::to_string(answered));
    d.set("students", std::to_string(q["students"].get<std::size_t>()));
    d.set("mean", format_decimal(q["mean_score"].get<double>()));
    d.set("max", format_decimal(q["max"].get<double>()));
    d.set("percent", format_decimal(100 * q["share_correct"].get<double>(), 1));
    if (answered == 0) {
        d.set("nobody", true);
        return d;
    }
    // the score distribution; integer ticks, and room above the tallest bar for its count
    const std::vector<std::size_t> bins = q["score_bins"].get<std::vector<std::size_t>>();
    const std::size_t tallest = *std::max_element(bins.begin(), bins.end());
    static const char* labels[5] = {"0", "25", "50", "75", "100"};
    std::string coordinates;
    for (std::size_t b = 0; b < 5; ++b) coordinates += "(" + std::string(labels[b]) + "," + std::to_string(bins[b]) + ") ";
    data scores;
    scores.set("ymax", chart_number(static_cast<double>(tallest) * 1.3 + 0.5));
    scores.set("ytick", std::to_string(std::max<std::size_t>(1, (tallest + 3) / 4)));
    scores.set("bins", coordinates);
    d.set("scores", scores);
    // the feedback codes
    const ordered_json& fb = q["feedback"];
    if (!fb.empty()) {
        std::string codes, counts;
        for (std::size_t k = 0; k < fb.size(); ++k) {
            codes += (k ? "," : "") + fb[k][0].get<std::string>();
            counts += "(" + std::to_string(fb[k][1].get<std::size_t>()) + "," + fb[k][0].get<std::string>() + ") ";
        }
        data feedback;
        feedback.set("height", chart_number(1.6 + 0.55 * static_cast<double>(fb.size())));
        feedback.set("codes", codes);
        feedback.set("counts", counts);
        d.set("feedback", feedback);
    }
    const ordered_json& wrong = q["common_wrong"];
    if (!wrong.empty()) {
        std::string answers;
        for (std::size_t k = 0; k < wrong.size(); ++k)
            answers += (k ? "; " : "") + std::string("\\texttt{") + latex_escape(shorten(wrong[k][0].get<std::string>())) + "} (" +
                       std::to_string(wrong[k][1].get<std::size_t>()) + ")";
        data w;
        w.set("answers", answers);
        d.set("wrong", w);
    }
    return d;
}

}  // namespace

std::string class_summary_latex(const ordered_json& summary) {
    data d;
    const std::string title = summary.value("title", std::string());
    d.set("title", latex_escape(title.empty() ? "Class summary" : title));
    list questions;
    for (const ordered_json& q : summary["questions"]) questions.push_back(question_data(q));
    d.set("questions", questions);
    const auto path = Templates::default_dir() / "summary.tex";
    return render_template(read_template(path), path.filename().string(), d);
}

}  // namespace hamilton
