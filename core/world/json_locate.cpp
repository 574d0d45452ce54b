#include "world/json_locate.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <set>
#include <vector>

namespace nesy::world::detail {

namespace {

// One open object or array on the way down to the value being read.
struct Frame {
  bool object = false;
  std::size_t index = 0;  // array: the element being read
  std::string key;        // object: the member being read
  std::set<std::string, std::less<>> keys;
};

// The segment a frame adds to a pointer, unescaped.
std::string segment(const Frame& f) {
  return f.object ? f.key : std::to_string(f.index);
}

std::string escaped(std::string_view key) {
  std::string out;
  for (char c : key) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return out;
}

std::string pointer_of(const std::vector<Frame>& frames) {
  std::string out;
  for (const Frame& f : frames) out += "/" + escaped(segment(f));
  return out;
}

TextPosition position_at(std::string_view text, std::size_t offset) {
  TextPosition p{1, 1};
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
  }
  return p;
}

bool space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

// Walks the text of a parsed document once, iteratively (a deep document cannot overflow
// the stack), calling `on_value` where each value starts and `on_key` where each member key
// starts (its decoded text). Either returns true to stop.
class Walk {
 public:
  using OnValue = std::function<bool(const std::vector<Frame>&, std::size_t)>;
  using OnKey = std::function<bool(std::vector<Frame>&, const std::string&, std::size_t)>;

  Walk(std::string_view text, OnValue on_value, OnKey on_key)
      : t_(text), on_value_(std::move(on_value)), on_key_(std::move(on_key)) {}

  void run() {
    enum class Next { Value, AfterValue, Key };
    Next next = Next::Value;
    while (true) {
      skip_space();
      if (i_ >= t_.size()) return;
      if (next == Next::Key) {
        const std::size_t at = i_;
        const std::string key = read_key();
        frames_.back().key = key;
        if (on_key_ && on_key_(frames_, key, at)) return;
        skip_space();
        ++i_;  // ':'
        next = Next::Value;
        continue;
      }
      if (next == Next::Value) {
        if (on_value_ && on_value_(frames_, i_)) return;
        const char c = t_[i_];
        if (c == '{' || c == '[') {
          frames_.push_back(Frame{c == '{', 0, {}, {}});
          ++i_;
          skip_space();
          if (i_ < t_.size() && (t_[i_] == '}' || t_[i_] == ']')) {
            ++i_;
            frames_.pop_back();
            next = Next::AfterValue;
          } else {
            next = c == '{' ? Next::Key : Next::Value;
          }
        } else if (c == '"') {
          skip_string();
          next = Next::AfterValue;
        } else {
          while (i_ < t_.size() && !space(t_[i_]) && t_[i_] != ',' && t_[i_] != ']' && t_[i_] != '}') ++i_;
          next = Next::AfterValue;
        }
        continue;
      }
      // After a value: a comma, or the end of the object or array it was in.
      if (frames_.empty()) return;
      const char c = t_[i_++];
      if (c == ',') {
        if (frames_.back().object) {
          next = Next::Key;
        } else {
          ++frames_.back().index;
          next = Next::Value;
        }
      } else {
        frames_.pop_back();
      }
    }
  }

 private:
  void skip_space() {
    while (i_ < t_.size() && space(t_[i_])) ++i_;
  }
  void skip_string() {
    for (++i_; i_ < t_.size() && t_[i_] != '"'; ++i_) {
      if (t_[i_] == '\\') ++i_;
    }
    ++i_;
  }
  std::string read_key() {
    const std::size_t begin = i_;
    skip_string();
    const std::string_view raw = t_.substr(begin, i_ - begin);
    if (raw.find('\\') == std::string_view::npos) return std::string(raw.substr(1, raw.size() - 2));
    try {
      return nlohmann::json::parse(raw).get<std::string>();
    } catch (const nlohmann::json::exception&) {
      return std::string(raw);  // not parsed text after all: the key as written
    }
  }

  std::string_view t_;
  OnValue on_value_;
  OnKey on_key_;
  std::size_t i_ = 0;
  std::vector<Frame> frames_;
};

std::vector<std::string> segments(std::string_view pointer) {
  std::vector<std::string> out;
  if (pointer.empty() || pointer == "/") return out;
  std::size_t from = 1;
  while (true) {
    const std::size_t to = pointer.find('/', from);
    std::string part(pointer.substr(from, to == std::string_view::npos ? std::string_view::npos : to - from));
    std::string s;
    for (std::size_t k = 0; k < part.size(); ++k) {
      if (part[k] == '~' && k + 1 < part.size()) {
        s += part[k + 1] == '1' ? '/' : '~';
        ++k;
      } else {
        s += part[k];
      }
    }
    out.push_back(std::move(s));
    if (to == std::string_view::npos) return out;
    from = to + 1;
  }
}

}  // namespace

TextPosition position_of(std::string_view text, std::string_view pointer) {
  const std::vector<std::string> want = segments(pointer);
  std::optional<std::size_t> found;
  // Not stopped at the first match: with a key given twice nlohmann keeps the last.
  Walk(text,
       [&](const std::vector<Frame>& frames, std::size_t at) {
         if (frames.size() != want.size()) return false;
         for (std::size_t k = 0; k < want.size(); ++k) {
           if (segment(frames[k]) != want[k]) return false;
         }
         found = at;
         return false;
       },
       {})
      .run();
  return found ? position_at(text, *found) : TextPosition{};
}

std::optional<DuplicateKey> first_duplicate_key(std::string_view text) {
  std::optional<DuplicateKey> duplicate;
  Walk(text, {}, [&](std::vector<Frame>& frames, const std::string& key, std::size_t at) {
    if (frames.back().keys.insert(key).second) return false;
    duplicate = DuplicateKey{pointer_of(frames), key, position_at(text, at)};
    return true;
  }).run();
  return duplicate;
}

}  // namespace nesy::world::detail
