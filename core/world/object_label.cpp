#include "world/object_label.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <vector>

#include "pddl/did_you_mean.h"

namespace nesy::world {

namespace {

std::string lower(std::string_view s) {
  std::string out;
  for (const char c : s) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// "The blue_Block" -> "blue": lower case, separators as spaces, filler words dropped.
std::string core_words(std::string_view label) {
  std::string text = lower(label);
  std::replace_if(
      text.begin(), text.end(), [](char c) { return c == '_' || c == '-'; }, ' ');
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && text[i] == ' ') ++i;
    std::size_t j = i;
    while (j < text.size() && text[j] != ' ') ++j;
    const std::string word = text.substr(i, j - i);
    if (!word.empty() && word != "the" && word != "block" && word != "cube" && word != "letter" && word != "a") {
      out += (out.empty() ? "" : " ") + word;
    }
    i = j;
  }
  return out;
}

std::vector<const Block*> matching(const World& w, std::string_view label) {
  const std::string want = core_words(label);
  std::vector<const Block*> out;
  const auto collect = [&](auto pred) {
    for (const Block& b : w.blocks) {
      if (pred(b)) out.push_back(&b);
    }
    return !out.empty();
  };
  if (collect([&](const Block& b) { return lower(b.id) == lower(label) || core_words(b.id) == want; })) {
    return out;
  }
  if (collect([&](const Block& b) { return !b.letter.empty() && lower(b.letter) == want; })) return out;
  if (collect([&](const Block& b) { return b.letter.empty() && lower(b.colour) == want; })) return out;
  collect([&](const Block& b) { return lower(b.colour) == want; });
  return out;
}

}  // namespace

LabelMatch resolve_label(const World& w, std::string_view label) {
  LabelMatch m;
  const std::vector<const Block*> found = matching(w, label);
  if (found.size() == 1) {
    m.block = found[0]->id;
    return m;
  }
  if (found.size() > 1) {
    std::string ids;
    for (const Block* b : found) ids += (ids.empty() ? "'" : ", '") + b->id + "'";
    m.error = fmt::format("the label '{}' matches several objects ({}); name one of them", label, ids);
    return m;
  }
  std::vector<std::string> labels;
  for (const Block& b : w.blocks) labels.push_back(detection_label(w, b));
  const std::vector<std::string_view> views(labels.begin(), labels.end());
  const std::string close = pddl::closest_name(label, views);
  m.error = close.empty() ? fmt::format("no object matching '{}' is on the table", label)
                          : fmt::format("no object matching '{}' is on the table. Did you mean: '{}'?", label, close);
  return m;
}

std::string detection_label(const World& w, const Block& b) {
  const std::string label = b.letter.empty() ? fmt::format("{} block", b.colour) : fmt::format("block {}", b.letter);
  if (b.colour.empty() && b.letter.empty()) return b.id;
  const std::vector<const Block*> found = matching(w, label);
  return found.size() == 1 && found[0] == &b ? label : b.id;
}

}  // namespace nesy::world
