// The config hash: FNV-1a against the published test vectors, blind to presentation, sensitive
// to every value.

#include "config/hash.hpp"
#include "config_test_support.hpp"

namespace motion::config {
namespace {

using test::default_text;
using test::replace_once;

TEST(Fnv1a64, MatchesTheReferenceVectors) {
  // From the FNV reference (Fowler, Noll, Vo): the empty string hashes to the offset basis.
  EXPECT_EQ(fnv1a_64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a_64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a_64("foobar"), 0x85944171f73967e8ULL);
}

TEST(ConfigHash, IsSixteenHexDigitsOfTheCanonicalText) {
  const Config c = load_embedded_default();
  const std::string h = config_hash(c);
  ASSERT_EQ(h.size(), 16U);
  EXPECT_EQ(std::stoull(h, nullptr, 16), fnv1a_64(canonical_text(c)));
  EXPECT_EQ(h.find_first_not_of("0123456789abcdef"), std::string::npos);
}

TEST(ConfigHash, IgnoresCommentsOrderSpellingAndSource) {
  const std::string base = config_hash(load_embedded_default());
  // No comments at all, sections in another order, numbers spelled differently.
  std::string yaml;
  std::istringstream in(default_text());
  std::string line;
  while (std::getline(in, line)) {
    const auto hash = line.find(" #");
    if (!line.empty() && line.front() == '#') continue;
    yaml += (hash == std::string::npos ? line : line.substr(0, hash)) + "\n";
  }
  const auto log_at = yaml.find("log:\n");
  const auto axes_at = yaml.find("axes:\n");
  const std::string log_section = yaml.substr(log_at, axes_at - log_at);
  yaml.erase(log_at, axes_at - log_at);
  yaml += log_section;
  yaml = replace_once(yaml, "status_interval_s: 2.0", "status_interval_s: 2");
  yaml = replace_once(yaml, "kp: 225.0", "kp: 2.25e2");
  EXPECT_EQ(config_hash(load_string(yaml, "elsewhere.yaml")), base);
}

TEST(ConfigHash, ChangesWithAnySingleValue) {
  const std::string base = config_hash(load_embedded_default());
  for (const auto& [from, to] :
       std::vector<std::pair<std::string, std::string>>{{"kp: 7987.5", "kp: 7987.25"},
                                                        {"priority: 80", "priority: 81"},
                                                        {"enforce: false", "enforce: true"},
                                                        {"[0.0, 0.0]", "[0.0, 0.001]"},
                                                        {"level: info", "level: warn"},
                                                        {"- name: elbow", "- name: elbow2"}}) {
    std::string yaml = replace_once(default_text(), from, to);
    if (from == "- name: elbow") {
      yaml =
          replace_once(yaml, "    axes: [shoulder, elbow]\n\n", "    axes: [shoulder, elbow2]\n\n");
      yaml = replace_once(yaml, "    axes: [shoulder, elbow]\n    law",
                          "    axes: [shoulder, elbow2]\n    law");
    }
    EXPECT_NE(config_hash(load_string(yaml, "t.yaml")), base) << from << " -> " << to;
  }
}

TEST(ConfigHash, ChangesWithAnImpedanceOrEnvironmentValue) {
  const std::string text = test::read_text(MOTION_CONFIG_SOURCE_DIR "/examples/ur5_impedance.yaml");
  const std::string base = config_hash(load_string(text, "t.yaml"));
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"z: {inertia: 3.0, damping: 108.4, stiffness: 2000.0}", "z: {inertia: 3.0, damping: 108.4, stiffness: 2001.0}"},
           {"wrench: sensor", "wrench: none"},
           {"force_bandwidth_rad_s: 2.0", "force_bandwidth_rad_s: 1.9"},
           {"stiffness_n_m: 20000.0", "stiffness_n_m: 20001.0"},
           {"point_m: [0.61, 0.109, 0.3295]", "point_m: [0.61, 0.109, 0.3296]"},
           {"seed: 7", "seed: 8"},
           {"tare_samples: 100", "tare_samples: 101"}}) {
    EXPECT_NE(config_hash(load_string(replace_once(text, from, to), "t.yaml")), base) << from << " -> " << to;
  }
}

}  // namespace
}  // namespace motion::config
