#include "engine/sweep/strict_json.h"

#include <set>

namespace jumpsweep {
namespace {

using OJson = nlohmann::ordered_json;

// One open object or array while parsing: the keys seen so far (objects) and
// the current member name or element index, to spell locations.
struct Frame {
  bool is_object = false;
  std::set<std::string> keys;
  std::string key;
  size_t index = 0;
};

// "base.masses", "cases[1].robot": the location of the current member of
// frames[0..count), skipping the root object.
std::string PathOf(const std::vector<Frame>& frames, size_t count) {
  std::string path;
  for (size_t i = 0; i < count; ++i) {
    const Frame& f = frames[i];
    if (f.is_object) {
      path += (path.empty() ? "" : ".") + EchoKey(f.key);
    } else {
      path += "[" + std::to_string(f.index) + "]";
    }
  }
  return path;
}

}  // namespace

std::string EchoKey(const std::string& key) {
  if (key.size() <= kMaxKeyEcho) return key;
  return key.substr(0, kMaxKeyEcho) + "... (" + std::to_string(key.size()) + " characters)";
}

std::string JoinLocation(const std::string& where, const std::string& location) {
  if (location.empty()) return where;
  if (where.empty()) return location;
  return where + ": " + location;
}

// Sweep files are a few levels deep; far deeper input is refused.
constexpr int kMaxJsonDepth = 64;

std::optional<OJson> ParseStrictJson(const std::string& text, const std::string& where,
                                     std::vector<SpecIssue>* issues) {
  std::vector<Frame> frames;
  // After a complete element of an array, advance that array's index.
  auto element_done = [&frames] {
    if (!frames.empty() && !frames.back().is_object) ++frames.back().index;
  };
  struct TooDeep {};
  OJson::parser_callback_t callback = [&](int depth, OJson::parse_event_t event,
                                          OJson& parsed) {
    switch (event) {
      case OJson::parse_event_t::object_start:
      case OJson::parse_event_t::array_start: {
        // Later steps (describe, convert, copy) recurse over the document.
        if (depth >= kMaxJsonDepth) throw TooDeep{};
        Frame f;
        f.is_object = event == OJson::parse_event_t::object_start;
        frames.push_back(f);
        break;
      }
      case OJson::parse_event_t::object_end:
      case OJson::parse_event_t::array_end:
        frames.pop_back();
        element_done();
        break;
      case OJson::parse_event_t::key: {
        Frame& top = frames.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second) {
          issues->push_back({JoinLocation(where, PathOf(frames, frames.size() - 1)),
                             "duplicate key '" + EchoKey(top.key) + "'"});
        }
        break;
      }
      case OJson::parse_event_t::value:
        element_done();
        break;
    }
    return true;
  };
  try {
    return OJson::parse(text, callback);
  } catch (const TooDeep&) {
    issues->push_back({where, "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels"});
    return std::nullopt;
  } catch (const OJson::exception& e) {
    // A parse_error (with line and column) or an out_of_range (a number
    // overflowing a double, e.g. 1e999). Drop nlohmann's
    // "[json.exception.parse_error.101] " prefix.
    std::string msg = e.what();
    const size_t start = msg.find("] ");
    if (msg.rfind("[json.exception", 0) == 0 && start != std::string::npos) {
      msg = msg.substr(start + 2);
    }
    // nlohmann quotes what it read: a number of 10 million digits, whole.
    constexpr size_t kMaxMessage = 200;
    if (msg.size() > kMaxMessage) {
      msg = msg.substr(0, kMaxMessage) + "... (" + std::to_string(msg.size()) + " characters)";
    }
    issues->push_back({where, msg});
    return std::nullopt;
  }
}

}  // namespace jumpsweep
