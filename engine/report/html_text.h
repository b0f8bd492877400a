// Small helpers for the HTML report: escaping, the page frame.
#pragma once

#include <string>

namespace jumpsweep::report {

// `s` with & < > " ' escaped for HTML text and attribute values.
std::string HtmlEscape(const std::string& s);

// A complete page: doctype, charset, title, a link to the report's shared
// style sheet `root`assets/report.css (`root`: "" for index.html, "../" for
// a run page), then `body` (already HTML).
std::string HtmlPage(const std::string& title, const std::string& body, const std::string& root);

// The first 12 hex digits of a run key: its page is runs/<key12>.html.
// A key read from a database names a file and a link only once checked:
// anything but 64 lowercase hex digits throws store::DbError.
std::string Key12(const std::string& key);

}  // namespace jumpsweep::report
