// libFuzzer harness: a sweep file's text (engine/sweep/sweep.h LoadSweepText),
// parsed, validated and expanded to runs. The file is "<tmp>/fuzz.json" in a
// temporary directory holding a few fixed sweep files to include (a.json,
// sub/b.json including ../a.json, self.json including itself, bad.json, a
// directory dir.json); inputs whose includes could leave that directory (an
// absolute path or a ".." component) are skipped. The documented bad-input
// exception is SpecError; anything else aborts. Checked for every input:
//   - a refused file has issues, each with a location and a message;
//   - an accepted one has a valid name, 1..64 runs (the harness's limit)
//     with unique keys, each run's key and canonical JSON are those of its
//     spec, the canonical JSON resolves to the same run (a fixed point) and
//     holds no -0; the document re-serialized (nlohmann dump) expands to the
//     same runs in the same order.
#include <stdlib.h>

#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "engine/sweep/strict_json.h"
#include "engine/sweep/sweep.h"
#include "tests/fuzz/fuzz_check.h"

namespace {

namespace fs = std::filesystem;
using jumpsweep::SpecError;
using jumpsweep::Sweep;

constexpr size_t kMaxRuns = 64;

struct Fixture {
  fs::path dir;
  Fixture() {
    std::string tmpl = (fs::temp_directory_path() / "jumpsweep_sweep_fuzz_XXXXXX").string();
    FUZZ_CHECK(mkdtemp(tmpl.data()) != nullptr, "mkdtemp");
    dir = tmpl;
    Write("a.json", R"({"name": "a", "grid": {"spring.stiffness": [1000, 2000]}})");
    Write("self.json", R"({"name": "self", "base": {}, "include": ["self.json"]})");
    Write("bad.json", R"({"name": "bad", "base": {"robot": "biarticular",)");
    fs::create_directories(dir / "sub");
    Write("sub/b.json",
          R"({"name": "b", "base": {"robot": "conventional"}, "include": ["../a.json"]})");
    fs::create_directories(dir / "dir.json");
  }
  ~Fixture() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  void Write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
  }
};

// True when an include of the document could name a file outside the fixture.
bool IncludesLeave(const std::string& text) {
  std::vector<jumpsweep::SpecIssue> ignored;
  const auto doc = jumpsweep::ParseStrictJson(text, "", &ignored);
  if (!doc || !doc->is_object() || !doc->contains("include")) return false;
  const auto& include = (*doc)["include"];
  if (!include.is_array()) return false;
  for (const auto& item : include) {
    if (!item.is_string()) continue;
    const fs::path p(item.get<std::string>());
    if (p.is_absolute() || p.has_root_name() || p.has_root_directory()) return true;
    for (const fs::path& part : p) {
      if (part == "..") return true;
    }
  }
  return false;
}

bool HasNegativeZero(const nlohmann::json& j) {
  if (j.is_number_float()) return j.get<double>() == 0.0 && std::signbit(j.get<double>());
  if (j.is_structured()) {
    for (const auto& x : j) {
      if (HasNegativeZero(x)) return true;
    }
  }
  return false;
}

bool ValidName(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-')) {
      return false;
    }
  }
  return true;
}

// nullopt-like: false when the file is refused (SpecError, checked here).
bool Load(const std::string& text, const std::string& path, Sweep* out) {
  jumpsweep::SweepOptions opts;
  opts.max_runs = kMaxRuns;
  try {
    *out = jumpsweep::LoadSweepText(text, path, opts);
    return true;
  } catch (const SpecError& e) {
    FUZZ_CHECK(!e.issues().empty(), "SpecError without issues");
    for (const auto& issue : e.issues()) {
      FUZZ_CHECK(!issue.key.empty(), "an issue without a location: " + issue.message);
      FUZZ_CHECK(!issue.message.empty(), "an issue without a message at " + issue.key);
    }
    return false;
  }
}

void Check(const Fixture& fx, const std::string& text) {
  if (IncludesLeave(text)) return;
  const std::string path = (fx.dir / "fuzz.json").string();
  Sweep sweep;
  if (!Load(text, path, &sweep)) return;

  FUZZ_CHECK(ValidName(sweep.name), "accepted name '" + sweep.name + "'");
  FUZZ_CHECK(!sweep.runs.empty(), "accepted a sweep without runs");
  FUZZ_CHECK(sweep.runs.size() <= kMaxRuns, std::to_string(sweep.runs.size()) + " runs");
  FUZZ_CHECK(sweep.expanded_count >= static_cast<int>(sweep.runs.size()), "expanded_count");
  std::set<std::string> keys;
  for (size_t i = 0; i < sweep.runs.size(); ++i) {
    const jumpsweep::SweepRun& run = sweep.runs[i];
    FUZZ_CHECK(keys.insert(run.key).second, "run key twice: " + run.key);
    FUZZ_CHECK(run.key == jumpsweep::RunKey(run.spec), "key is not the spec's: " + run.key);
    FUZZ_CHECK(run.canonical == jumpsweep::CanonicalJson(run.spec),
               "canonical JSON is not the spec's: " + run.key);
    FUZZ_CHECK(!HasNegativeZero(run.canonical), "-0 in " + run.canonical.dump());
    if (i < 4) {  // the fixed point, on a few runs (each costs a resolve)
      const jumpsweep::RunSpec again = jumpsweep::ResolveRunSpec(run.canonical);
      FUZZ_CHECK(jumpsweep::RunKey(again) == run.key,
                 "canonical JSON resolves to another run: " + run.canonical.dump());
      FUZZ_CHECK(jumpsweep::CanonicalJson(again) == run.canonical,
                 "canonical JSON not a fixed point");
    }
  }

  // Re-serialized, the same sweep.
  std::vector<jumpsweep::SpecIssue> issues;
  const auto doc = jumpsweep::ParseStrictJson(text, path, &issues);
  FUZZ_CHECK(doc && issues.empty(), "accepted, but the strict reader has issues");
  Sweep again;
  const std::string dumped = doc->dump();
  FUZZ_CHECK(Load(dumped, path, &again), "its dump is refused: " + dumped.substr(0, 300));
  FUZZ_CHECK(again.name == sweep.name && again.title == sweep.title, "name or title changed");
  FUZZ_CHECK(again.expanded_count == sweep.expanded_count, "expanded_count changed");
  FUZZ_CHECK(again.runs.size() == sweep.runs.size(), "run count changed");
  for (size_t i = 0; i < sweep.runs.size(); ++i) {
    FUZZ_CHECK(again.runs[i].key == sweep.runs[i].key, "run " + std::to_string(i) + " changed");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const Fixture fixture;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    Check(fixture, text);
  } catch (const std::exception& e) {
    FuzzUnexpected("LoadSweepText", &e);
  } catch (...) {
    FuzzUnexpected("LoadSweepText", nullptr);
  }
  return 0;
}
