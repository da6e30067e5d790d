// Printing a Drawing as TikZ: each shape one \draw, \fill or \node line, labels after the shapes.
#include "generator/tikz_printer.h"

#include <cstdio>

namespace hamilton {

namespace {

std::string pt(P2 p) { return "(" + coordinate_text(p.x) + "," + coordinate_text(p.y) + ")"; }

const char* options(Pen pen) {
    switch (pen) {
    case Pen::plain: return "";
    case Pen::arrow: return "->";
    case Pen::thin_arrow: return "->, thin";
    case Pen::thick_arrow: return "->, thick";
    case Pen::bold_arrow: return "->, very thick";
    case Pen::gray_arrow: return "->, gray";
    case Pen::long_dashed_arrow: return "->, very thick, dash pattern=on 5pt off 2pt";
    case Pen::dotted_arrow: return "->, densely dotted, thick";
    case Pen::dashed: return "dashed";
    case Pen::thin_dashed: return "densely dashed, thin";
    case Pen::dotted: return "densely dotted";
    case Pen::face: return "thick, fill=black!12";
    case Pen::shaded_face: return "thick, dashed, fill=black!30, fill opacity=0.6";
    }
    return "";
}

/// "\draw[options]", or "\draw" for the plain pen.
std::string draw(Pen pen) {
    const std::string o = options(pen);
    return o.empty() ? "\\draw" : "\\draw[" + o + "]";
}

const char* side_name(Side s) {
    switch (s) {
    case Side::right: return "right";
    case Side::above: return "above";
    case Side::left: return "left";
    case Side::below: return "below";
    case Side::below_left: return "below left";
    case Side::below_right: return "below right";
    case Side::above_left: return "above left";
    }
    return "right";
}

std::string radius_pt(double r) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", r);
    return buf;
}

struct ShapePrinter {
    std::string operator()(const Line& l) const {
        std::string out = draw(l.pen) + " ";
        for (std::size_t k = 0; k < l.points.size(); ++k) out += (k ? " -- " : "") + pt(l.points[k]);
        if (l.closed) out += " -- cycle";
        if (!l.tip.empty()) out += std::string(" node[") + side_name(l.tip_side) + ", font=\\small] {" + l.tip + "}";
        return out + ";";
    }
    std::string operator()(const Vector& v) const { return draw(v.pen) + " (0,0) -- " + pt(v.tip) + ";"; }
    std::string operator()(const Circle& c) const { return draw(c.pen) + " (0,0) circle[radius=" + coordinate_text(c.radius) + "];"; }
    std::string operator()(const Arc& a) const {
        constexpr double kPi = 3.14159265358979323846;
        return draw(a.pen) + " " + pt({a.radius * std::cos(a.from), a.radius * std::sin(a.from)}) +
               " arc[start angle=" + coordinate_text(a.from * 180 / kPi) + ", end angle=" + coordinate_text(a.to * 180 / kPi) +
               ", radius=" + coordinate_text(a.radius) + "];";
    }
    std::string operator()(const Dot& d) const {
        return std::string(d.hollow ? "\\filldraw[fill=white] " : "\\fill ") + pt(d.at) + " circle[radius=" +
               radius_pt(d.radius_pt) + "pt];";
    }
    std::string operator()(const FrameText& t) const {
        const std::string at = t.at.x == 0 && t.at.y == 0 ? "(0,0)" : pt(t.at);
        return std::string("\\node[") + side_name(t.side) + ", font=\\scriptsize, inner sep=1.5pt] at " + at + " {$" +
               t.text + "$};";
    }
};

}  // namespace

std::string tikz_picture(const Drawing& d) {
    if (d.empty()) return "";
    std::string out = "\\begin{tikzpicture}[line cap=round, line join=round, >=stealth]\n";
    for (const Shape& s : d.shapes) out += "  " + std::visit(ShapePrinter{}, s) + "\n";
    for (const PlacedLabel& l : d.labels)
        out += "  \\node[anchor=" + coordinate_text(l.anchor) + ", inner sep=1pt, font=\\small] at " + pt(l.at) + " {\\(" + l.math +
               "\\)};\n";
    if (!d.caption.empty())
        out += "  \\node[below=2pt, font=\\small] at (current bounding box.south) {" + d.caption + "};\n";
    out += "\\end{tikzpicture}\n";
    return out;
}

}  // namespace hamilton
