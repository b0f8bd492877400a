// The HTML report's pieces: escaping, data: URIs, the SVG plot, a grid's
// cells with their run links.
#include <doctest/doctest.h>

#include <cmath>

#include "engine/report/html_page.h"
#include "engine/report/html_text.h"
#include "engine/report/svg_plot.h"

using namespace jumpsweep::report;

TEST_CASE("HtmlEscape escapes markup and quotes") {
  CHECK(HtmlEscape("a<b & \"c\" 'd'>") == "a&lt;b &amp; &quot;c&quot; &#39;d&#39;&gt;");
  CHECK(HtmlEscape("θ0=-90°") == "θ0=-90°");
}

TEST_CASE("DataUri is base64 (RFC 4648 test vectors)") {
  CHECK(DataUri("text/plain", "") == "data:text/plain;base64,");
  CHECK(DataUri("text/plain", "f") == "data:text/plain;base64,Zg==");
  CHECK(DataUri("text/plain", "fo") == "data:text/plain;base64,Zm8=");
  CHECK(DataUri("text/plain", "foo") == "data:text/plain;base64,Zm9v");
  CHECK(DataUri("text/plain", "foobar") == "data:text/plain;base64,Zm9vYmFy");
}

TEST_CASE("SvgLinePlot has a size, one path per series, gaps at NaN") {
  const std::string svg = SvgLinePlot("Angles <rad>", "t (s)", "rad", {0, 1, 2, 3},
                                      {{"hip", {0, 1, NAN, 2}}, {"knee", {1, 1, 1, 1}}});
  CHECK(svg.find("width=\"480\"") != std::string::npos);
  CHECK(svg.find("Angles &lt;rad&gt;") != std::string::npos);
  size_t paths = 0;
  for (size_t p = svg.find("<path"); p != std::string::npos; p = svg.find("<path", p + 1)) ++paths;
  CHECK(paths == 2);
  // hip: a line 0-1, then a new move after the gap.
  const size_t hip = svg.find("<path d=\"M");
  const std::string d = svg.substr(hip, svg.find('"', hip + 9) - hip);
  CHECK(d.find('M', 10) != std::string::npos);
}

TEST_CASE("GridHtml links cells with a run and marks the rest") {
  Grid g;
  g.title = "T";
  g.corner = "c";
  g.columns = {"a", "b"};
  g.row_labels = {"r"};
  const std::string key = "0123456789ab" + std::string(52, 'c');  // a run key: 64 hex digits
  g.cells = {{{"0.3000", "0.2500", key}, {"missing", "0.1000", ""}}};
  const std::string html = GridHtml(g, "t1");
  CHECK(html.find("href=\"runs/0123456789ab.html\"><span class=\"engine\">0.3000</span>") !=
        std::string::npos);
  CHECK(html.find("<span class=\"engine mark\">missing</span>") != std::string::npos);
  CHECK(html.find("paper <span class=\"paper-value\">0.1000</span>") != std::string::npos);
  CHECK(html.find("id=\"t1\"") != std::string::npos);
}

TEST_CASE("A run key names a page and a link only when it is 64 lowercase hex digits") {
  CHECK(Key12(std::string(64, 'a')) == std::string(12, 'a'));
  for (const std::string& bad : {std::string("0123456789abcdef"), "/tmp/x/PWN" + std::string(54, 'a'),
                                "../../../../" + std::string(52, 'a'), "<svg onload=" + std::string(52, 'a'),
                                std::string(64, 'A'), std::string(63, 'a') + "g", std::string(65, 'a')}) {
    CHECK_THROWS_AS(Key12(bad), jumpsweep::store::DbError);
  }
  Grid g;
  g.columns = {"a"};
  g.row_labels = {"r"};
  g.cells = {{{"1", "2", "<svg onload=" + std::string(52, 'a')}}};
  CHECK_THROWS_AS(GridHtml(g, "t"), jumpsweep::store::DbError);
}
