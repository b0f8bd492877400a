// Stored input: run keys, their spec's hash, strict stored JSON.
#include "engine/store/stored_input.h"

#include <doctest/doctest.h>

#include "tests/store/store_fixture.h"

using namespace jumpsweep;
using namespace jumpsweep::store;
using namespace jumpsweep::store_test;

TEST_CASE("stored input: run keys, their spec's hash, strict stored JSON") {
  const auto [key, spec] = Run(1000);
  CHECK(IsRunKey(key));
  CHECK(KeyMatchesSpec(key, spec));
  CHECK_FALSE(KeyMatchesSpec(key, spec + " "));
  CHECK_FALSE(KeyMatchesSpec(Run(2000).first, spec));
  CHECK(KeyMatchesSpec(RunKeyOfText(spec, "1"), spec));  // an earlier model's run
  CHECK(KeyMatchesSpec(RunKeyOfText(spec, "6"), spec));  // a newer binary's shard
  for (const std::string& bad :
       {std::string(), key.substr(1), key + "0", std::string(64, 'A'),
        "../../../../" + key.substr(12), "/tmp/x/PWN.." + key.substr(12)}) {
    CHECK_FALSE(IsRunKey(bad));
    CHECK_THROWS_AS(CheckedRunKey(bad), DbError);
  }
  CHECK(ParseStoredJson("", "x").is_null());
  CHECK(ParseStoredJson("[1, 2]", "x") == nlohmann::json::array({1, 2}));
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  CHECK(ErrorOf([&] {
          ParseStoredJson(deep, "run x's spec_json");
        }).find("nested deeper than 64") != std::string::npos);
  CHECK(ParseStoredJsonOrDiscarded(deep).is_discarded());
  CHECK(ParseStoredJsonOrDiscarded("{\"a\": 1, \"a\": 2}").is_discarded());  // duplicate keys
  CHECK(ParseStoredJsonOrDiscarded("NaN").is_discarded());
}
