// Finding the pictures that recur, the document that typesets each once, and the copies that place them.
#include "generator/shared_pictures.h"

#include <cctype>
#include <cstdlib>
#include <map>
#include <set>
#include <string_view>

namespace hamilton {

namespace {

constexpr std::string_view kBeginDocument = "\\begin{document}";
constexpr std::string_view kBeginPicture = "\\begin{tikzpicture}";
constexpr std::string_view kEndPicture = "\\end{tikzpicture}";

/// A control word that makes a picture depend on where it stands (a reference or counter
/// its text, an input its source; a link would be lost in an image), so it is not shared.
bool place_dependent(std::string_view name) {
    static const std::set<std::string_view> words = {
        "label", "ref",      "pageref", "eqref", "cite",     "the",       "value",     "arabic",   "roman",
        "Roman", "alph",     "Alph",    "fnsymbol", "number", "romannumeral", "today", "jobname", "input",
        "include", "footnote", "index", "write", "immediate", "href",      "url",       "stepcounter",
        "refstepcounter", "addtocounter", "setcounter", "special", "marginpar"};
    const auto starts = [&](std::string_view prefix) { return name.substr(0, prefix.size()) == prefix; };
    if (words.count(name) || starts("hyper") || starts("pdf") || name.find("mark") != std::string_view::npos) return true;
    // \thepage, \theexercise: a counter's value; \theta and \therefore are letters of maths
    return starts("the") && name != "theta" && name != "Theta" && name != "therefore";
}

/// TikZ options that draw outside the picture's box or relative to the page.
constexpr std::string_view kOutsideTheBox[] = {"overlay", "remember picture", "use as bounding box", "trim left", "trim right"};

/// True when the picture can be typeset apart from its place: no comment (which could
/// hide its end), no place-dependent control word, and nothing drawn far outside its box
/// (a placed page shows kPictureMarginCm around it).
bool shareable_picture(std::string_view picture) {
    for (std::string_view option : kOutsideTheBox)
        if (picture.find(option) != std::string_view::npos) return false;
    for (std::size_t k = 0; k < picture.size(); ++k) {
        if (picture[k] == '%') return false;
        if (picture[k] != '\\') continue;
        std::size_t end = k + 1;
        while (end < picture.size() && std::isalpha(static_cast<unsigned char>(picture[end]))) ++end;
        if (end == k + 1) {
            ++k;  // \% \\ \{ …: a control symbol
            continue;
        }
        if (place_dependent(picture.substr(k + 1, end - k - 1))) return false;
        k = end - 1;
    }
    return true;
}

/// TikZ settings in a body outside its pictures, which a pictures document would not see.
constexpr std::string_view kTikzSettings[] = {"\\tikzset", "\\tikzstyle", "\\pgfkeys", "\\pgfset", "\\usetikzlibrary",
                                              "\\pgfdeclare", "\\tikzdeclare"};

/// True when text[pos] is inside a comment: an unescaped % earlier on its line.
bool in_comment(const std::string& text, std::size_t pos) {
    const std::size_t line = text.rfind('\n', pos == 0 ? 0 : pos - 1);
    for (std::size_t k = line == std::string::npos ? 0 : line + 1; k < pos; ++k) {
        if (text[k] == '\\') ++k;  // \% and \\ are not comments
        else if (text[k] == '%') return true;
    }
    return false;
}

/// The position of the document's `\begin{document}` (not in a comment), or npos.
std::size_t begin_document(const std::string& text) {
    for (std::size_t at = text.find(kBeginDocument); at != std::string::npos; at = text.find(kBeginDocument, at + 1))
        if (!in_comment(text, at)) return at;
    return std::string::npos;
}

/// The margin of a shared picture's page, in cm.
constexpr int kPictureMarginCm = 2;

bool holds_any(std::string_view text, const std::string_view* words, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k)
        if (text.find(words[k]) != std::string_view::npos) return true;
    return false;
}

struct Found {
    std::size_t begin = 0, end = 0;
    bool shareable = false;
};

/// Every outermost picture of the body; none when the pictures do not balance.
std::vector<Found> pictures_in_body(const std::string& text, std::size_t body) {
    std::vector<Found> out;
    std::size_t at = text.find(kBeginPicture, body);
    while (at != std::string::npos) {
        if (in_comment(text, at)) {
            at = text.find(kBeginPicture, at + 1);
            continue;
        }
        int depth = 1;
        bool nested = false;
        std::size_t pos = at + kBeginPicture.size();
        while (depth > 0) {
            const std::size_t b = text.find(kBeginPicture, pos), e = text.find(kEndPicture, pos);
            if (e == std::string::npos) return {};
            if (b < e) {
                ++depth;
                nested = true;
                pos = b + kBeginPicture.size();
            } else {
                --depth;
                pos = e + kEndPicture.size();
            }
        }
        const std::string_view picture(text.data() + at, pos - at);
        out.push_back({at, pos, !nested && shareable_picture(picture)});
        at = text.find(kBeginPicture, pos);
    }
    return out;
}

/// The body outside its pictures sets TikZ options.
bool sets_tikz_outside_pictures(const std::string& text, std::size_t body, const std::vector<Found>& pictures) {
    std::size_t from = body;
    for (const Found& p : pictures) {
        if (holds_any(std::string_view(text.data() + from, p.begin - from), kTikzSettings, std::size(kTikzSettings))) return true;
        from = p.end;
    }
    return holds_any(std::string_view(text.data() + from, text.size() - from), kTikzSettings, std::size(kTikzSettings));
}

/// A string the copies can carry in a \def: no TeX specials.
bool plain_context(const std::string& s) {
    return !s.empty() && s.find_first_of("\\{}#%$&^_~\n") == std::string::npos;
}

}  // namespace

std::string file_kind(const std::string& tex_name) {
    std::string s = tex_name.substr(0, tex_name.rfind('.'));
    std::size_t digits = s.size();
    while (digits > 0 && s[digits - 1] >= '0' && s[digits - 1] <= '9') --digits;
    if (digits < s.size() && digits > 0 && s[digits - 1] == '-') return s.substr(0, digits - 1);
    return s;
}

SharedPictures find_shared_pictures(const std::vector<std::string>& texts, const std::vector<std::string>& kinds) {
    const std::size_t n = texts.size();
    SharedPictures out;
    out.document_of.assign(n, -1);
    out.places.resize(n);
    std::vector<std::vector<Found>> found(n);
    std::map<std::string, std::vector<std::size_t>> files_of_kind;
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t body = begin_document(texts[k]);
        if (body == std::string::npos) continue;
        found[k] = pictures_in_body(texts[k], body + kBeginDocument.size());
        if (sets_tikz_outside_pictures(texts[k], body, found[k])) found[k].clear();
        files_of_kind[kinds[k]].push_back(k);
    }
    std::map<std::string, int> names;
    for (const auto& [kind, files] : files_of_kind) {
        std::map<std::string_view, int> uses;
        for (std::size_t k : files)
            for (const Found& p : found[k])
                if (p.shareable) ++uses[std::string_view(texts[k]).substr(p.begin, p.end - p.begin)];
        PictureDocument doc;
        doc.preamble_from = files.front();
        std::map<std::string_view, std::size_t> page_of;
        for (std::size_t k : files)
            for (const Found& p : found[k]) {
                const std::string_view picture = std::string_view(texts[k]).substr(p.begin, p.end - p.begin);
                if (!p.shareable || uses[picture] < 2) continue;
                auto [it, fresh] = page_of.emplace(picture, doc.pictures.size() + 1);
                if (fresh) doc.pictures.emplace_back(picture);
                out.places[k].push_back({p.begin, p.end, it->second});
            }
        if (doc.pictures.empty()) continue;
        std::string name = "pictures-" + kind.substr(0, kind.find('/'));
        if (const int seen = names[name]++; seen > 0) name += "-" + std::to_string(seen + 1);
        doc.name = name;
        for (std::size_t k : files)
            if (!out.places[k].empty()) out.document_of[k] = static_cast<int>(out.documents.size());
        out.documents.push_back(std::move(doc));
    }
    return out;
}

std::string shared_pictures_kernel() {
    // \pdfstrcmp expands both sides: the font (encoding, family, series, shape, size, math
    // version) and the colour where the picture stands, against the pictures document's
    std::string kernel = R"TEX(\makeatletter
\def\hamilton@picturecontext{\f@encoding/\f@family/\f@series/\f@shape/\f@size/\math@version\ifdefined\current@color/\current@color\fi}
\long\def\hamiltonsharedpicture#1#2#3{%
  \ifnum\pdfstrcmp{\hamilton@picturecontext}{\hamiltonpicturecontext}=\z@
    \expandafter\@firstoftwo\else\expandafter\@secondoftwo\fi
  {\hamilton@placepicture{#1}{#2}}%
  {#3}}
% A page is the picture with a margin on every side (TikZ leaves half a line's width and
% arrow tips outside its box, which a page of exactly its size would clip), placed back to
% the picture's own width, height and depth
\newdimen\hamilton@margin \hamilton@margin=@MARGIN@cm
\def\hamilton@placepicture#1#2{%
  \leavevmode
  \setbox\z@\hbox{\pdfximage page #1 {\hamiltonpicturepdf}\pdfrefximage\pdflastximage}%
  \setbox\tw@\hbox to \dimexpr\wd\z@-2\hamilton@margin\relax{\kern-\hamilton@margin\lower\dimexpr#2sp+\hamilton@margin\relax\box\z@\hss}%
  \ht\tw@\dimexpr\ht\tw@-\hamilton@margin\relax \dp\tw@#2sp
  \box\tw@}
\long\def\hamiltonshippicture#1{%
  \setbox\z@\hbox{#1}%
  \pdfpagewidth\dimexpr\wd\z@+2\hamilton@margin\relax \pdfpageheight\dimexpr\ht\z@+\dp\z@+2\hamilton@margin\relax
  \typeout{hamilton-picture-depth:\number\dp\z@}%
  \csname tex_shipout:D\endcsname\vbox{\kern\hamilton@margin\hbox{\kern\hamilton@margin\box\z@}}}
\def\hamiltonpicturesbegin{\pdfhorigin\z@ \pdfvorigin\z@ \typeout{hamilton-picture-context:\hamilton@picturecontext}}
\makeatother
)TEX";
    kernel.replace(kernel.find("@MARGIN@"), 8, std::to_string(kPictureMarginCm));
    return kernel;
}

std::string pictures_document_text(const PictureDocument& doc, const std::string& preamble_source) {
    const std::size_t body = begin_document(preamble_source);
    const std::size_t line = body == std::string::npos ? std::string::npos : preamble_source.rfind('\n', body);
    std::string out = line == std::string::npos ? std::string() : preamble_source.substr(0, line + 1);
    out += std::string(kBeginDocument) + "\\input{" + kSharedPicturesTexFile + "}\\hamiltonpicturesbegin\n";
    for (const std::string& p : doc.pictures) out += "\\hamiltonshippicture{" + p + "}\n";
    out += "\\end{document}\n";
    return out;
}

PictureLog read_picture_log(const std::string& log, std::size_t pages) {
    static const std::string context = "hamilton-picture-context:", depth = "hamilton-picture-depth:";
    PictureLog out;
    std::size_t pos = 0;
    while (pos < log.size()) {
        const std::size_t end = std::min(log.find('\n', pos), log.size());
        const std::string_view line(log.data() + pos, end - pos);
        if (line.substr(0, context.size()) == context) out.context = std::string(line.substr(context.size()));
        else if (line.substr(0, depth.size()) == depth)
            out.depths.push_back(std::strtol(std::string(line.substr(depth.size())).c_str(), nullptr, 10));
        pos = end + 1;
    }
    out.ok = plain_context(out.context) && out.depths.size() == pages;
    return out;
}

std::string with_shared_pictures(const std::string& text, const std::vector<PicturePlace>& places, const std::string& pdf,
                                 const PictureLog& log) {
    const std::size_t body = begin_document(text);
    if (body == std::string::npos || !log.ok || places.empty()) return text;
    std::string out = text;
    // from the end, so that each place's offsets still hold
    for (auto p = places.rbegin(); p != places.rend(); ++p) {
        out.insert(p->end, "}");
        out.insert(p->begin, "\\hamiltonsharedpicture{" + std::to_string(p->page) + "}{" +
                                 std::to_string(log.depths.at(p->page - 1)) + "}{");
    }
    out.insert(body, "\\def\\hamiltonpicturepdf{" + pdf + "}\\def\\hamiltonpicturecontext{" + log.context + "}\\input{" +
                         kSharedPicturesTexFile + "}");
    return out;
}

}  // namespace hamilton
