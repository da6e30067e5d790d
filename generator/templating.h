// The generator's templates, rendered one way for every document (internal to generator/:
// it shows the mustache library the room links privately).
#pragma once

#include <kainjow/mustache.hpp>

#include <filesystem>
#include <string>

namespace hamilton {

/// A template's text; TemplateError when it cannot be read.
std::string read_template(const std::filesystem::path& p);

/// `tmpl_text` rendered with `d`: tags are << >> (a template may set its own delimiters with a
/// leading {{=… …=}} tag), a plain tag's value is escaped as prose, the output starts at its
/// first line of content. TemplateError for a template the library refuses.
std::string render_template(const std::string& tmpl_text, const std::string& name, const kainjow::mustache::data& d);

}  // namespace hamilton
