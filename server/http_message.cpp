// The transport-neutral request and response: header look-up, percent-decoding, reason phrases.
#include "server/http_message.h"

#include <algorithm>
#include <cctype>

namespace hamilton::server {

namespace {

bool same_name(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
           });
}

template <class List>
auto find_named(List& list, std::string_view name, bool fold_case) {
    return std::find_if(list.begin(), list.end(),
                        [&](const auto& kv) { return fold_case ? same_name(kv.first, name) : kv.first == name; });
}

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

}  // namespace

std::string HttpRequest::get_header_value(std::string_view name) const {
    auto it = find_named(headers, name, true);
    return it == headers.end() ? std::string() : it->second;
}

bool HttpRequest::has_header(std::string_view name) const { return find_named(headers, name, true) != headers.end(); }

std::string HttpRequest::get_param_value(std::string_view name) const {
    auto it = find_named(params, name, false);
    return it == params.end() ? std::string() : it->second;
}

bool HttpRequest::has_param(std::string_view name) const { return find_named(params, name, false) != params.end(); }

void HttpResponse::set_header(std::string_view name, std::string value) {
    auto it = find_named(headers, name, true);
    if (it == headers.end()) headers.emplace_back(std::string(name), std::move(value));
    else it->second = std::move(value);
}

bool HttpResponse::has_header(std::string_view name) const { return find_named(headers, name, true) != headers.end(); }

std::string HttpResponse::get_header_value(std::string_view name) const {
    auto it = find_named(headers, name, true);
    return it == headers.end() ? std::string() : it->second;
}

void HttpResponse::set_content(std::string content, std::string_view content_type) {
    body = std::move(content);
    set_header("Content-Type", std::string(content_type));
}

void HttpResponse::set_redirect(std::string location, int redirect_status) {
    status = redirect_status;
    set_header("Location", std::move(location));
}

std::string percent_decode(std::string_view s, bool plus_is_space) {
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '%' && i + 2 < s.size()) {
            const int hi = hex_digit(s[i + 1]), lo = hex_digit(s[i + 2]);
            if (hi >= 0 && lo >= 0) {
                out += static_cast<char>(hi * 16 + lo);
                i += 2;
                continue;
            }
        }
        out += plus_is_space && s[i] == '+' ? ' ' : s[i];
    }
    return out;
}

void split_target(std::string_view target, HttpRequest& into) {
    const std::size_t q = target.find('?');
    into.path = percent_decode(target.substr(0, q), false);
    into.params.clear();
    if (q == std::string_view::npos) return;
    std::string_view query = target.substr(q + 1);
    while (!query.empty()) {
        const std::size_t amp = query.find('&');
        const std::string_view pair = query.substr(0, amp);
        if (!pair.empty()) {
            const std::size_t eq = pair.find('=');
            into.params.emplace_back(percent_decode(pair.substr(0, eq), true),
                                     eq == std::string_view::npos ? std::string() : percent_decode(pair.substr(eq + 1), true));
        }
        if (amp == std::string_view::npos) break;
        query.remove_prefix(amp + 1);
    }
}

}  // namespace hamilton::server
