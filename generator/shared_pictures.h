// TikZ pictures that recur across the files of one template, typeset once per run and placed as images.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace hamilton {

/// A variant's diagrams of an exercise with fixed parameters are the same picture in every
/// variant: typesetting one takes pdflatex about 25 ms, and a class's solutions hold
/// hundreds. Such a picture is typeset once, as a page of its own size in a pictures
/// document, and each file places that page where its text had the picture (pdfTeX's
/// \pdfximage: the same drawing, the same box). The handed-out .tex files are not changed;
/// the build compiles a copy of each (with_shared_pictures) in which each shared picture is
/// wrapped, with its own text kept as the fallback, so that the copy typesets it as it
/// stands wherever the font there is not the one the pictures document used.
struct PictureDocument {
    std::string name;                   ///< "pictures-solutions": its .tex, .pdf and .log in the build folder
    std::size_t preamble_from = 0;      ///< the file whose preamble it is typeset with
    std::vector<std::string> pictures;  ///< page k + 1 holds pictures[k]
};

/// One shared picture in a file: the span of its `\begin{tikzpicture}…\end{tikzpicture}`.
struct PicturePlace {
    std::size_t begin = 0;
    std::size_t end = 0;
    std::size_t page = 0;  ///< its page in the file's pictures document, from 1
};

struct SharedPictures {
    std::vector<PictureDocument> documents;
    std::vector<int> document_of;                   ///< per file: the index of its document, or -1
    std::vector<std::vector<PicturePlace>> places;  ///< per file, in the order of its text
};

/// The pictures of the document bodies of `texts` that occur more than once among the
/// files of one kind (`kinds[k]`: the template the file was made from, "sheet" for
/// sheet-07.tex, and after a '/' anything else that must agree, such as its preamble), one
/// document per kind that has any, named after the template ("pictures-sheet"). A picture is shared only when no
/// comment, reference, counter or input in it could make it differ from place to place,
/// and a file whose body sets TikZ options outside its pictures shares none.
SharedPictures find_shared_pictures(const std::vector<std::string>& texts, const std::vector<std::string>& kinds);

/// The kind of a generated file: its name without the variant number and extension
/// ("solutions-12.tex" → "solutions", "answers.tex" → "answers").
std::string file_kind(const std::string& tex_name);

/// The build folder's file that defines the wrapper and the font context it compares
/// (written once per build; both the pictures documents and the copies read it).
inline constexpr const char* kSharedPicturesTexFile = "hamilton-shared-pictures.tex";
std::string shared_pictures_kernel();

/// The text of `doc`'s pictures document, given the text of the file it takes its preamble
/// from: that preamble, then each picture shipped as a page of exactly its size, and in the
/// log the font context and each page's depth (read back by read_picture_log).
std::string pictures_document_text(const PictureDocument& doc, const std::string& preamble_source);

/// What a pictures document's log says: the font context its pictures were typeset in and
/// each page's depth in sp; `ok` false when the log lacks any of them.
struct PictureLog {
    bool ok = false;
    std::string context;
    std::vector<long> depths;
};
PictureLog read_picture_log(const std::string& log, std::size_t pages);

/// `text` with each place wrapped to show `pdf`'s page in its stead, every line where it
/// was: the copy's line numbers (in its log's warnings) are the original's.
std::string with_shared_pictures(const std::string& text, const std::vector<PicturePlace>& places, const std::string& pdf,
                                 const PictureLog& log);

}  // namespace hamilton
