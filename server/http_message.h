// One HTTP request and its response as the routes see them, whatever carries them (server/http_transport.h).
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hamilton::server {

/// A request read off the wire: the method, the path and the query parameters
/// percent-decoded, the headers as sent, the whole body (at most the transport's limit).
struct HttpRequest {
    std::string method;  ///< "GET", "POST", … ("HEAD" is routed as "GET")
    std::string path;    ///< percent-decoded, without the query
    std::vector<std::pair<std::string, std::string>> params;   ///< the query, decoded ('+' is a space), in order
    std::vector<std::pair<std::string, std::string>> headers;  ///< names as sent
    std::string body;
    std::vector<std::string> matches;  ///< the route's regex groups; [0] is the whole path

    /// The first header of that name (case-insensitive), or "".
    std::string get_header_value(std::string_view name) const;
    bool has_header(std::string_view name) const;
    /// The first query parameter of that name, or "".
    std::string get_param_value(std::string_view name) const;
    bool has_param(std::string_view name) const;
};

/// What a route answers. The transport adds Content-Length, Connection and nothing else.
struct HttpResponse {
    int status = 200;
    std::vector<std::pair<std::string, std::string>> headers;
    std::string body;

    /// Replaces any header of that name (case-insensitive).
    void set_header(std::string_view name, std::string value);
    bool has_header(std::string_view name) const;
    std::string get_header_value(std::string_view name) const;
    void set_content(std::string content, std::string_view content_type);
    void set_redirect(std::string location, int redirect_status);
};

/// "%41+b" → "A b" with plus_is_space, "A+b" without; a malformed escape is kept as typed.
std::string percent_decode(std::string_view s, bool plus_is_space);

/// Splits a request target into its decoded path and query parameters.
void split_target(std::string_view target, HttpRequest& into);

}  // namespace hamilton::server
