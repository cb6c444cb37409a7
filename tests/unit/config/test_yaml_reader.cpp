// The generic reader on its own, used the way a new section (here a DDS-like block) would be.

#include "config/yaml_reader.hpp"
#include "config_test_support.hpp"

namespace motion::config {
namespace {

using test::locate;
using test::locate_after;

struct Transport {
  int domain = 0;
  std::string kind = "shm";
  std::vector<std::string> peers;
  bool secure = false;
};

/// A whole new section in five lines: the point of the reader.
void read_transport(MapReader& m, Transport& t) {
  m.required("domain", t.domain, in_range(0, 232));
  m.optional("kind", t.kind, one_of({"shm", "udp"}));
  m.optional("peers", t.peers);
  m.optional("secure", t.secure);
}

struct Result {
  Transport transport;
  bool present = false;
  std::vector<ConfigError> errors;
};

Result read(const std::string& yaml) {
  Result r;
  Diagnostics diag("x.yaml");
  const YAML::Node root = YAML::Load(yaml);
  MapReader top(root, "", location_of(root.Mark()), diag);
  r.present =
      top.map("dds", Need::kOptional, [&r](MapReader& m) { read_transport(m, r.transport); });
  top.finish();
  top.finish();  // idempotent: reports nothing twice
  r.errors = diag.sorted_errors();
  return r;
}

TEST(MapReader, ReadsANewSection) {
  const Result r = read("dds:\n  domain: 7\n  kind: udp\n  peers: [127.0.0.1]\n  secure: true\n");
  EXPECT_TRUE(r.errors.empty()) << test::dump(r.errors);
  EXPECT_TRUE(r.present);
  EXPECT_EQ(r.transport.domain, 7);
  EXPECT_EQ(r.transport.kind, "udp");
  EXPECT_EQ(r.transport.peers, std::vector<std::string>{"127.0.0.1"});
  EXPECT_TRUE(r.transport.secure);
}

TEST(MapReader, IntegersInHexadecimalAndOctalAsYamlsCoreSchemaWritesThem) {
  EXPECT_EQ(read("dds:\n  domain: 0x1f\n").transport.domain, 31);
  EXPECT_EQ(read("dds:\n  domain: 0o17\n").transport.domain, 15);
  EXPECT_EQ(read("dds:\n  domain: +12\n").transport.domain, 12);
  for (const char* bad : {"0x", "0x-5", "0x+5", "0xg", "0o8", "0X1f", "1f"}) {
    const Result r = read(std::string("dds:\n  domain: ") + bad + "\n");
    ASSERT_EQ(r.errors.size(), 1U) << bad;
    EXPECT_EQ(r.errors[0].key, "dds.domain") << bad;
    EXPECT_EQ(r.transport.domain, 0) << bad;
  }
}

TEST(MapReader, AnAbsentOptionalSectionKeepsDefaults) {
  const Result r = read("other: 1\n");
  EXPECT_FALSE(r.present);
  ASSERT_EQ(r.errors.size(), 1U);  // `other` is unknown at the top
  EXPECT_EQ(r.errors[0].key, "other");
  EXPECT_EQ(r.transport.kind, "shm");
}

TEST(MapReader, AnEmptySectionIsAnEmptyMap) {
  const std::string yaml = "dds:\n";
  const Result r = read(yaml);
  EXPECT_TRUE(r.present);
  ASSERT_EQ(r.errors.size(), 1U) << test::dump(r.errors);
  EXPECT_EQ(r.errors[0].key, "dds.domain");
  EXPECT_EQ(r.errors[0].reason, "missing required key 'domain'");
}

TEST(MapReader, EveryProblemOfTheSectionAtOnce) {
  const std::string yaml =
      "dds:\n  domain: 300\n  knid: udp\n  peers: [a, [b]]\n  secure: maybe\n  domain: 1\n";
  const Result r = read(yaml);
  ASSERT_EQ(r.errors.size(), 5U) << test::dump(r.errors);
  const auto expect = [&](std::size_t i, const std::string& key, test::Place at,
                          const std::string& reason) {
    EXPECT_EQ(r.errors[i].key, key);
    EXPECT_EQ(r.errors[i].line, at.line) << r.errors[i].to_string();
    EXPECT_EQ(r.errors[i].column, at.column) << r.errors[i].to_string();
    EXPECT_EQ(r.errors[i].reason, reason);
  };
  expect(0, "dds.domain", locate(yaml, "300"), "must be in [0, 232], got 300");
  expect(1, "dds.knid", locate(yaml, "knid"), "unknown key; did you mean 'kind'?");
  expect(2, "dds.peers[1]", locate(yaml, "[b]"), "expected a string, got a sequence");
  expect(3, "dds.secure", locate(yaml, "maybe"),
         "expected a boolean (true or false), got a string 'maybe'");
  expect(4, "dds.domain", locate(yaml, "domain: 1"),
         "duplicate key; first defined at line 2, column 3");
  // A value that failed leaves the default in place.
  EXPECT_EQ(r.transport.domain, 0);
}

TEST(Diagnostics, WhereFallsBackToTheNearestParent) {
  Diagnostics d("f");
  d.remember("", {1, 1});
  d.remember("axes", {3, 1});
  d.remember("axes[1]", {9, 5});
  EXPECT_EQ(d.where("axes[1].friction.coulomb_nm").line, 9);
  EXPECT_EQ(d.where("axes[2].name").line, 3);
  EXPECT_EQ(d.where("rt.period_us").line, 1);
}

TEST(Diagnostics, FailedMatchesAPathAndWhatIsInsideIt) {
  Diagnostics d("f");
  d.error({1, 1}, "axes[1].name", "x");
  EXPECT_TRUE(d.failed("axes[1].name"));
  EXPECT_TRUE(d.failed("axes[1]"));
  EXPECT_TRUE(d.failed("axes"));
  EXPECT_FALSE(d.failed("axes[10]"));
  EXPECT_FALSE(d.failed("axes[1].names"));
  EXPECT_FALSE(d.failed("axes[1].name.x"));
}

TEST(FormatNumber, RoundTripsShortest) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(std::stod(format_number(1.0 / 3.0)), 1.0 / 3.0);
  EXPECT_EQ(format_number(std::int64_t{-42}), "-42");
}

}  // namespace
}  // namespace motion::config
