// Printing a Drawing as SVG: the TikZ printer's coordinates (y flipped), its pens as stroke
// attributes, stealth arrow tips drawn as paths, labels centred in the boxes the Canvas placed.
#include "generator/svg_printer.h"

#include "common/text.h"
#include "generator/unicode_math.h"

#include <algorithm>
#include <cstdio>
#include <optional>

namespace hamilton {

namespace {

constexpr double kPi = 3.14159265358979323846;
/// cm per TeX point.
constexpr double kPt = 1 / 28.4528;
/// Lines are drawn this much wider than TikZ's on paper, and never thinner than 0.4pt: a
/// 0.2pt line is a hairline on a screen.
constexpr double kScreenWidth = 1.3, kMinWidthPt = 0.4;
/// Text sizes (cm): \small for labels, \scriptsize for tick numbers; TikZ's inner sep.
constexpr double kLabelSize = 0.33, kTickSize = 0.25, kTickSep = 1.5 * kPt, kTipSep = 0.1;

std::string xy(P2 p) { return coordinate_text(p.x) + "," + coordinate_text(-p.y); }


/// What a pen looks like on screen: TikZ's line widths (thin 0.2pt, default 0.4pt, thick
/// 0.8pt, very thick 1.2pt) and dash patterns, in cm.
struct Look {
    double width_pt = 0.4;
    bool arrow = false;
    bool dotted = false;       ///< "densely dotted": round dots 1pt apart
    double on_pt = 0, off_pt = 0;  ///< a dash pattern, 0 for none
    const char* stroke = "#000";
    const char* fill = nullptr;
    double fill_opacity = 1;
};

Look look(Pen pen) {
    Look l;
    switch (pen) {
    case Pen::plain: break;
    case Pen::arrow: l.arrow = true; break;
    case Pen::thin_arrow: l.arrow = true, l.width_pt = 0.2; break;
    case Pen::thick_arrow: l.arrow = true, l.width_pt = 0.8; break;
    case Pen::bold_arrow: l.arrow = true, l.width_pt = 1.2; break;
    case Pen::gray_arrow: l.arrow = true, l.stroke = "#808080"; break;
    case Pen::long_dashed_arrow: l.arrow = true, l.width_pt = 1.2, l.on_pt = 5, l.off_pt = 2; break;
    case Pen::dotted_arrow: l.arrow = true, l.width_pt = 0.8, l.dotted = true; break;
    case Pen::dashed: l.on_pt = 3, l.off_pt = 3; break;
    case Pen::thin_dashed: l.width_pt = 0.2, l.on_pt = 3, l.off_pt = 2; break;
    case Pen::dotted: l.dotted = true; break;
    case Pen::face: l.width_pt = 0.8, l.fill = "#e0e0e0"; break;
    case Pen::shaded_face: l.width_pt = 0.8, l.on_pt = 3, l.off_pt = 3, l.fill = "#b3b3b3", l.fill_opacity = 0.6; break;
    }
    return l;
}

double drawn_width(const Look& l) { return kScreenWidth * std::max(l.width_pt, kMinWidthPt) * kPt; }

/// The stroke attributes of a look (fill none unless it fills).
std::string stroke_attributes(const Look& l) {
    const double w = drawn_width(l);
    std::string out = " stroke=\"" + std::string(l.stroke) + "\" stroke-width=\"" + coordinate_text(w) + "\"";
    if (l.dotted) out += " stroke-dasharray=\"0 " + coordinate_text(w + kScreenWidth * kPt) + "\"";
    else if (l.on_pt > 0) out += " stroke-dasharray=\"" + coordinate_text(l.on_pt * kPt) + " " + coordinate_text(l.off_pt * kPt) + "\"";
    if (l.fill) {
        out += std::string(" fill=\"") + l.fill + "\"";
        if (l.fill_opacity < 1) out += " fill-opacity=\"" + coordinate_text(l.fill_opacity) + "\"";
    }
    return out;
}

/// A stealth arrow tip at `tip` pointing along the unit vector u; `back` is where the
/// line should end (inside the tip's notch).
struct Tip {
    std::string path;
    P2 back;
};
Tip stealth(P2 tip, P2 u, const Look& l) {
    const double w = drawn_width(l), len = 0.1 + 2.2 * w, half = 0.4 * len;
    const P2 n{-u.y, u.x};
    const P2 base = tip - len * u, notch = tip - (0.7 * len) * u;
    const P2 a = base + half * n, b = base - half * n;
    Tip t;
    t.path = "<path d=\"M" + xy(tip) + " L" + xy(a) + " L" + xy(notch) + " L" + xy(b) + " Z\" fill=\"" + l.stroke +
             "\" stroke=\"" + l.stroke + "\" stroke-width=\"" + coordinate_text(0.5 * kPt) + "\"/>";
    t.back = tip - (0.6 * len) * u;
    return t;
}

P2 unit(P2 v) {
    const double n = norm(v);
    return n > 0 ? (1 / n) * v : P2{1, 0};
}

/// A polyline (or polygon) with its arrow tip, if the look has one.
std::string poly(std::vector<P2> ps, bool closed, const Look& l) {
    std::string tip;
    if (l.arrow && ps.size() >= 2 && !closed) {
        const P2 end = ps.back();
        std::size_t k = ps.size() - 2;
        while (k > 0 && norm(end - ps[k]) < 1e-9) --k;
        const Tip t = stealth(end, unit(end - ps[k]), l);
        // the line stops inside the tip: drop the points the tip covers
        while (ps.size() > 1 && norm(ps.back() - end) < norm(t.back - end) + 1e-9) ps.pop_back();
        ps.push_back(t.back);
        tip = t.path;
    }
    std::string pts;
    for (const P2& p : ps) pts += (pts.empty() ? "" : " ") + xy(p);
    std::string out = std::string("<") + (closed ? "polygon" : "polyline") + " points=\"" + pts + "\"" + stroke_attributes(l);
    if (!l.fill) out += " fill=\"none\"";
    return out + "/>" + tip;
}

/// A text centred at c (cm, y up), in runs: italic ones and scripts as tspans (a script at
/// 0.7 of the size, raised or lowered as TeX sets them, about 0.4 and 0.2 of the size).
std::string text(P2 c, const std::vector<TextRun>& runs, double size, const char* anchor = "middle") {
    std::string out = "<text x=\"" + coordinate_text(c.x) + "\" y=\"" + coordinate_text(-c.y) + "\" font-size=\"" + coordinate_text(size) +
                      "\" text-anchor=\"" + anchor + "\" dominant-baseline=\"central\">";
    for (const TextRun& r : runs) {
        std::string attributes;
        if (r.italic) attributes += " font-style=\"italic\"";
        if (r.script != TextRun::Script::none)
            attributes += " font-size=\"" + coordinate_text(0.7 * size) + "\" baseline-shift=\"" +
                          coordinate_text(r.script == TextRun::Script::super ? 0.38 * size : -0.2 * size) + "\"";
        out += attributes.empty() ? markup_escape(r.text) : "<tspan" + attributes + ">" + markup_escape(r.text) + "</tspan>";
    }
    return out + "</text>";
}

/// The width of a text of n characters at a size (cm), roughly: for the picture's bounds.
double text_width(const std::string& s, double size) {
    return 0.55 * size * static_cast<double>(code_points(s));
}

/// Where a text beside a point goes: its anchor point, its text-anchor and the box it takes.
struct Beside {
    P2 at;
    const char* anchor;
    Box box;
};
Beside beside(P2 p, Side side, double w, double h, double sep) {
    double dx = 0, dy = 0;
    const char* anchor = "middle";
    switch (side) {
    case Side::right: dx = sep, anchor = "start"; break;
    case Side::left: dx = -sep, anchor = "end"; break;
    case Side::above: dy = sep + h / 2; break;
    case Side::below: dy = -sep - h / 2; break;
    case Side::below_left: dx = -sep, dy = -sep - h / 2, anchor = "end"; break;
    case Side::below_right: dx = sep, dy = -sep - h / 2, anchor = "start"; break;
    case Side::above_left: dx = -sep, dy = sep + h / 2, anchor = "end"; break;
    }
    const P2 at{p.x + dx, p.y + dy};
    const double x0 = anchor[0] == 's' ? at.x : anchor[0] == 'e' ? at.x - w : at.x - w / 2;
    return {at, anchor, {x0, at.y - h / 2, x0 + w, at.y + h / 2}};
}

class Printer {
public:
    std::string body;
    std::optional<Box> bounds;

    void include(const Box& b) { bounds = bounds ? bounds->joined(b) : b; }
    void include(P2 p, double r = 0) { include(Box{p.x - r, p.y - r, p.x + r, p.y + r}); }

    void operator()(const Line& l) {
        const Look lk = look(l.pen);
        for (const P2& p : l.points) include(p, drawn_width(lk));
        body += poly(l.points, l.closed, lk) + "\n";
        if (!l.tip.empty() && !l.points.empty()) {
            const Beside b = beside(l.points.back(), l.tip_side, text_width(l.tip, kLabelSize), kLabelSize, kTipSep);
            include(b.box);
            body += text(b.at, {{l.tip, false}}, kLabelSize, b.anchor) + "\n";
        }
    }
    void operator()(const Vector& v) { (*this)(Line{v.pen, {{0, 0}, v.tip}}); }
    void operator()(const Circle& c) {
        const Look lk = look(c.pen);
        include({0, 0}, c.radius);
        body += "<circle cx=\"0\" cy=\"0\" r=\"" + coordinate_text(c.radius) + "\"" + stroke_attributes(lk) + " fill=\"none\"/>\n";
    }
    void operator()(const Arc& a) {
        const Look lk = look(a.pen);
        for (int k = 0; k <= 32; ++k) {
            const double t = a.from + (a.to - a.from) * k / 32;
            include({a.radius * std::cos(t), a.radius * std::sin(t)}, drawn_width(lk));
        }
        const double turn = a.to > a.from ? 1 : -1;
        double to = a.to;
        std::string tip;
        if (lk.arrow && a.radius > 0) {
            const P2 end{a.radius * std::cos(a.to), a.radius * std::sin(a.to)};
            const P2 u{-turn * std::sin(a.to), turn * std::cos(a.to)};
            const Tip t = stealth(end, u, lk);
            to -= turn * norm(t.back - end) / a.radius;
            tip = t.path;
        }
        const P2 s{a.radius * std::cos(a.from), a.radius * std::sin(a.from)}, e{a.radius * std::cos(to), a.radius * std::sin(to)};
        // y flipped: a counter-clockwise arc on paper is sweep-flag 0 in SVG
        const bool large = std::fabs(to - a.from) > kPi;
        body += "<path d=\"M" + xy(s) + " A" + coordinate_text(a.radius) + "," + coordinate_text(a.radius) + " 0 " + (large ? "1" : "0") + " " +
                (turn > 0 ? "0" : "1") + " " + xy(e) + "\"" + stroke_attributes(lk) + " fill=\"none\"/>" + tip + "\n";
    }
    void operator()(const Dot& d) {
        const double r = d.radius_pt * kPt;
        include(d.at, r);
        body += "<circle cx=\"" + coordinate_text(d.at.x) + "\" cy=\"" + coordinate_text(-d.at.y) + "\" r=\"" + coordinate_text(r) + "\"" +
                (d.hollow ? " fill=\"#fff\" stroke=\"#000\" stroke-width=\"" + coordinate_text(drawn_width(look(Pen::plain))) + "\""
                          : std::string(" fill=\"#000\" stroke=\"none\"")) +
                "/>\n";
    }
    void operator()(const FrameText& t) {
        const std::vector<TextRun> runs = unicode_math(t.text);
        const Beside b = beside(t.at, t.side, text_width(plain_text(runs), kTickSize), kTickSize, kTickSep);
        include(b.box);
        body += text(b.at, runs, kTickSize, b.anchor) + "\n";
    }
};

}  // namespace

std::string svg_caption(const Drawing& d) { return plain_text(unicode_prose(d.caption)); }

std::string svg_picture(const Drawing& d) {
    if (d.empty()) return "";
    Printer p;
    for (const Shape& s : d.shapes) std::visit(p, s);
    std::string labels, names;
    for (const PlacedLabel& l : d.labels) {
        p.include(l.box);
        const std::vector<TextRun> runs = unicode_math(l.math);
        labels += text({(l.box.x0 + l.box.x1) / 2, (l.box.y0 + l.box.y1) / 2}, runs, kLabelSize) + "\n";
        names += (names.empty() ? "" : ", ") + plain_text(runs);
    }
    const Box b = p.bounds->grown(0.1);
    const std::string caption = svg_caption(d);
    std::string description = "Diagram";
    if (!caption.empty()) description += ": " + caption;
    if (!names.empty()) description += ". Labelled " + names;
    description += ".";
    const double w = b.x1 - b.x0, h = b.y1 - b.y0;
    std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" + coordinate_text(b.x0) + " " + coordinate_text(-b.y1) + " " + coordinate_text(w) +
                      " " + coordinate_text(h) + "\" width=\"" + coordinate_text(w * kSvgPixelsPerCm) + "\" height=\"" + coordinate_text(h * kSvgPixelsPerCm) +
                      "\" role=\"img\" aria-label=\"" + markup_escape(description) +
                      "\" font-family=\"KaTeX_Main, 'Latin Modern Roman', 'DejaVu Serif', serif\" "
                      "stroke-linecap=\"round\" stroke-linejoin=\"round\">\n<title>" +
                      markup_escape(description) + "</title>\n";
    out += p.body;
    out += "<g fill=\"#000\">\n" + labels + "</g>\n</svg>\n";
    return out;
}

}  // namespace hamilton
