// Edit distance against a direct recursive transcription of its definition, metric
// properties on seeded random strings, and the suggestion rule.

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <random>

#include "config/suggest.hpp"

namespace motion::config {
namespace {

/// Optimal string alignment straight from its recurrence, memoised; slow but obviously right.
std::size_t reference_distance(const std::string& a, const std::string& b) {
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> memo;
  std::function<std::size_t(std::size_t, std::size_t)> d = [&](std::size_t i, std::size_t j) {
    if (i == 0) return j;
    if (j == 0) return i;
    if (const auto it = memo.find({i, j}); it != memo.end()) return it->second;
    std::size_t best = std::min(
        {d(i - 1, j) + 1, d(i, j - 1) + 1, d(i - 1, j - 1) + (a[i - 1] == b[j - 1] ? 0U : 1U)});
    if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
      best = std::min(best, d(i - 2, j - 2) + 1);
    }
    memo[{i, j}] = best;
    return best;
  };
  return d(a.size(), b.size());
}

std::string random_word(std::mt19937& rng) {
  std::uniform_int_distribution<int> length(0, 9);
  std::uniform_int_distribution<int> letter(0, 3);  // a small alphabet makes near-misses common
  std::string s(static_cast<std::size_t>(length(rng)), 'a');
  for (auto& c : s) c = static_cast<char>('a' + letter(rng));
  return s;
}

TEST(EditDistance, MatchesTheRecurrenceOnRandomWords) {
  std::mt19937 rng(20261213);
  for (int i = 0; i < 2000; ++i) {
    const std::string a = random_word(rng);
    const std::string b = random_word(rng);
    ASSERT_EQ(edit_distance(a, b), reference_distance(a, b)) << a << " / " << b;
  }
}

TEST(EditDistance, IsSymmetricAndZeroOnlyForEqualWords) {
  std::mt19937 rng(7);
  for (int i = 0; i < 1000; ++i) {
    const std::string a = random_word(rng);
    const std::string b = random_word(rng);
    EXPECT_EQ(edit_distance(a, b), edit_distance(b, a));
    EXPECT_EQ(edit_distance(a, b) == 0, a == b);
    EXPECT_EQ(edit_distance(a, ""), a.size());
    EXPECT_LE(edit_distance(a, b), std::max(a.size(), b.size()));
  }
}

TEST(EditDistance, ASwapOfNeighboursIsOneEdit) {
  EXPECT_EQ(edit_distance("peroid_us", "period_us"), 1U);
  EXPECT_EQ(edit_distance("ab", "ba"), 1U);
}

TEST(ClosestMatch, SuggestsPlausibleTyposOnly) {
  const std::vector<std::string> keys{"period_us", "shift_us", "priority", "cpu"};
  EXPECT_EQ(closest_match("period_su", keys), "period_us");
  EXPECT_EQ(closest_match("prio", keys), "priority");  // 4 edits, but a prefix
  EXPECT_EQ(closest_match("priorty", keys), "priority");
  EXPECT_EQ(closest_match("pr", keys), std::nullopt);  // too short a prefix to mean anything
  EXPECT_EQ(closest_match("cpus", keys), "cpu");
  EXPECT_EQ(closest_match("banana", keys), std::nullopt);
  EXPECT_EQ(closest_match("xyz", keys), std::nullopt);  // 3 substitutions of 3 letters
  EXPECT_EQ(did_you_mean("shift_ms", keys), "; did you mean 'shift_us'?");
  EXPECT_EQ(did_you_mean("zzz", keys), "");
}

TEST(ClosestMatch, TiesGoToTheEarlierCandidate) {
  EXPECT_EQ(closest_match("kx", {"kp", "ki", "kd"}), "kp");
  EXPECT_EQ(closest_match("kx", {"kd", "kp"}), "kd");
}

}  // namespace
}  // namespace motion::config
