// SDO client against the SDO server over an in-memory CAN segment, plus hand-built server
// answers for every abort path.
#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "drivers/canopen/memory_can_port.hpp"
#include "drivers/canopen/sdo_abort.hpp"
#include "drivers/canopen/sdo_client.hpp"
#include "drivers/canopen/sdo_server.hpp"

namespace motion::drivers::canopen {
namespace {

using Bytes = std::vector<std::uint8_t>;
constexpr rt::Nanos kTimeout = 50 * rt::kNanosPerMilli;

class MapDictionary final : public ObjectAccess {
 public:
  std::map<std::pair<std::uint16_t, std::uint8_t>, Bytes> objects;
  std::uint32_t read(std::uint16_t i, std::uint8_t s, Bytes& out) override {
    const auto it = objects.find({i, s});
    if (it == objects.end()) return sdo_abort::kNoObject;
    out = it->second;
    return 0;
  }
  std::uint32_t write(std::uint16_t i, std::uint8_t s, const Bytes& in) override {
    if (i == 0x1000) return sdo_abort::kReadOnly;
    objects[{i, s}] = in;
    return 0;
  }
};

// Runs a transfer to completion: the client's frame goes to the server, its answer back.
SdoClient::Status run(SdoClient& c, SdoServer& s, CanFrame first, int* frames = nullptr) {
  CanFrame req = first, resp;
  int n = 0;
  for (int guard = 0; guard < 10000; ++guard) {
    ++n;
    if (!s.on_frame(req, resp)) break;
    if (!c.on_frame(resp, 0, req)) break;
  }
  if (frames != nullptr) *frames = n;
  return c.status();
}

Bytes pattern(std::size_t n) {
  Bytes b(n);
  for (std::size_t i = 0; i < n; ++i) b[i] = static_cast<std::uint8_t>(0xA0 + i * 7);
  return b;
}

TEST(Sdo, UploadRequestMatchesTheHandEncodedCansendFrame) {
  SdoClient c(5, kTimeout);
  CanFrame f;
  c.start_upload(0x1000, 0, 0, f);
  // cansend vcan0 605#4000100000000000
  EXPECT_EQ(f.id, 0x605u);
  EXPECT_EQ(f.len, 8);
  const std::array<std::uint8_t, 8> expected = {0x40, 0x00, 0x10, 0x00, 0, 0, 0, 0};
  EXPECT_EQ(f.data, expected);
}

TEST(Sdo, ExpeditedUploadResponseIsCiA301Coded) {
  MapDictionary od;
  od.objects[{0x1000, 0}] = {0x92, 0x01, 0x02, 0x00};
  SdoServer s(5, od);
  SdoClient c(5, kTimeout);
  CanFrame req, resp;
  c.start_upload(0x1000, 0, 0, req);
  ASSERT_TRUE(s.on_frame(req, resp));
  EXPECT_EQ(resp.id, 0x585u);
  // scs = 2, n = 0, e = 1, s = 1 → 0x43
  const std::array<std::uint8_t, 8> expected = {0x43, 0x00, 0x10, 0x00, 0x92, 0x01, 0x02, 0x00};
  EXPECT_EQ(resp.data, expected);
  EXPECT_FALSE(c.on_frame(resp, 0, req));
  EXPECT_EQ(c.status(), SdoClient::Status::kDone);
  EXPECT_EQ(c.data(), (Bytes{0x92, 0x01, 0x02, 0x00}));
}

TEST(Sdo, UploadAndDownloadOfEveryLengthRoundTrip) {
  for (std::size_t n = 1; n <= 40; ++n) {
    MapDictionary od;
    od.objects[{0x2100, 1}] = pattern(n);
    SdoServer s(3, od);
    SdoClient c(3, kTimeout);
    CanFrame req;
    c.start_upload(0x2100, 1, 0, req);
    int frames = 0;
    ASSERT_EQ(run(c, s, req, &frames), SdoClient::Status::kDone) << n;
    EXPECT_EQ(c.data(), pattern(n)) << n;
    // Expedited: one exchange; segmented: initiate + ceil(n / 7) segments.
    EXPECT_EQ(frames, n <= 4 ? 1 : 1 + static_cast<int>((n + 6) / 7)) << n;

    c.start_download(0x2200, 2, pattern(n), 0, req);
    ASSERT_EQ(run(c, s, req), SdoClient::Status::kDone) << n;
    EXPECT_EQ((od.objects[{0x2200, 2}]), pattern(n)) << n;
  }
}

TEST(Sdo, ServerAbortReachesTheClientWithItsCode) {
  MapDictionary od;
  od.objects[{0x1000, 0}] = {1, 2, 3, 4};
  SdoServer s(1, od);
  SdoClient c(1, kTimeout);
  CanFrame req;
  c.start_upload(0x6099, 0, 0, req);
  EXPECT_EQ(run(c, s, req), SdoClient::Status::kAborted);
  EXPECT_EQ(c.abort_code(), sdo_abort::kNoObject);
  c.start_download(0x1000, 0, {1, 0, 0, 0}, 0, req);
  EXPECT_EQ(run(c, s, req), SdoClient::Status::kAborted);
  EXPECT_EQ(c.abort_code(), sdo_abort::kReadOnly);
}

TEST(Sdo, TimeoutSendsAbort05040000) {
  SdoClient c(7, kTimeout);
  CanFrame req, out;
  c.start_upload(0x1018, 1, 1000, req);
  EXPECT_FALSE(c.poll(1000 + kTimeout - 1, out));
  EXPECT_EQ(c.status(), SdoClient::Status::kBusy);
  ASSERT_TRUE(c.poll(1000 + kTimeout, out));
  EXPECT_EQ(c.status(), SdoClient::Status::kTimedOut);
  EXPECT_EQ(out.id, 0x607u);
  EXPECT_EQ(out.data[0], 0x80);
  EXPECT_EQ(read_le(&out.data[1], 2), 0x1018u);
  EXPECT_EQ(out.data[3], 1);
  EXPECT_EQ(read_le(&out.data[4], 4), sdo_abort::kTimeout);
}

TEST(Sdo, EachAnswerRestartsTheTimeout) {
  MapDictionary od;
  od.objects[{0x2100, 0}] = pattern(30);
  SdoServer s(2, od);
  SdoClient c(2, kTimeout);
  CanFrame req, resp, out;
  c.start_upload(0x2100, 0, 0, req);
  rt::Nanos t = 0;
  while (s.on_frame(req, resp)) {
    t += kTimeout - 1;  // each answer arrives just in time
    EXPECT_FALSE(c.poll(t, out));
    if (!c.on_frame(resp, t, req)) break;
  }
  EXPECT_EQ(c.status(), SdoClient::Status::kDone);
}

CanFrame server_frame(std::uint8_t node, std::array<std::uint8_t, 8> d, std::uint8_t len = 8) {
  CanFrame f;
  f.id = 0x580u + node;
  f.len = len;
  f.data = d;
  return f;
}

TEST(Sdo, WrongToggleFromTheServerIsAborted) {
  SdoClient c(4, kTimeout);
  CanFrame req, out;
  c.start_upload(0x2100, 0, 0, req);
  ASSERT_TRUE(c.on_frame(server_frame(4, {0x41, 0x00, 0x21, 0x00, 20, 0, 0, 0}), 0, out));
  EXPECT_EQ(out.data[0], 0x60);  // first upload segment request, toggle 0
  // Server answers with toggle 1 first: must be 0.
  ASSERT_TRUE(c.on_frame(server_frame(4, {0x10, 1, 2, 3, 4, 5, 6, 7}), 0, out));
  EXPECT_EQ(c.status(), SdoClient::Status::kAborted);
  EXPECT_EQ(read_le(&out.data[4], 4), sdo_abort::kToggleBit);
  EXPECT_EQ(out.data[0], 0x80);
}

TEST(Sdo, UnknownOrUnexpectedCommandSpecifierIsAborted) {
  for (const int cmd_int : {0xE0, 0xA0, 0x20 /* download answer to an upload */}) {
    const auto cmd = static_cast<std::uint8_t>(cmd_int);
    SdoClient c(4, kTimeout);
    CanFrame req, out;
    c.start_upload(0x2100, 0, 0, req);
    ASSERT_TRUE(c.on_frame(server_frame(4, {cmd, 0x00, 0x21, 0x00, 0, 0, 0, 0}), 0, out));
    EXPECT_EQ(c.status(), SdoClient::Status::kAborted);
    EXPECT_EQ(c.abort_code(), sdo_abort::kBadCommand);
  }
}

TEST(Sdo, ShortOrLongResponseFramesAreAborted) {
  for (const int len_int : {0, 4, 7}) {
    const auto len = static_cast<std::uint8_t>(len_int);
    SdoClient c(4, kTimeout);
    CanFrame req, out;
    c.start_upload(0x2100, 0, 0, req);
    ASSERT_TRUE(c.on_frame(server_frame(4, {0x43, 0x00, 0x21, 0x00, 1, 2, 3, 4}, len), 0, out));
    EXPECT_EQ(c.abort_code(), sdo_abort::kBadCommand) << int(len);
  }
}

TEST(Sdo, ResponseForAnotherObjectIsAborted) {
  SdoClient c(4, kTimeout);
  CanFrame req, out;
  c.start_upload(0x2100, 0, 0, req);
  ASSERT_TRUE(c.on_frame(server_frame(4, {0x43, 0x00, 0x22, 0x00, 1, 2, 3, 4}), 0, out));
  EXPECT_EQ(c.abort_code(), sdo_abort::kGeneral);
}

TEST(Sdo, SegmentedUploadLongerOrShorterThanIndicatedIsAborted) {
  {
    SdoClient c(4, kTimeout);
    CanFrame req, out;
    c.start_upload(0x2100, 0, 0, req);
    ASSERT_TRUE(c.on_frame(server_frame(4, {0x41, 0x00, 0x21, 0x00, 5, 0, 0, 0}), 0, out));
    ASSERT_TRUE(c.on_frame(server_frame(4, {0x00, 1, 2, 3, 4, 5, 6, 7}), 0, out));  // 7 > 5
    EXPECT_EQ(c.abort_code(), sdo_abort::kLengthTooHigh);
  }
  {
    SdoClient c(4, kTimeout);
    CanFrame req, out;
    c.start_upload(0x2100, 0, 0, req);
    ASSERT_TRUE(c.on_frame(server_frame(4, {0x41, 0x00, 0x21, 0x00, 9, 0, 0, 0}), 0, out));
    // last segment (c = 1) with 3 bytes (n = 4): 3 < 9
    ASSERT_TRUE(c.on_frame(server_frame(4, {0x09, 1, 2, 3, 0, 0, 0, 0}), 0, out));
    EXPECT_EQ(c.abort_code(), sdo_abort::kLengthTooLow);
  }
}

TEST(Sdo, FramesOfOtherNodesAndEchoesAreIgnored) {
  SdoClient c(4, kTimeout);
  CanFrame req, out;
  c.start_upload(0x2100, 0, 0, req);
  EXPECT_FALSE(c.on_frame(server_frame(5, {0x43, 0x00, 0x21, 0x00, 1, 2, 3, 4}), 0, out));
  CanFrame echo = server_frame(4, {0x43, 0x00, 0x21, 0x00, 1, 2, 3, 4});
  echo.flags = CanFrame::kEcho;
  EXPECT_FALSE(c.on_frame(echo, 0, out));
  EXPECT_EQ(c.status(), SdoClient::Status::kBusy);
}

TEST(SdoServer, RejectsWrongToggleUnexpectedSegmentsAndOversizedDownloads) {
  MapDictionary od;
  SdoServer s(6, od);
  CanFrame req, resp;
  req.id = 0x606;
  req.len = 8;
  req.data = {0x60, 0, 0, 0, 0, 0, 0, 0};  // upload segment without an initiate
  ASSERT_TRUE(s.on_frame(req, resp));
  EXPECT_EQ(read_le(&resp.data[4], 4), sdo_abort::kBadCommand);

  req.data = {0x21, 0x00, 0x22, 0x01, 20, 0, 0, 0};  // initiate segmented download, 20 bytes
  ASSERT_TRUE(s.on_frame(req, resp));
  EXPECT_EQ(resp.data[0], 0x60);
  req.data = {0x10, 1, 2, 3, 4, 5, 6, 7};  // toggle 1 first: wrong
  ASSERT_TRUE(s.on_frame(req, resp));
  EXPECT_EQ(read_le(&resp.data[4], 4), sdo_abort::kToggleBit);

  req.data = {0x21, 0x00, 0x22, 0x01, 0xFF, 0xFF, 0, 0};  // 65535 bytes
  ASSERT_TRUE(s.on_frame(req, resp));
  EXPECT_EQ(read_le(&resp.data[4], 4), sdo_abort::kOutOfMemory);
}

TEST(SdoAbort, EveryCodeHasText) {
  for (const std::uint32_t code :
       {sdo_abort::kToggleBit, sdo_abort::kTimeout, sdo_abort::kBadCommand, sdo_abort::kNoObject,
        sdo_abort::kReadOnly, sdo_abort::kPdoTooLong, sdo_abort::kLengthTooHigh}) {
    EXPECT_STRNE(sdo_abort_text(code), "unknown abort code");
  }
  EXPECT_STREQ(sdo_abort_text(0x12345678), "unknown abort code");
}

}  // namespace
}  // namespace motion::drivers::canopen
