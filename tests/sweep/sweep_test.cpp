// Sweep files: expansion (grid, zip, cases, include), dedup, determinism and
// validation messages (engine/sweep/sweep.h).
#include "engine/sweep/sweep.h"

#include <doctest/doctest.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <limits>
#include <fstream>
#include <set>

using namespace jumpsweep;
namespace fs = std::filesystem;

namespace {

const std::string kSweeps = JUMPSWEEP_SWEEPS_DIR;

// A fresh temporary folder, removed with its files at scope exit.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "sweep_test_XXXXXX").string();
    dir_ = mkdtemp(tmpl.data());
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  // Writes `text` to `name` in this folder; returns its path.
  std::string Write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }

 private:
  fs::path dir_;
};

// The SpecError LoadSweep throws for `path`. A file that loads fails the
// calling test here (a try/catch around LoadSweep alone would pass silently).
SpecError LoadError(const std::string& path, const SweepOptions& opts = {}) {
  try {
    LoadSweep(path, opts);
  } catch (const SpecError& e) {
    return e;
  }
  FAIL("LoadSweep(\"" << path << "\") did not throw");
  return SpecError(std::vector<SpecIssue>{});  // not reached: FAIL throws
}

// LoadSweep's error text (the test fails if the file loads).
std::string ErrorOf(const std::string& path, const SweepOptions& opts = {}) {
  return LoadError(path, opts).what();
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::vector<std::string> Keys(const Sweep& s) {
  std::vector<std::string> keys;
  for (const auto& r : s.runs) keys.push_back(r.key);
  return keys;
}

}  // namespace

TEST_CASE("grid: cartesian product in file order, first key slowest") {
  TempDir dir;
  const Sweep s = LoadSweep(dir.Write("g.json", R"({
    "name": "g", "title": "a grid",
    "base": { "robot": "biarticular" },
    "grid": { "spring.stiffness": [5000, 7000], "spring.activation_angle_deg": [-80, -90, -100] }
  })"));
  CHECK(s.name == "g");
  CHECK(s.title == "a grid");
  REQUIRE(s.runs.size() == 6);
  CHECK(s.expanded_count == 6);
  CHECK(s.runs[0].spec.spring.stiffness_N_per_m == 5000);
  CHECK(s.runs[0].spec.activation_angle_deg == -80);
  CHECK(s.runs[1].spec.spring.stiffness_N_per_m == 5000);
  CHECK(s.runs[1].spec.activation_angle_deg == -90);
  CHECK(s.runs[3].spec.spring.stiffness_N_per_m == 7000);
  CHECK(s.runs[3].spec.activation_angle_deg == -80);
  CHECK(s.runs[0].canonical["spring.stiffness"] == 5000.0);
  CHECK(s.runs[0].key == RunKey(s.runs[0].spec));
}

TEST_CASE("zip pairs element-wise and multiplies with the grid") {
  TempDir dir;
  const Sweep s = LoadSweep(dir.Write("z.json", R"({
    "name": "z",
    "grid": { "robot": ["biarticular", "monoarticular"] },
    "zip": { "spring.stiffness": [5000, 7000, 9000],
             "spring.activation_angle_deg": [-80, -90, -100] }
  })"));
  REQUIRE(s.runs.size() == 6);
  for (const auto& r : s.runs) {
    const double k = r.spec.spring.stiffness_N_per_m, a = r.spec.activation_angle_deg;
    CHECK(((k == 5000 && a == -80) || (k == 7000 && a == -90) || (k == 9000 && a == -100)));
  }
  CHECK(s.runs[0].spec.robot == Variant::kBiarticular);
  CHECK(s.runs[3].spec.robot == Variant::kMonoarticular);
  CHECK(s.runs[4].spec.spring.stiffness_N_per_m == 7000);
}

TEST_CASE("cases: one run each, or one more product axis; later keys override") {
  TempDir dir;
  const Sweep only = LoadSweep(dir.Write("c.json", R"({
    "name": "c", "base": { "robot": "biarticular", "spring.stiffness": 5000 },
    "cases": [ { "robot": "conventional" }, {}, { "spring.stiffness": 9000 } ]
  })"));
  REQUIRE(only.runs.size() == 3);
  CHECK(only.runs[0].spec.robot == Variant::kConventional);
  CHECK(only.runs[1].spec.spring.stiffness_N_per_m == 5000);
  CHECK(only.runs[2].spec.spring.stiffness_N_per_m == 9000);

  const Sweep product = LoadSweep(dir.Write("cg.json", R"({
    "name": "cg",
    "grid": { "masses": ["I", "II", "III"], "friction": [0.5, 0.6] },
    "cases": [ { "robot": "conventional" }, { "robot": "biarticular" } ]
  })"));
  REQUIRE(product.runs.size() == 12);
  CHECK(product.runs[0].spec.robot == Variant::kConventional);
  CHECK(product.runs[1].spec.robot == Variant::kBiarticular);
  CHECK(product.runs[1].spec.masses_name == "I");
  CHECK(product.runs[2].spec.sim.friction == 0.6);
  CHECK(product.runs[4].spec.masses_name == "II");

  const Sweep base_only = LoadSweep(dir.Write("b.json", R"({"name": "b", "base": {}})"));
  CHECK(base_only.runs.size() == 1);
}

TEST_CASE("include: the included file's own base applies; runs follow ours; dedup") {
  TempDir dir;
  dir.Write("sub/inner.json", R"({
    "name": "inner", "base": { "task": "broad" },
    "grid": { "spring.stiffness": [5000, 6000] }
  })");
  const Sweep s = LoadSweep(dir.Write("outer.json", R"({
    "name": "outer", "base": { "robot": "conventional" },
    "include": ["sub/inner.json", "sub/inner.json"]
  })"));
  CHECK(s.name == "outer");
  CHECK(s.expanded_count == 5);  // 1 own + 2 + the same 2 again
  REQUIRE(s.runs.size() == 3);
  CHECK(s.runs[0].spec.robot == Variant::kConventional);
  CHECK(s.runs[1].spec.task == Task::kBroad);
  CHECK(s.runs[1].spec.robot == Variant::kBiarticular);  // our base does not apply
  CHECK(s.runs[2].spec.spring.stiffness_N_per_m == 6000);
}

TEST_CASE("equal runs appear once, first occurrence kept") {
  TempDir dir;
  // 10000 is the default stiffness: the first two grid values are one run.
  const Sweep s = LoadSweep(dir.Write("d.json", R"({
    "name": "d", "grid": { "spring.stiffness": [10000, 10000.0, 5000, 10000] },
    "cases": [ {}, { "spring.stiffness": 10000 } ]
  })"));
  CHECK(s.expanded_count == 8);
  REQUIRE(s.runs.size() == 2);
  CHECK(s.runs[0].spec.spring.stiffness_N_per_m == 10000);
  CHECK(s.runs[1].spec.spring.stiffness_N_per_m == 5000);
}

TEST_CASE("the paper's sweep files") {
  auto load = [](const std::string& name) { return LoadSweep(kSweeps + "/" + name); };
  CHECK(load("table3.json").runs.size() == 3);
  CHECK(load("table4.json").runs.size() == 15);
  CHECK(load("table5.json").runs.size() == 15);
  CHECK(load("table7.json").runs.size() == 10);
  CHECK(load("table8.json").runs.size() == 2);
  CHECK(load("examples/smoke.json").runs.size() == 2);

  // Tables IV and V share k = 5000 x theta0 in {-80, -90, -100}: the only
  // common stiffness is 5000 (IV: 5000/10000/15000, V: 5000/7000/.../13000).
  TempDir dir;
  const Sweep iv_v =
      LoadSweep(dir.Write("iv_v.json", R"({"name": "iv_v", "include": [")" + kSweeps +
                                           R"(/table4.json", ")" + kSweeps + R"(/table5.json"]})"));
  CHECK(iv_v.expanded_count == 30);
  CHECK(iv_v.runs.size() == 27);

  // paper.json: 3 + 15 + 15 + 10 + 2 = 45 expanded. Shared: the 3 IV/V cells.
  // Table III runs at the default search.evaluations and Tables IV and V at
  // 10000, so Table III's biarticular cell (k = 10000, theta0 = -90, paper
  // masses) is not Table IV's run; Table VII uses mass sets I-V (not
  // "paper") and Table VIII is the broad jump, so nothing else repeats:
  // 45 - 3 = 42.
  const Sweep paper = load("paper.json");
  CHECK(paper.name == "paper");
  CHECK(paper.expanded_count == 45);
  CHECK(paper.runs.size() == 42);

  // Conventional runs leave the spring keys at their defaults in every file.
  for (const auto& r : paper.runs) {
    if (r.spec.robot != Variant::kConventional) continue;
    CHECK(r.canonical["spring.stiffness"] == 10000.0);
    CHECK(r.canonical["spring.activation_angle_deg"] == -90.0);
  }
  const Sweep smoke = load("examples/smoke.json");
  CHECK(smoke.runs[0].spec.starts == 1);
  CHECK(smoke.runs[0].spec.solver.max_iterations == 3);
}

TEST_CASE("expansion is deterministic") {
  const Sweep a = LoadSweep(kSweeps + "/paper.json");
  const Sweep b = LoadSweep(kSweeps + "/paper.json");
  const std::vector<std::string> keys = Keys(a);
  CHECK(keys == Keys(b));
  CHECK(std::set<std::string>(keys.begin(), keys.end()).size() == keys.size());
}

TEST_CASE("bad values and keys are reported at their location, all at once") {
  TempDir dir;
  const std::string path = dir.Write("bad.json", R"({
    "name": "bad",
    "gird": {},
    "base": { "spring.stifnes": 1, "masses": { "trunk": -1, "thigh": 1, "calf": 1, "foot": 1 } },
    "grid": { "spring.stiffness": [5000, 7000, -5], "robot": ["biarticular", "triarticular"] },
    "cases": [ { "friction": "high" }, { "spline.fre": 3 } ]
  })");
  const std::string e = ErrorOf(path);
  CHECK(Has(e, path + ": unknown key 'gird' (did you mean 'grid'?)"));
  CHECK(Has(e, path + ": base: unknown key 'spring.stifnes' (did you mean 'spring.stiffness'?)"));
  CHECK(Has(e, path + ": base.masses.trunk: link mass must be"));
  CHECK(Has(e, path + ": grid.spring.stiffness[2]: out of range: -5 (must be >= 0)"));
  CHECK(Has(e, path + ": grid.robot[1]: must be one of"));
  CHECK(Has(e, path + ": cases[0].friction: must be a number"));
  CHECK(Has(e, path + ": cases[1]: unknown key 'spline.fre' (did you mean 'spline.free'?)"));
  CHECK(LoadError(path).issues().size() == 7);
}

TEST_CASE("wrong types, names and empty axes") {
  TempDir dir;
  CHECK(Has(ErrorOf(dir.Write("a.json", R"({"base": {}})")), "missing required key 'name'"));
  CHECK(Has(ErrorOf(dir.Write("b.json", R"({"name": "x y", "base": {}})")),
            "name: must be a string"));
  CHECK(Has(ErrorOf(dir.Write("c.json", R"({"name": 3, "base": {}})")), "name: must be a string"));
  CHECK(Has(ErrorOf(dir.Write("d.json", R"({"name": "d", "title": 1, "base": {}})")),
            "title: must be a string"));
  CHECK(Has(ErrorOf(dir.Write("e.json", R"({"name": "e", "base": [1]})")),
            "base: must be an object of run keys"));
  CHECK(Has(ErrorOf(dir.Write("f.json", R"({"name": "f", "grid": [1]})")),
            "grid: must be an object"));
  CHECK(Has(ErrorOf(dir.Write("g.json", R"({"name": "g", "grid": {"seed": 3}})")),
            "grid.seed: must be a non-empty array"));
  CHECK(Has(ErrorOf(dir.Write("h.json", R"({"name": "h", "grid": {"seed": []}})")),
            "grid.seed: must be a non-empty array"));
  CHECK(
      Has(ErrorOf(dir.Write("i.json", R"({"name": "i", "grid": {}})")), "grid: must not be empty"));
  CHECK(Has(ErrorOf(dir.Write("j.json", R"({"name": "j", "zip": {"seed": []}})")),
            "zip.seed: must be a non-empty array"));
  CHECK(Has(ErrorOf(dir.Write("k.json", R"({"name": "k", "cases": []})")),
            "cases: must be a non-empty array"));
  CHECK(Has(ErrorOf(dir.Write("l.json", R"({"name": "l", "cases": [{}, 3]})")),
            "cases[1]: must be an object of run keys"));
  CHECK(Has(ErrorOf(dir.Write("m.json", R"({"name": "m", "include": "x.json"})")),
            "include: must be a non-empty array"));
  CHECK(Has(ErrorOf(dir.Write("n.json", R"({"name": "n", "include": [1]})")),
            "include[0]: must be a path"));
  CHECK(Has(ErrorOf(dir.Write("o.json", R"({"name": "o"})")), "defines no runs"));
  CHECK(Has(ErrorOf(dir.Write("p.json", R"([1, 2])")), "must be a JSON object"));
}

TEST_CASE("zip arrays must have one length; a key varies in grid or zip") {
  TempDir dir;
  const std::string e = ErrorOf(dir.Write("z.json", R"({
    "name": "z", "zip": { "seed": [1, 2, 3], "starts": [1, 2] } })"));
  CHECK(Has(e, "zip: arrays must have the same length: 'seed' has 3 values, 'starts' has 2"));
  CHECK(Has(ErrorOf(dir.Write("o.json", R"({
    "name": "o", "grid": { "seed": [1, 2] }, "zip": { "seed": [3, 4] } })")),
            "zip.seed: is also a grid axis"));
}

TEST_CASE("NaN and syntax errors report nlohmann's line and column") {
  TempDir dir;
  const std::string path =
      dir.Write("nan.json", "{\n  \"name\": \"n\",\n  \"grid\": { \"seed\": [NaN] }\n}");
  const std::string e = ErrorOf(path);
  CHECK(Has(e, path + ": parse error at line 3, column"));
  CHECK_FALSE(Has(e, "[json.exception"));
  CHECK(Has(ErrorOf(dir.Write("inf.json", R"({"name": "i", "base": {"friction": Infinity}})")),
            "parse error at line 1"));
  CHECK(Has(ErrorOf(dir.Write("huge.json", R"({"name": "h", "base": {"friction": 1e999}})")),
            "number overflow parsing '1e999'"));
}

TEST_CASE("duplicate keys are reported with their location") {
  TempDir dir;
  const std::string path = dir.Write("dup.json", R"({
    "name": "dup",
    "base": { "robot": "conventional", "robot": "biarticular",
              "masses": { "trunk": 1, "thigh": 1, "calf": 1, "foot": 1, "foot": 2 } },
    "grid": { "seed": [1, 2], "seed": [3] },
    "cases": [ {}, { "starts": 1, "starts": 2 } ],
    "name": "dup2"
  })");
  const std::string e = ErrorOf(path);
  CHECK(Has(e, path + ": base: duplicate key 'robot'"));
  CHECK(Has(e, path + ": base.masses: duplicate key 'foot'"));
  CHECK(Has(e, path + ": grid: duplicate key 'seed'"));
  CHECK(Has(e, path + ": cases[1]: duplicate key 'starts'"));
  CHECK(Has(e, path + ": duplicate key 'name'"));
}

TEST_CASE("include cycles and missing includes") {
  TempDir dir;
  const std::string a = dir.Write("a.json", R"({"name": "a", "base": {}, "include": ["b.json"]})");
  const std::string b = dir.Write("b.json", R"({"name": "b", "base": {}, "include": ["a.json"]})");
  const std::string e = ErrorOf(a);
  CHECK(Has(e, b + ": include[0]: include cycle: " + a + " -> " + b + " -> " + a));

  const std::string self = dir.Write("self.json", R"({"name": "s", "include": ["./self.json"]})");
  CHECK(Has(ErrorOf(self), "include cycle: " + self + " -> " + self));

  const std::string m = dir.Write("m.json", R"({"name": "m", "include": ["b.json", "nope.json"]})");
  const std::string missing = ErrorOf(m);
  CHECK(Has(missing, m + ": include[1]: cannot read sweep file '"));
  CHECK(Has(missing, "nope.json'"));
  // b.json -> a.json -> b.json is found through m.json as well.
  CHECK(Has(missing, "include cycle"));

  CHECK(Has(ErrorOf("/no/such.json"), "/no/such.json: cannot read sweep file '/no/such.json'"));
}

TEST_CASE("errors in an included file name that file") {
  TempDir dir;
  const std::string inner = dir.Write("inner.json", R"({"name": "inner", "base": {"dt": 0}})");
  const std::string outer =
      dir.Write("outer.json", R"({"name": "outer", "include": ["inner.json"]})");
  CHECK(Has(ErrorOf(outer), inner + ": base.dt: out of range"));
}

TEST_CASE("cross-key errors name the run, once per distinct message") {
  TempDir dir;
  const std::string path = dir.Write("x.json", R"({
    "name": "x", "base": { "t_final": 0.503 },
    "grid": { "spring.stiffness": [5000, 7000], "seed": [1, 2] },
    "cases": [ {}, { "t_final": 0.5 } ]
  })");
  const std::string e = ErrorOf(path);
  CHECK(Has(e, path + ": grid point 0 (spring.stiffness=5000, seed=1), cases[0]: t_final: "
                      "t_final = 0.503 s is not a multiple of dt"));
  CHECK(Has(e, "(and 3 more runs)"));
  CHECK(LoadError(path).issues().size() == 1);
}

TEST_CASE("large sweeps need allow_large") {
  TempDir dir;
  const std::string path = dir.Write("big.json", R"({
    "name": "big", "grid": { "seed": [1, 2, 3], "starts": [1, 2, 3] } })");
  SweepOptions opts;
  opts.max_runs = 8;
  const std::string e = ErrorOf(path, opts);
  CHECK(Has(e, path + ": expands to 9 runs, more than the limit of 8"));
  CHECK(Has(e, "--allow-large"));
  opts.allow_large = true;
  CHECK(LoadSweep(path, opts).runs.size() == 9);

  // The limit holds for the union of included files too.
  dir.Write("half.json", R"({"name": "half", "grid": { "seed": [1, 2, 3, 4, 5] } })");
  dir.Write("other.json", R"({"name": "other", "grid": { "seed": [6, 7, 8, 9, 10] } })");
  const std::string both =
      dir.Write("both.json", R"({"name": "both", "include": ["half.json", "other.json"]})");
  opts.allow_large = false;
  CHECK(Has(ErrorOf(both, opts), both + ": has 10 unique runs, more than the limit of 8"));
  opts.allow_large = true;
  CHECK(LoadSweep(both, opts).runs.size() == 10);
}

TEST_CASE("special files, huge files and deep include chains are refused, not hung on") {
  TempDir dir;
  // A FIFO would block a reader forever; /dev/zero never ends.
  const std::string fifo = dir.Write("x", "") + ".fifo";
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  CHECK(Has(ErrorOf(fifo), "is not a regular file"));
  CHECK(Has(ErrorOf("/dev/zero"), "is not a regular file"));
  const std::string inc = dir.Write("inc.json", R"({"name": "inc", "include": [")" + fifo + R"("]})");
  CHECK(Has(ErrorOf(inc), "is not a regular file"));
  // 17 MiB of whitespace.
  const std::string big = dir.Write("big.json", std::string(17u << 20, ' ') + "{}");
  CHECK(Has(ErrorOf(big), "larger than 16 MiB"));
  // A chain of 200 includes.
  for (int i = 0; i < 200; ++i) {
    const std::string next = i + 1 < 200 ? "[\"c" + std::to_string(i + 1) + ".json\"]" : "[]";
    dir.Write("c" + std::to_string(i) + ".json",
              "{\"name\": \"c" + std::to_string(i) + "\", \"base\": {}, \"include\": " + next + "}");
  }
  CHECK(Has(ErrorOf(dir.Write("c0.json", R"({"name": "c0", "base": {}, "include": ["c1.json"]})")),
            "nested deeper than 64"));
}

TEST_CASE("a sweep file nested 100000 levels deep is bad input, not a stack overflow") {
  TempDir dir;
  // (Before the depth limit, this grid crashed the loader with SIGSEGV.)
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const std::string path = dir.Write("deep.json", R"({"name": "d", "grid": {"seed": [)" + deep + "]}}");
  CHECK(Has(ErrorOf(path), "nested deeper than 64 levels"));
  CHECK(Has(ErrorOf(dir.Write("ok.json", R"({"name": "d", "base": {"q_start": [[[1]]]}})")), "q_start"));
}

TEST_CASE("an include bomb is read once per file; more than 1000 files are refused") {
  TempDir dir;
  // b0 includes b1 twice, b1 includes b2 twice, ...: 2^40 loads without the
  // cache of files read, 40 reads with it.
  const int n = 40;
  for (int i = 0; i < n; ++i) {
    const std::string next = "b" + std::to_string(i + 1) + ".json";
    const std::string include =
        i + 1 < n ? ", \"include\": [\"" + next + "\", \"./" + next + "\"]" : "";
    dir.Write("b" + std::to_string(i) + ".json", "{\"name\": \"b" + std::to_string(i) +
                                                     "\", \"base\": {\"seed\": " +
                                                     std::to_string(i + 1) + "}" + include + "}");
  }
  const auto start = std::chrono::steady_clock::now();
  const Sweep bomb = LoadSweep(dir.Write("b0.json", "{\"name\": \"b0\", \"base\": {\"seed\": 1}, "
                                                    "\"include\": [\"b1.json\", \"b1.json\"]}"));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(seconds < 5);
  CHECK(bomb.runs.size() == n);
  CHECK(bomb.expanded_count == std::numeric_limits<int>::max());  // 2^40 - 1, saturated
  // Twice included, counted twice (as before the cache).
  dir.Write("leaf.json", R"({"name": "leaf", "grid": {"seed": [1, 2, 3]}})");
  const Sweep twice = LoadSweep(dir.Write("twice.json", R"({"name": "t", "include": ["leaf.json", "leaf.json"]})"));
  CHECK(twice.expanded_count == 6);
  CHECK(twice.runs.size() == 3);
  // An error in a file included twice is reported once.
  dir.Write("bad.json", R"({"name": "bad", "base": {"dt": 0}})");
  const SpecError bad = LoadError(dir.Write("bad2.json", R"({"name": "b2", "include": ["bad.json", "bad.json"]})"));
  CHECK(bad.issues().size() == 1);

  // 1100 distinct files, one level deep: the 1001st file is refused.
  std::string list;
  for (int i = 0; i < 1100; ++i) {
    const std::string name = "w/" + std::to_string(i) + ".json";
    dir.Write(name, "{\"name\": \"w\", \"base\": {\"seed\": " + std::to_string(i + 1) + "}}");
    list += (i ? ", \"" : "\"") + name + "\"";
  }
  const std::string wide = dir.Write("wide.json", "{\"name\": \"wide\", \"include\": [" + list + "]}");
  SweepOptions large;
  large.allow_large = true;
  const SpecError e = LoadError(wide, large);
  CHECK(e.issues().size() == 1);
  CHECK(Has(e.what(), "more than 1000 sweep files"));
  CHECK(Has(e.what(), wide + ": include[999]"));
  // 1000 files (the top one and 999 includes) load.
  std::string list999;
  for (int i = 0; i < 999; ++i) list999 += (i ? ", \"w/" : "\"w/") + std::to_string(i) + ".json\"";
  CHECK(LoadSweep(dir.Write("w999.json", "{\"name\": \"w\", \"include\": [" + list999 + "]}"), large)
            .runs.size() == 999);
}

// "1,2,...,n"
std::string Seeds(int n) {
  std::string s;
  for (int i = 1; i <= n; ++i) s += (i > 1 ? "," : "") + std::to_string(i);
  return s;
}

TEST_CASE("--allow-large stops at 100000 runs, included files counted together") {
  TempDir dir;
  SweepOptions large;
  large.allow_large = true;
  // (Before the limit, a grid of 4096000000 runs was expanded for hours.)
  const std::string big =
      dir.Write("big.json", R"({"name": "b", "grid": {"seed": [)" + Seeds(64000) +
                                R"(], "starts": [1, 2, 3, 4, 5, 6, 7, 8]}})");
  CHECK(Has(ErrorOf(big, large), big + ": expands to 512000 runs, more than the limit of 100000 runs"));
  // Two files of 60000 runs: the second is over the limit.
  dir.Write("s1.json", R"({"name": "s1", "grid": {"seed": [)" + Seeds(60000) + "]}}");
  dir.Write("s2.json", R"({"name": "s2", "base": {"starts": 2}, "grid": {"seed": [)" + Seeds(60000) + "]}}");
  const std::string both = dir.Write("both.json", R"({"name": "both", "include": ["s1.json", "s2.json"]})");
  const SpecError e = LoadError(both, large);
  CHECK(e.issues().size() == 1);
  CHECK(Has(e.what(), "s2.json: expands to 60000 runs, more than the limit of 100000 runs"));
}
