// Units of the protocol layer: framing, UTF-16 positions, incremental sync, URIs.
#include <gtest/gtest.h>

#include <sstream>
#include <vector>

#include "lightshop/lsp/document_store.h"
#include "lightshop/lsp/json_rpc.h"
#include "lightshop/lsp/line_index.h"
#include "lightshop/lsp/uri.h"

namespace lightshop::lsp {
namespace {

// `bytes` frame exactly one message, `body`.
void expect_one_message(const std::string& bytes, const std::string& body) {
  std::istringstream in(bytes);
  MessageReader reader(in);
  ReadResult a = reader.read();
  ASSERT_EQ(a.status, ReadStatus::Message);
  EXPECT_EQ(a.body, body);
  EXPECT_EQ(reader.read().status, ReadStatus::EndOfStream);
}

TEST(Framing, ReadsConsecutiveMessages) {
  std::istringstream in(frame("{\"a\":1}") + "Content-Type: application/vscode-jsonrpc; charset=utf-8\r\n" +
                        "Content-Length: 2\r\n\r\n{}");
  MessageReader reader(in);
  ReadResult a = reader.read();
  ASSERT_EQ(a.status, ReadStatus::Message);
  EXPECT_EQ(a.body, "{\"a\":1}");
  ReadResult b = reader.read();
  ASSERT_EQ(b.status, ReadStatus::Message);
  EXPECT_EQ(b.body, "{}");
  EXPECT_EQ(reader.read().status, ReadStatus::EndOfStream);
}

TEST(Framing, AcceptsBareNewlinesAndCaseInsensitiveHeaders) {
  expect_one_message("content-length: 2\n\n[]", "[]");
}

TEST(Framing, MalformedHeadersAreSkipped) {
  // After a malformed block the reader skips to the next Content-Length: the garbage and the
  // header block without a length cost nothing more.
  std::istringstream in("Content-Length: abc\r\n\r\n" + std::string("garbage\r\n\r\n") +
                        "X-Other: 1\r\n\r\n" + frame("{}"));
  MessageReader reader(in);
  ReadResult a = reader.read();
  EXPECT_EQ(a.status, ReadStatus::Malformed);
  EXPECT_NE(a.error.find("Content-Length"), std::string::npos);
  ReadResult d = reader.read();
  ASSERT_EQ(d.status, ReadStatus::Message);
  EXPECT_EQ(d.body, "{}");
  EXPECT_EQ(reader.read().status, ReadStatus::EndOfStream);
}

// Each broken message is followed by good ones, which must all arrive: one malformed header
// block never breaks the framing for good.
TEST(Framing, RecoversAfterEveryKindOfBrokenMessage) {
  const std::string good = frame("{\"id\":1}") + frame("{\"method\":\"exit\"}");
  const std::string cases[] = {
      "Content-Length: abc\r\n\r\n{\"id\":0}",                         // bad
      "Content-Type: x\r\n\r\n{\"id\":0}",                             // missing
      "Content-Length: 9\r\nContent-Length: 20\r\n\r\n{\"id\":0}",      // duplicated, different
      "Content-Length: 3\r\n\r\n{\"id\":0, \"long\": \"a body longer than it says\"}",  // body too long
      "Content-Length: 99999999999999\r\n\r\n{}",                       // over the limit
      std::string(20000, 'x') + "\r\n\r\n",                              // a header line too long
      "{\"no\": \"header at all\"}",                                      // a body without a header
  };
  for (const std::string& broken : cases) {
    SCOPED_TRACE(broken.substr(0, 60));
    std::istringstream in(frame("{\"id\":-1}") + broken + good);
    MessageReader reader(in);
    std::vector<std::string> bodies;
    int malformed = 0;
    for (;;) {
      ReadResult r = reader.read();
      if (r.status == ReadStatus::EndOfStream) break;
      if (r.status == ReadStatus::Malformed) ++malformed;
      else bodies.push_back(r.body);
    }
    EXPECT_GE(malformed + (bodies.size() == 4 ? 1 : 0), 1) << "the broken message is reported";
    ASSERT_GE(bodies.size(), 3u);
    EXPECT_EQ(bodies.front(), "{\"id\":-1}");
    EXPECT_EQ(bodies[bodies.size() - 2], "{\"id\":1}");
    EXPECT_EQ(bodies.back(), "{\"method\":\"exit\"}");
  }
}

TEST(Framing, EqualDuplicatedLengthsAreOneLength) {
  expect_one_message("Content-Length: 2\r\ncontent-length: 2\r\n\r\n{}", "{}");
}

TEST(Framing, TruncatedBodyIsEndOfStream) {
  std::istringstream in("Content-Length: 10\r\n\r\n{}");
  MessageReader reader(in);
  EXPECT_EQ(reader.read().status, ReadStatus::EndOfStream);
}

TEST(Framing, HugeLengthIsRefused) {
  std::istringstream in("Content-Length: 99999999999999\r\n\r\n" + frame("{}"));
  MessageReader reader(in);
  EXPECT_EQ(reader.read().status, ReadStatus::Malformed);
  EXPECT_EQ(reader.read().status, ReadStatus::Message);
}

TEST(Framing, WriterFramesAndReplacesInvalidUtf8) {
  std::ostringstream out;
  MessageWriter writer(out);
  writer.write(nlohmann::json{{"s", std::string("a\xff")}});
  std::istringstream in(out.str());
  MessageReader reader(in);
  ReadResult r = reader.read();
  ASSERT_EQ(r.status, ReadStatus::Message);
  EXPECT_TRUE(nlohmann::json::accept(r.body));
}

TEST(ParseMessage, LoneSurrogatesAndBytesThatAreNotUtf8AreReplacementCharacters) {
  // A lone high or low surrogate, escaped, and a raw byte that is not UTF-8, each in a string.
  nlohmann::json m = parse_message(R"({"a":"x\ud800y","b":"\udc00","c":"\ud800\ud800z"})");
  ASSERT_FALSE(m.is_discarded());
  EXPECT_EQ(m["a"], "x\xEF\xBF\xBDy");
  EXPECT_EQ(m["b"], "\xEF\xBF\xBD");
  EXPECT_EQ(m["c"], "\xEF\xBF\xBD\xEF\xBF\xBDz");
  nlohmann::json raw = parse_message(std::string("{\"t\":\"a\xff\xc3\"}"));
  ASSERT_FALSE(raw.is_discarded());
  EXPECT_EQ(raw["t"], "a\xEF\xBF\xBD\xEF\xBF\xBD");
}

TEST(ParseMessage, WellFormedTextIsUnchanged) {
  // A surrogate pair, escaped backslashes before a `u`, and multi-byte UTF-8 are kept as they are.
  nlohmann::json m = parse_message(R"({"a":"\ud83d\ude00","b":"\\ud800","c":"é€😀"})");
  ASSERT_FALSE(m.is_discarded());
  EXPECT_EQ(m["a"], "\xF0\x9F\x98\x80");
  EXPECT_EQ(m["b"], "\\ud800");
  EXPECT_EQ(m["c"], "é€😀");
  EXPECT_TRUE(parse_message("{\"a\":").is_discarded());
  EXPECT_TRUE(parse_message("\"\\u12\"").is_discarded());
}

TEST(LineIndex, AsciiRoundTrip) {
  std::string text = "ab\ncd\r\nef\rg";
  LineIndex index(text);
  EXPECT_EQ(index.line_count(), 4u);
  EXPECT_EQ(index.position(0), (Position{0, 0}));
  EXPECT_EQ(index.position(2), (Position{0, 2}));
  EXPECT_EQ(index.position(3), (Position{1, 0}));
  EXPECT_EQ(index.position(7), (Position{2, 0}));
  EXPECT_EQ(index.position(10), (Position{3, 0}));
  EXPECT_EQ(index.position(11), (Position{3, 1}));
  for (uint32_t i = 0; i <= text.size(); ++i) {
    if (text[i] == '\n' && i > 0 && text[i - 1] == '\r') continue;  // inside a line break
    EXPECT_EQ(index.offset(index.position(i)), i) << i;
  }
}

TEST(LineIndex, Utf16Columns) {
  // "é" is 2 bytes / 1 unit, "€" 3 bytes / 1 unit, "𝄞" 4 bytes / 2 units.
  std::string text = "é€𝄞x\n";
  LineIndex index(text);
  EXPECT_EQ(index.position(2), (Position{0, 1}));
  EXPECT_EQ(index.position(5), (Position{0, 2}));
  EXPECT_EQ(index.position(9), (Position{0, 4}));
  EXPECT_EQ(index.position(10), (Position{0, 5}));
  EXPECT_EQ(index.offset(Position{0, 4}), 9u);
  EXPECT_EQ(index.offset(Position{0, 3}), 5u);  // inside the surrogate pair: the code point start
  EXPECT_EQ(index.position(3), (Position{0, 1}));  // inside "€": its start
  EXPECT_EQ(utf16_length(text), 6u);
}

TEST(LineIndex, Clamping) {
  std::string text = "abc\nde";
  LineIndex index(text);
  EXPECT_EQ(index.offset(Position{0, 99}), 3u);
  EXPECT_EQ(index.offset(Position{7, 0}), 6u);
  EXPECT_EQ(index.position(100), (Position{1, 2}));
  std::string bad = "a\xff\xfe" "b";
  LineIndex bad_index(bad);
  EXPECT_EQ(bad_index.position(4), (Position{0, 4}));
}

TEST(DocumentStore, IncrementalEdits) {
  DocumentStore store;
  store.open("file:///a.lsl", "lightshop", 1, "LtFloat x;\nLtFloat y;\n");
  Document* doc = store.change("file:///a.lsl", 2,
                               {TextChange{Range{{0, 8}, {0, 9}}, "width"},
                                TextChange{Range{{1, 0}, {1, 0}}, "const "}});
  ASSERT_NE(doc, nullptr);
  EXPECT_EQ(doc->text(), "LtFloat width;\nconst LtFloat y;\n");
  EXPECT_EQ(doc->version(), 2);
  doc = store.change("file:///a.lsl", 3, {TextChange{std::nullopt, "é"}});
  EXPECT_EQ(doc->text(), "é");
  doc = store.change("file:///a.lsl", 4, {TextChange{Range{{0, 1}, {0, 1}}, "€\n𝄞"}});
  EXPECT_EQ(doc->text(), "é€\n𝄞");
  doc = store.change("file:///a.lsl", 5, {TextChange{Range{{1, 0}, {1, 2}}, ""}});
  EXPECT_EQ(doc->text(), "é€\n");
  EXPECT_EQ(store.change("file:///b.lsl", 1, {}), nullptr);
  store.close("file:///a.lsl");
  EXPECT_EQ(store.find("file:///a.lsl"), nullptr);
}

TEST(Uri, PathsRoundTrip) {
  EXPECT_EQ(uri_to_path("file:///home/me/a%20b.lsl"), "/home/me/a b.lsl");
  EXPECT_EQ(uri_to_path("file://localhost/x.lsl"), "/x.lsl");
  EXPECT_EQ(uri_to_path("untitled:Untitled-1"), std::nullopt);
  EXPECT_EQ(path_to_uri("/home/me/a b.lsl"), "file:///home/me/a%20b.lsl");
  EXPECT_EQ(uri_to_path(path_to_uri("/tmp/ä#1.lsl")), "/tmp/ä#1.lsl");
}

}  // namespace
}  // namespace lightshop::lsp
