#include "perception/detector_query.h"

#include <cctype>
#include <vector>

#include "perception/colour_table.h"

namespace nesy::perception {

namespace {

std::vector<std::string> words(std::string_view text) {
  std::vector<std::string> out;
  std::string word;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (std::isspace(c) || c == '_' || c == '-' || c == ',' || c == '.') {
      if (!word.empty()) out.push_back(word);
      word.clear();
    } else {
      word += ch;
    }
  }
  if (!word.empty()) out.push_back(word);
  return out;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::optional<DetectorQuery> parse_detector_query(std::string_view query) {
  DetectorQuery q;
  bool noun = false;
  const std::vector<std::string> all = words(query);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const std::string& original = all[i];
    const std::string w = lower(original);
    // "a blue block" vs "block a": a leading lower-case "a" is the article, any other the letter.
    const bool article = original == "a" && i == 0 && all.size() > 1;
    if (article || w == "the" || w == "an" || w == "letter" || w == "with") continue;
    if (w == "block" || w == "blocks" || w == "cube" || w == "cubes" || w == "basket") {
      if (noun) return std::nullopt;  // "block basket": two things at once
      noun = true;
      q.kind = w == "basket" ? DetectorQuery::Kind::Basket : DetectorQuery::Kind::Block;
      continue;
    }
    if (find_colour(w) != nullptr) {
      if (!q.colour.empty()) return std::nullopt;
      q.colour = w;
      continue;
    }
    if (w.size() == 1 && std::isalpha(static_cast<unsigned char>(w[0]))) {
      if (!q.letter.empty()) return std::nullopt;
      q.letter = std::string(1, static_cast<char>(std::toupper(static_cast<unsigned char>(w[0]))));
      continue;
    }
    return std::nullopt;  // a word outside the vocabulary: no guess
  }
  if (!noun && q.colour.empty() && q.letter.empty()) return std::nullopt;  // "", "the"
  if (q.kind == DetectorQuery::Kind::Basket && (!q.colour.empty() || !q.letter.empty())) return std::nullopt;
  return q;
}

}  // namespace nesy::perception
