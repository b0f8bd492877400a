#include "engine/sweep/sweep.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_set>

#include "engine/sweep/strict_json.h"

namespace jumpsweep {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using OJson = nlohmann::ordered_json;

const std::vector<std::string> kTopKeys = {"name", "title", "base",   "grid",
                                           "zip",  "cases", "include"};

std::string Describe(const OJson& v) {
  const std::string s = v.dump();
  return s.size() > 40 ? s.substr(0, 37) + "..." : s;
}


// Bounds on what a sweep file may make the loader do.
constexpr size_t kMaxIncludeDepth = 64;                 // files on the include stack
constexpr uintmax_t kMaxSweepFileBytes = 16u << 20;     // one file's size
constexpr size_t kMaxSweepFiles = 1000;                 // distinct files in one sweep
constexpr size_t kMaxRunsAllowLarge = 100000;           // runs expanded, even with --allow-large

std::string ClosestTopKey(const std::string& key) {
  return *std::min_element(kTopKeys.begin(), kTopKeys.end(), [&](const auto& a, const auto& b) {
    return EditDistance(key, a) < EditDistance(key, b);
  });
}

// A sweep name: a few words, at most kMaxNameLength characters.
constexpr size_t kMaxNameLength = 128;

bool IsValidName(const std::string& s) {
  return !s.empty() && s.size() <= kMaxNameLength && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
  });
}

// a * b, saturating at SIZE_MAX.
size_t SaturatingProduct(size_t a, size_t b) {
  if (a != 0 && b > std::numeric_limits<size_t>::max() / a) {
    return std::numeric_limits<size_t>::max();
  }
  return a * b;
}

// One element of an expansion axis: the run keys it sets, and whether they
// all passed CheckRunKeys (runs holding an invalid element are not resolved,
// so a bad value is reported once, at its own location).
struct Element {
  json keys = json::object();
  bool ok = true;
};

// One product axis: a grid key, the zip (all its keys together), or the cases.
struct Axis {
  enum Kind { kGrid, kZip, kCases } kind;
  std::vector<Element> elements;
};

// State shared by a file and everything it includes.
struct Context {
  SweepOptions opts;
  std::vector<SpecIssue> issues;
  std::vector<std::string> stack;        // display paths of the files being loaded
  std::vector<fs::path> stack_ids;       // the same, canonical, for cycle detection
  std::vector<SweepRun> runs;            // unique so far
  std::unordered_set<std::string> seen;  // their keys
  int expanded = 0;
  size_t resolved = 0;  // runs actually expanded (the work done; a file read again adds none)
  bool size_reported = false;
  // Every file read so far (canonical path), with the runs its whole include
  // tree expanded to: a file included again is not read again (a tree where
  // each file includes the next one twice would be read 2^n times).
  std::map<fs::path, int> loaded;
  bool file_limit_reported = false;

  // Adds to `expanded`, saturating (a file included twice by each of 64
  // nested files expands to 2^64 runs, all but a few equal).
  void CountExpanded(int n) {
    expanded = n > std::numeric_limits<int>::max() - expanded ? std::numeric_limits<int>::max()
                                                              : expanded + n;
  }

  void Add(const std::string& where, const std::string& message) {
    issues.push_back({where, message});
  }
};

// Checks that `name` is a run key; `where` is the object holding it.
bool CheckName(const std::string& name, const std::string& where, Context* ctx) {
  const auto& names = RunKeyNames();
  if (std::find(names.begin(), names.end(), name) != names.end()) return true;
  if (name.size() > kMaxKeyEcho) {  // edit distance is quadratic: no suggestion
    ctx->Add(where, "unknown key '" + EchoKey(name) + "'");
  } else {
    ctx->Add(where, "unknown key '" + name + "' (did you mean '" + ClosestRunKey(name) + "'?)");
  }
  return false;
}

// Checks one run key's value; `where` is the value's location in the file.
bool CheckValue(const std::string& name, const OJson& value, const std::string& where,
                Context* ctx) {
  json keys = json::object();
  keys[name] = json(value);
  bool ok = true;
  for (const SpecIssue& issue : CheckRunKeys(keys)) {
    // The issue is keyed "name" or "name.sub" (masses.trunk): keep the suffix.
    const std::string suffix =
        issue.key.rfind(name, 0) == 0 ? issue.key.substr(name.size()) : ": " + issue.key;
    ctx->Add(where + suffix, issue.message);
    ok = false;
  }
  return ok;
}

// An object of run keys (base, or one case) at location `loc`.
Element ReadKeys(const OJson& obj, const std::string& loc, Context* ctx) {
  Element e;
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    if (!CheckName(it.key(), loc, ctx)) {
      e.ok = false;
      continue;
    }
    e.ok &= CheckValue(it.key(), *it, loc + "." + it.key(), ctx);
    e.keys[it.key()] = json(*it);
  }
  return e;
}

// `grid` or `zip`: an object of key -> non-empty array. Appends one axis per
// key to `axes` (with its name to `names`); false if the structure is unusable.
bool ReadArrays(const OJson& obj, const std::string& file, const std::string& section,
                std::vector<Axis>* axes, std::vector<std::string>* names, Context* ctx) {
  const std::string loc = JoinLocation(file, section);
  if (!obj.is_object()) {
    ctx->Add(loc, "must be an object of run key -> array of values, got " + Describe(obj));
    return false;
  }
  if (obj.empty()) {
    ctx->Add(loc, "must not be empty");
    return false;
  }
  bool usable = true;
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const std::string key_loc = loc + "." + it.key();
    if (!CheckName(it.key(), loc, ctx)) {
      usable = false;
    } else if (!it->is_array() || it->empty()) {
      ctx->Add(key_loc, "must be a non-empty array of values, got " + Describe(*it));
      usable = false;
    } else {
      Axis axis{section == "grid" ? Axis::kGrid : Axis::kZip, {}};
      for (size_t i = 0; i < it->size(); ++i) {
        Element e;
        e.ok = CheckValue(it.key(), (*it)[i], key_loc + "[" + std::to_string(i) + "]", ctx);
        e.keys[it.key()] = json((*it)[i]);
        axis.elements.push_back(std::move(e));
      }
      axes->push_back(std::move(axis));
      names->push_back(it.key());
    }
  }
  return usable;
}

// Pairs the zip's arrays element-wise into one axis; false if lengths differ.
bool CombineZip(const std::vector<Axis>& arrays, const std::vector<std::string>& names,
                const std::string& file, Axis* zip, Context* ctx) {
  for (size_t a = 1; a < arrays.size(); ++a) {
    if (arrays[a].elements.size() != arrays[0].elements.size()) {
      ctx->Add(JoinLocation(file, "zip"), "arrays must have the same length: '" + names[0] +
                                              "' has " + std::to_string(arrays[0].elements.size()) +
                                              " values, '" + names[a] + "' has " +
                                              std::to_string(arrays[a].elements.size()));
      return false;
    }
  }
  zip->kind = Axis::kZip;
  zip->elements.assign(arrays.empty() ? 0 : arrays[0].elements.size(), Element{});
  for (const Axis& array : arrays) {
    for (size_t i = 0; i < array.elements.size(); ++i) {
      zip->elements[i].keys.update(array.elements[i].keys);
      zip->elements[i].ok &= array.elements[i].ok;
    }
  }
  return true;
}

// `cases`: a non-empty array of objects of run keys.
bool ReadCases(const OJson& cases, const std::string& file, Axis* axis, Context* ctx) {
  const std::string loc = JoinLocation(file, "cases");
  if (!cases.is_array() || cases.empty()) {
    ctx->Add(loc, "must be a non-empty array of objects of run keys, got " + Describe(cases));
    return false;
  }
  axis->kind = Axis::kCases;
  bool usable = true;
  for (size_t i = 0; i < cases.size(); ++i) {
    const std::string case_loc = loc + "[" + std::to_string(i) + "]";
    if (!cases[i].is_object()) {
      ctx->Add(case_loc, "must be an object of run keys, got " + Describe(cases[i]));
      usable = false;
    } else {
      axis->elements.push_back(ReadKeys(cases[i], case_loc, ctx));
    }
  }
  return usable;
}

std::string KeysText(const json& keys) {
  std::string s;
  for (auto it = keys.begin(); it != keys.end(); ++it) {
    s += (s.empty() ? "" : ", ") + it.key() + "=" + it->dump();
  }
  return s;
}

// Where run `index` (the axes' element indices) comes from, for messages:
// "grid point 3 (spring.stiffness=5000, ...), cases[1]".
std::string RunLabel(const std::vector<Axis>& axes, const std::vector<size_t>& index) {
  std::string label, grid_keys;
  size_t grid_point = 0;
  bool has_grid = false;
  for (size_t a = 0; a < axes.size(); ++a) {
    if (axes[a].kind != Axis::kGrid) continue;
    has_grid = true;
    grid_point = grid_point * axes[a].elements.size() + index[a];
    grid_keys += (grid_keys.empty() ? "" : ", ") + KeysText(axes[a].elements[index[a]].keys);
  }
  if (has_grid) label = "grid point " + std::to_string(grid_point) + " (" + grid_keys + ")";
  for (size_t a = 0; a < axes.size(); ++a) {
    const std::string i = std::to_string(index[a]);
    if (axes[a].kind == Axis::kZip) {
      label += (label.empty() ? "" : ", ") +
               ("zip point " + i + " (" + KeysText(axes[a].elements[index[a]].keys) + ")");
    } else if (axes[a].kind == Axis::kCases) {
      label += (label.empty() ? "" : ", ") + ("cases[" + i + "]");
    }
  }
  return label.empty() ? "base" : label;
}

// Expands base x axes (the last axis fastest) into ctx->runs. Cross-key
// errors from ResolveRunSpec are reported once per distinct message, at the
// first run that has it.
void Expand(const std::string& file, const Element& base, const std::vector<Axis>& axes,
            size_t count, Context* ctx) {
  struct Pending {
    SpecIssue issue;
    size_t runs = 0;
  };
  std::vector<Pending> pending;
  std::map<std::string, size_t> pending_index;
  std::vector<size_t> index(axes.size(), 0);
  for (size_t n = 0; n < count; ++n) {
    // Mixed-radix digits of n, the first axis most significant.
    size_t rest = n;
    for (size_t a = axes.size(); a-- > 0;) {
      index[a] = rest % axes[a].elements.size();
      rest /= axes[a].elements.size();
    }
    json keys = base.keys;
    bool ok = base.ok;
    for (size_t a = 0; a < axes.size(); ++a) {
      const Element& e = axes[a].elements[index[a]];
      for (auto it = e.keys.begin(); it != e.keys.end(); ++it) keys[it.key()] = *it;
      ok &= e.ok;
    }
    if (!ok) continue;
    try {
      SweepRun run;
      run.spec = ResolveRunSpec(keys);
      run.canonical = CanonicalJson(run.spec);
      run.key = RunKey(run.spec);
      ctx->CountExpanded(1);
      if (ctx->seen.insert(run.key).second) ctx->runs.push_back(std::move(run));
    } catch (const SpecError& e) {
      for (const SpecIssue& issue : e.issues()) {
        const std::string id = issue.key + "\n" + issue.message;
        auto [it, added] = pending_index.emplace(id, pending.size());
        if (added) {
          pending.push_back(
              {{JoinLocation(file, RunLabel(axes, index)), issue.key + ": " + issue.message}});
        }
        ++pending[it->second].runs;
      }
    }
  }
  for (const Pending& p : pending) {
    std::string message = p.issue.message;
    if (p.runs > 1) message += " (and " + std::to_string(p.runs - 1) + " more runs)";
    ctx->Add(p.issue.key, message);
  }
}

void LoadFile(const std::string& path, const std::string& origin, Context* ctx, std::string* name,
              std::string* title, const std::string* given_text = nullptr);

// include: paths relative to `file`'s folder, loaded recursively.
void ReadIncludes(const OJson& include, const std::string& file, Context* ctx) {
  const std::string loc = JoinLocation(file, "include");
  if (!include.is_array() || include.empty()) {
    ctx->Add(loc, "must be a non-empty array of sweep file paths, got " + Describe(include));
    return;
  }
  for (size_t i = 0; i < include.size(); ++i) {
    const std::string item_loc = loc + "[" + std::to_string(i) + "]";
    if (!include[i].is_string() || include[i].get<std::string>().empty()) {
      ctx->Add(item_loc, "must be a path (string), got " + Describe(include[i]));
      continue;
    }
    const fs::path target = fs::path(file).parent_path() / include[i].get<std::string>();
    std::string ignored_name, ignored_title;
    LoadFile(target.lexically_normal().string(), item_loc, ctx, &ignored_name, &ignored_title);
  }
}

// Loads one sweep file and its includes into ctx. `origin` is blamed when the
// file cannot be read or closes an include cycle. With `given_text`, that is
// the file's text and nothing is read from `path`.
void LoadFile(const std::string& path, const std::string& origin, Context* ctx, std::string* name,
              std::string* title, const std::string* given_text) {
  // Cycle detection on the canonical path.
  std::error_code ec;
  fs::path id = fs::weakly_canonical(path, ec);
  if (ec) id = fs::absolute(path).lexically_normal();
  const auto on_stack = std::find(ctx->stack_ids.begin(), ctx->stack_ids.end(), id);
  if (on_stack != ctx->stack_ids.end()) {
    std::string chain;
    for (size_t i = on_stack - ctx->stack_ids.begin(); i < ctx->stack.size(); ++i) {
      chain += ctx->stack[i] + " -> ";
    }
    ctx->Add(origin, "include cycle: " + chain + path);
    return;
  }
  // Read already (or refused already): count its runs again, report nothing twice.
  if (const auto cached = ctx->loaded.find(id); cached != ctx->loaded.end()) {
    ctx->CountExpanded(cached->second);
    return;
  }
  if (ctx->loaded.size() >= kMaxSweepFiles) {
    if (!ctx->file_limit_reported) {
      ctx->Add(origin, "more than " + std::to_string(kMaxSweepFiles) +
                           " sweep files (the limit of distinct files one sweep may read) at '" +
                           path + "'");
      ctx->file_limit_reported = true;
    }
    return;
  }
  if (ctx->stack.size() >= kMaxIncludeDepth) {
    ctx->Add(origin, "includes nested deeper than " + std::to_string(kMaxIncludeDepth) + " files at '" +
                         path + "'");
    return;
  }
  // From here on the file counts as read, whatever its fate; its entry gets
  // the runs its include tree expands to once that is done.
  ctx->loaded.emplace(id, 0);
  const int expanded_before = ctx->expanded;
  struct RecordRuns {
    Context* ctx;
    const fs::path& id;
    int before;
    ~RecordRuns() { ctx->loaded[id] = ctx->expanded - before; }
  } record_runs{ctx, id, expanded_before};
  std::string text;
  if (given_text) {
    if (given_text->size() > kMaxSweepFileBytes) {
      ctx->Add(origin, "sweep file '" + path + "' is larger than " +
                           std::to_string(kMaxSweepFileBytes >> 20) + " MiB");
      return;
    }
    text = *given_text;
  } else {
    // Regular files only: a FIFO would block forever, a device never end.
    if (!fs::is_regular_file(path, ec)) {
      ctx->Add(origin, fs::exists(path, ec) ? "sweep file '" + path + "' is not a regular file"
                                            : "cannot read sweep file '" + path + "'");
      return;
    }
    if (fs::file_size(path, ec) > kMaxSweepFileBytes) {
      ctx->Add(origin, "sweep file '" + path + "' is larger than " +
                           std::to_string(kMaxSweepFileBytes >> 20) + " MiB");
      return;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      ctx->Add(origin, "cannot read sweep file '" + path + "'");
      return;
    }
    std::stringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
  }
  const std::optional<OJson> parsed = ParseStrictJson(text, path, &ctx->issues);
  if (!parsed) return;
  const OJson& doc = *parsed;
  if (!doc.is_object()) {
    ctx->Add(path, "a sweep file must be a JSON object, got " + Describe(doc));
    return;
  }

  // Top-level keys, name and title.
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    if (std::find(kTopKeys.begin(), kTopKeys.end(), it.key()) == kTopKeys.end()) {
      ctx->Add(path, it.key().size() > kMaxKeyEcho
                         ? "unknown key '" + EchoKey(it.key()) + "'"
                         : "unknown key '" + it.key() + "' (did you mean '" +
                               ClosestTopKey(it.key()) + "'?)");
    }
  }
  if (!doc.contains("name")) {
    ctx->Add(path, "missing required key 'name'");
  } else if (!doc["name"].is_string() || !IsValidName(doc["name"].get<std::string>())) {
    ctx->Add(JoinLocation(path, "name"),
             "must be a string of letters, digits, '_', '.' or '-' (at most " +
                 std::to_string(kMaxNameLength) + "), got " + Describe(doc["name"]) +
                 (doc["name"].is_string() && doc["name"].get_ref<const std::string&>().size() > kMaxNameLength
                      ? " (" + std::to_string(doc["name"].get_ref<const std::string&>().size()) +
                            " characters)"
                      : ""));
  } else {
    *name = doc["name"].get<std::string>();
  }
  if (doc.contains("title")) {
    if (doc["title"].is_string()) {
      *title = doc["title"].get<std::string>();
    } else {
      ctx->Add(JoinLocation(path, "title"), "must be a string, got " + Describe(doc["title"]));
    }
  }

  // The file's own axes.
  bool usable = true;
  Element base;
  if (doc.contains("base")) {
    if (doc["base"].is_object()) {
      base = ReadKeys(doc["base"], JoinLocation(path, "base"), ctx);
    } else {
      ctx->Add(JoinLocation(path, "base"),
               "must be an object of run keys, got " + Describe(doc["base"]));
      usable = false;
    }
  }
  std::vector<Axis> axes;
  std::vector<std::string> grid_names;
  if (doc.contains("grid")) {
    usable &= ReadArrays(doc["grid"], path, "grid", &axes, &grid_names, ctx);
  }
  if (doc.contains("zip")) {
    std::vector<Axis> arrays;
    std::vector<std::string> zip_names;
    Axis zip;
    const bool read = ReadArrays(doc["zip"], path, "zip", &arrays, &zip_names, ctx);
    for (const std::string& key : zip_names) {
      if (std::find(grid_names.begin(), grid_names.end(), key) != grid_names.end()) {
        ctx->Add(JoinLocation(path, "zip." + key),
                 "is also a grid axis (a key can vary in grid or zip, not both)");
        usable = false;
      }
    }
    if (read && CombineZip(arrays, zip_names, path, &zip, ctx)) {
      axes.push_back(std::move(zip));
    } else {
      usable = false;
    }
  }
  if (doc.contains("cases")) {
    Axis cases;
    if (ReadCases(doc["cases"], path, &cases, ctx)) {
      axes.push_back(std::move(cases));
    } else {
      usable = false;
    }
  }

  // Expand, unless the product is over the limit.
  const bool has_own =
      doc.contains("base") || doc.contains("grid") || doc.contains("zip") || doc.contains("cases");
  if (has_own && usable) {
    size_t count = 1;
    for (const Axis& a : axes) count = SaturatingProduct(count, a.elements.size());
    const size_t left = kMaxRunsAllowLarge - std::min(ctx->resolved, kMaxRunsAllowLarge);
    if (count > left) {
      ctx->Add(path, "expands to " + (count == std::numeric_limits<size_t>::max()
                                          ? std::string("more than 2^64")
                                          : std::to_string(count)) +
                         " runs, more than the limit of " + std::to_string(kMaxRunsAllowLarge) +
                         " runs in one sweep (with its includes), even with --allow-large");
      ctx->size_reported = true;
    } else if (count > ctx->opts.max_runs && !ctx->opts.allow_large) {
      ctx->Add(path, "expands to " + std::to_string(count) + " runs, more than the limit of " +
                         std::to_string(ctx->opts.max_runs) +
                         " (pass --allow-large to run it anyway)");
      ctx->size_reported = true;
    } else {
      ctx->resolved += count;
      Expand(path, base, axes, count, ctx);
    }
  }

  // Included files, with this one on the stack.
  if (doc.contains("include")) {
    ctx->stack.push_back(path);
    ctx->stack_ids.push_back(id);
    ReadIncludes(doc["include"], path, ctx);
    ctx->stack.pop_back();
    ctx->stack_ids.pop_back();
  } else if (!has_own) {
    ctx->Add(path, "defines no runs (give base, grid, zip, cases or include)");
  }
}

Sweep LoadSweepFrom(const std::string& path, const std::string* text, const SweepOptions& opts) {
  Context ctx;
  ctx.opts = opts;
  Sweep sweep;
  sweep.path = path;
  LoadFile(path, path, &ctx, &sweep.name, &sweep.title, text);
  // The limit also holds for the union of the included files.
  if (!ctx.size_reported && !opts.allow_large && ctx.runs.size() > opts.max_runs) {
    ctx.Add(path, "has " + std::to_string(ctx.runs.size()) +
                      " unique runs, more than the limit of " + std::to_string(opts.max_runs) +
                      " (pass --allow-large to run it anyway)");
  }
  if (!ctx.issues.empty()) throw SpecError(ctx.issues);
  sweep.runs = std::move(ctx.runs);
  sweep.expanded_count = ctx.expanded;
  return sweep;
}

}  // namespace

Sweep LoadSweep(const std::string& path, const SweepOptions& opts) {
  return LoadSweepFrom(path, nullptr, opts);
}

Sweep LoadSweepText(const std::string& text, const std::string& path, const SweepOptions& opts) {
  return LoadSweepFrom(path, &text, opts);
}

}  // namespace jumpsweep
