// The did-you-mean (pddl::closest_name) is bounded: the banded edit distance agrees with
// the plain dynamic programme wherever it answers, the suggestions are those of the
// unbounded search, and names far too long to be typos cost nothing (issue 21).

#include <QtTest>
#include <algorithm>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "pddl/checker.h"
#include "pddl/did_you_mean.h"
#include "support/pddl_test_helpers.h"

using namespace nesy::pddl;
using nesy::test::check_texts;
using nesy::test::dump;
using nesy::test::find_code;
using nesy::test::read_file;
using nesy::test::resource_path;

namespace {

// Optimal string alignment over the whole matrix, as in the textbook.
std::size_t reference_distance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::string reference_normalized(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '-' || c == '_' || c == ' ') continue;
    out += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  }
  return out;
}

// The search as it was before it was bounded: every candidate's full distance.
std::string reference_closest(std::string_view name, const std::vector<std::string_view>& candidates) {
  const std::string key = reference_normalized(name);
  std::string_view best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (std::string_view c : candidates) {
    if (c == name) continue;
    const std::size_t d = reference_distance(key, reference_normalized(c));
    if (d < best_distance || (d == best_distance && c < best)) {
      best_distance = d;
      best = c;
    }
  }
  const std::size_t allowed = std::max<std::size_t>(1, key.size() / 3);
  if (!best.empty() && best_distance <= allowed && !(best_distance > 0 && key.size() <= 2)) return std::string(best);
  std::string_view affixed;
  std::size_t affixed_gap = std::numeric_limits<std::size_t>::max();
  for (std::string_view c : candidates) {
    if (c == name) continue;
    const std::string other = reference_normalized(c);
    const std::string& shorter = other.size() < key.size() ? other : key;
    const std::string& longer = other.size() < key.size() ? key : other;
    if (shorter.size() < 3 || shorter == longer) continue;
    if (longer.compare(0, shorter.size(), shorter) != 0 &&
        longer.compare(longer.size() - shorter.size(), shorter.size(), shorter) != 0)
      continue;
    const std::size_t gap = longer.size() - shorter.size();
    if (gap < affixed_gap || (gap == affixed_gap && c < affixed)) {
      affixed_gap = gap;
      affixed = c;
    }
  }
  return std::string(affixed);
}

// A short name over a small alphabet, so that random pairs are often close.
std::string random_name(std::mt19937& rng, std::size_t max_length, const std::string& alphabet) {
  std::uniform_int_distribution<std::size_t> length(0, max_length);
  std::uniform_int_distribution<std::size_t> letter(0, alphabet.size() - 1);
  std::string s(length(rng), ' ');
  for (char& c : s) c = alphabet[letter(rng)];
  return s;
}

// `s` with a few random edits: near misses for the suggestion search.
std::string mutated(std::mt19937& rng, std::string s, const std::string& alphabet) {
  std::uniform_int_distribution<int> edits(0, 3);
  std::uniform_int_distribution<std::size_t> letter(0, alphabet.size() - 1);
  for (int e = edits(rng); e > 0; --e) {
    const std::size_t at = s.empty() ? 0 : std::uniform_int_distribution<std::size_t>(0, s.size() - 1)(rng);
    switch (std::uniform_int_distribution<int>(0, 3)(rng)) {
      case 0:
        s.insert(s.begin() + static_cast<std::ptrdiff_t>(at), alphabet[letter(rng)]);
        break;
      case 1:
        if (!s.empty()) s.erase(at, 1);
        break;
      case 2:
        if (!s.empty()) s[at] = alphabet[letter(rng)];
        break;
      default:
        if (at + 1 < s.size()) std::swap(s[at], s[at + 1]);
    }
  }
  return s;
}

std::string problem_with(const std::string& objects, const std::string& init) {
  return "(define (problem t) (:domain blocksworld)\n  (:objects " + objects + ")\n  (:init " + init +
         ")\n  (:goal (arm-empty)))\n";
}

}  // namespace

class TestPddlDidYouMean : public QObject {
  Q_OBJECT

 private slots:
  // Every bounded answer is the reference distance when that is within the limit, and
  // limit + 1 (never a wrong small number) when it is over.
  void boundedDistanceAgreesWithTheReference() {
    std::mt19937 rng(20240521);
    const std::string alphabet = "abcd";
    std::size_t within = 0;
    for (int trial = 0; trial < 20000; ++trial) {
      const std::string a = random_name(rng, 12, alphabet);
      const std::string b = trial % 2 == 0 ? mutated(rng, a, alphabet) : random_name(rng, 12, alphabet);
      const std::size_t expected = reference_distance(a, b);
      QCOMPARE(edit_distance(a, b), expected);
      for (std::size_t limit = 0; limit <= 6; ++limit) {
        const std::size_t got = bounded_edit_distance(a, b, limit);
        if (expected <= limit) {
          ++within;
          if (got != expected)
            QFAIL(qPrintable(QString("'%1' '%2' limit %3: %4, expected %5")
                                 .arg(a.c_str(), b.c_str())
                                 .arg(limit)
                                 .arg(got)
                                 .arg(expected)));
        } else {
          QCOMPARE(got, limit + 1);
        }
      }
    }
    QVERIFY(within > 20000);  // the trials do reach the interesting side
  }

  // The suggestion itself: the bounded search picks what the unbounded one picked.
  void closestNameAgreesWithTheReference() {
    std::mt19937 rng(7);
    const std::string alphabet = "abcde-_B";
    for (int trial = 0; trial < 3000; ++trial) {
      std::vector<std::string> names;
      const int count = std::uniform_int_distribution<int>(0, 12)(rng);
      for (int i = 0; i < count; ++i) names.push_back(random_name(rng, 10, alphabet));
      const std::string asked = names.empty() || trial % 3 == 0 ? random_name(rng, 10, alphabet)
                                                                : mutated(rng, names[trial % names.size()], alphabet);
      const std::vector<std::string_view> views(names.begin(), names.end());
      QCOMPARE(closest_name(asked, views), reference_closest(asked, views));
    }
  }

  void longestComparedNameStillGetsItsSuggestion() {
    const std::string name(kMaxSuggestedNameLength, 'a');
    std::string typo = name;
    typo[10] = 'b';
    QCOMPARE(closest_name(typo, {name, "other"}), name);
    // One character more and it is not compared: too long to be a typo worth a hint.
    QCOMPARE(closest_name(typo + "a", {name + "a"}), std::string());
  }

  void twoHugeNamesAreNotCompared() {
    const std::string a(400'000, 'a');
    std::string b = a;
    b[200'000] = 'b';
    QCOMPARE(closest_name(b, {a}), std::string());
    QCOMPARE(bounded_edit_distance(a, b, 3), std::size_t{1});  // banded: O(n·limit)
    QCOMPARE(bounded_edit_distance(a, std::string(400'000, 'b'), 3), std::size_t{4});
  }

  // Issue 21's probe: two 50,000-character names in a problem made `nesyplan check` spend
  // seconds in the did-you-mean. The unknown one is reported, without a suggestion.
  void fiftyThousandCharacterNamesInAProblem() {
    const std::string declared(50'000, 'a');
    const std::string unknown(50'000, 'b');
    Diagnostics diags;
    check_texts(read_file(resource_path("domains/blocksworld.pddl")),
                problem_with(declared + " - block t1 - table",
                             "(on-table " + unknown + " t1) (clear " + declared + ") (arm-empty)"),
                diags);
    const Diagnostic* d = find_code(diags, "pddl.check.unknown-object");
    QVERIFY2(d, dump(diags).c_str());
    QCOMPARE(d->message, "unknown object '" + unknown + "': it is not declared in ':objects'");
    QCOMPARE(d->hint, std::string("declare it in ':objects'"));
  }

  // A short typo among long declared names still gets its hint.
  void shortTypoAmongLongNames() {
    std::string objects;
    for (int i = 0; i < 50; ++i)
      objects += std::string(50'000, static_cast<char>('a' + i % 26)) + std::to_string(i) + " ";
    Diagnostics diags;
    check_texts(read_file(resource_path("domains/blocksworld.pddl")),
                problem_with(objects + "red_block - block t1 - table", "(on-table red_blok t1) (arm-empty)"), diags);
    const Diagnostic* d = find_code(diags, "pddl.check.unknown-object");
    QVERIFY2(d, dump(diags).c_str());
    QCOMPARE(d->hint, std::string("did you mean 'red_block'?"));
  }
};

QTEST_APPLESS_MAIN(TestPddlDidYouMean)
#include "tst_pddl_did_you_mean.moc"
