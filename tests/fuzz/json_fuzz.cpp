// libFuzzer harness: the strict JSON reader (engine/sweep/strict_json.h).
// ParseStrictJson documents no exception: bad input is an issue and
// nullopt. Checked for every input:
//   - nullopt comes with at least one issue;
//   - an accepted document is at most 64 levels deep, equals what
//     nlohmann's own parser reads when there was no duplicate key, and its
//     dump (compact, indented, ASCII-escaped) parses back strictly, with no
//     issue, to the same value;
//   - every issue names where it is and what is wrong.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/sweep/strict_json.h"
#include "tests/fuzz/fuzz_check.h"

namespace {

using OJson = nlohmann::ordered_json;

int Depth(const OJson& v) {
  int deepest = 0;
  if (v.is_structured()) {
    for (const OJson& child : v) deepest = std::max(deepest, Depth(child));
    return deepest + 1;
  }
  return 0;
}

void CheckReparses(const OJson& doc, const std::string& text) {
  std::vector<jumpsweep::SpecIssue> issues;
  const auto again = jumpsweep::ParseStrictJson(text, "dump", &issues);
  FUZZ_CHECK(again.has_value(), "a dump does not parse: " + text.substr(0, 200));
  FUZZ_CHECK(issues.empty(), "a dump has issues: " + issues[0].message);
  FUZZ_CHECK(*again == doc, "a dump reads back different: " + text.substr(0, 200));
  FUZZ_CHECK(again->dump() == doc.dump(), "a dump's dump differs: " + text.substr(0, 200));
}

void Check(const std::string& text) {
  std::vector<jumpsweep::SpecIssue> issues;
  const auto doc = jumpsweep::ParseStrictJson(text, "f.json", &issues);
  for (const auto& issue : issues) {
    FUZZ_CHECK(issue.key.rfind("f.json", 0) == 0, "issue key without the file: " + issue.key);
    FUZZ_CHECK(!issue.message.empty(), "issue without a message at " + issue.key);
  }
  if (!doc) {
    FUZZ_CHECK(!issues.empty(), "refused without an issue");
    return;
  }
  FUZZ_CHECK(Depth(*doc) <= 64, "accepted a document " + std::to_string(Depth(*doc)) + " deep");
  if (issues.empty()) {
    // No duplicate key: exactly what the lenient parser reads.
    const OJson plain = OJson::parse(text);
    FUZZ_CHECK(plain == *doc, "differs from nlohmann's parse");
  }
  CheckReparses(*doc, doc->dump());
  CheckReparses(*doc, doc->dump(2));
  CheckReparses(*doc, doc->dump(-1, ' ', /*ensure_ascii=*/true));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    Check(text);
  } catch (const std::exception& e) {
    FuzzUnexpected("ParseStrictJson", &e);
  } catch (...) {
    FuzzUnexpected("ParseStrictJson", nullptr);
  }
  return 0;
}
