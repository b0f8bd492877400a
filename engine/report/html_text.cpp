#include "engine/report/html_text.h"

#include "engine/store/stored_input.h"

namespace jumpsweep::report {

std::string HtmlEscape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string HtmlPage(const std::string& title, const std::string& body, const std::string& root) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
         HtmlEscape(title) + "</title>\n<link rel=\"stylesheet\" href=\"" + root +
         "assets/report.css\">\n</head>\n<body>\n" + body + "</body>\n</html>\n";
}

std::string Key12(const std::string& key) { return store::CheckedRunKey(key).substr(0, 12); }

}  // namespace jumpsweep::report
