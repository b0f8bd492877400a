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

std::string DataUri(const std::string& mime, const std::string& bytes) {
  static const char* const kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out = "data:" + mime + ";base64,";
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 |
                       static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += kAlphabet[(v >> s) & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

namespace {

const char* const kStyle = R"(
body { font-family: sans-serif; margin: 1.5em; max-width: 80em; color: #111; }
table { border-collapse: collapse; margin: 0.5em 0 1em; }
th, td { border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: right; overflow-wrap: anywhere; }
table { max-width: 100%; }
details summary { cursor: pointer; color: #333; }
code.long { display: block; text-align: left; overflow-wrap: anywhere; white-space: normal; font-size: 85%; }
th { background: #eee; }
th[scope=row] { text-align: left; }
caption { font-weight: bold; text-align: left; padding: 0.3em 0; }
.paper { color: #555; font-size: 90%; }
.mark { color: #a00; font-weight: bold; }
.heat td { min-width: 5em; text-align: center; }
.heat td.best { outline: 3px solid #c0392b; outline-offset: -3px; font-weight: bold; }
.heat-scale { display: flex; align-items: center; gap: 0.5em; margin: 0.2em 0 1.2em; font-size: 0.9em; }
.heat-scale .bar { width: 12em; height: 0.9em; border: 1px solid #999;
  background: linear-gradient(to right, #ffffff, #4187ff); }
.heat a { color: #000; }
ul.notes { font-size: 90%; color: #333; }
figure { display: inline-block; margin: 0.5em; }
figcaption { font-size: 90%; }
.film { display: flex; flex-wrap: wrap; gap: 0.5em; align-items: flex-end; }
.film figure { margin: 0; text-align: center; }
svg { max-width: 100%; height: auto; }
svg.motion { display: block; border: 1px solid #ccc; }
section.card { border: 2px solid #1f77b4; border-radius: 6px; padding: 0.3em 0.8em; margin: 0.5em 0 1em; max-width: 60em; }
table.card { margin: 0; }
table.card td { text-align: left; }
.card-value { font-size: 130%; }
ul.violations { margin: 0.2em 0; padding-left: 1.2em; }
figure.timeline { display: block; }
figure.timeline figcaption { max-width: 480px; }
.m-ground { stroke: #666; stroke-width: 6; }
.m-com { fill: none; stroke: #ff7f0e; stroke-width: 4; stroke-dasharray: 12 8; }
.m-foot { fill: #555; stroke: #555; stroke-width: 6; stroke-linejoin: round; }
.m-leg { fill: none; stroke: #1f77b4; stroke-width: 16; stroke-linejoin: round; stroke-linecap: round; }
.m-joint { fill: #fff; stroke: #1f77b4; stroke-width: 5; }
.m-spring { stroke: #2ca02c; stroke-width: 8; stroke-dasharray: 10 5; }
.m-force { fill: none; stroke: #d62728; stroke-width: 6; }
.m-dot { fill: #ff7f0e; }
p.legend { font-size: 90%; color: #333; max-width: 60em; }
)";

}  // namespace

std::string HtmlPage(const std::string& title, const std::string& body) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
         HtmlEscape(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n" + body +
         "</body>\n</html>\n";
}

std::string Key12(const std::string& key) { return store::CheckedRunKey(key).substr(0, 12); }

}  // namespace jumpsweep::report
