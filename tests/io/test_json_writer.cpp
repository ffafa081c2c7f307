// The one JSON writer (src/io/json_writer.*, white-box): the string escape and the exact
// numbers, checked against nlohmann, an independent reader and writer: what we write must
// parse back (nlohmann::json::parse) to the string or number we meant, and be the bytes
// nlohmann's own writer gives where the two agree by design (its escapes, its replacement
// of invalid UTF-8, its pretty and compact layouts).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/json_value.hpp"
#include "io/json_writer.hpp"
#include "polycone/io/json_text.hpp"

namespace polycone {
namespace {

using detail::Json;
using detail::json_quoted;
using detail::JsonLayout;

// nlohmann's writer, with invalid UTF-8 replaced by U+FFFD: the oracle for the escape.
std::string nlohmann_quoted(const std::string& s) {
  return nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string read_back(const std::string& quoted) {
  return nlohmann::json::parse(quoted).get<std::string>();
}

TEST(JsonWriter, EscapesEveryControlCharacter) {
  for (int c = 0; c < 0x20; ++c) {
    const std::string s = std::string("a") + static_cast<char>(c) + "b";
    const std::string q = json_quoted(s);
    EXPECT_EQ(q, nlohmann_quoted(s)) << c;
    EXPECT_EQ(read_back(q), s) << c;
    EXPECT_EQ(q.find(static_cast<char>(c)), std::string::npos) << "raw control character " << c;
  }
  EXPECT_EQ(json_quoted("\n\t\r\b\f"), "\"\\n\\t\\r\\b\\f\"");
  EXPECT_EQ(json_quoted(std::string(1, '\0')), "\"\\u0000\"");
  EXPECT_EQ(json_quoted("\x1f"), "\"\\u001f\"");
}

TEST(JsonWriter, EscapesQuotesAndBackslashes) {
  const std::string s = R"(say "hi" \ C:\path\ "")";
  EXPECT_EQ(json_quoted(s), R"("say \"hi\" \\ C:\\path\\ \"\"")");
  EXPECT_EQ(read_back(json_quoted(s)), s);
  EXPECT_EQ(json_quoted("/"), "\"/\"");  // a solidus needs no escape
  EXPECT_EQ(json_quoted(""), "\"\"");
}

TEST(JsonWriter, KeepsNonAsciiAsUtf8) {
  for (const std::string s : {"\xC3\xA9", "\xE2\x82\xAC 5", "\xF0\x9F\x98\x80", "\x7F",
                              "\xEF\xBB\xBF", "\xF4\x8F\xBF\xBF"}) {
    EXPECT_EQ(json_quoted(s), "\"" + s + "\"");
    EXPECT_EQ(json_quoted(s), nlohmann_quoted(s));
    EXPECT_EQ(read_back(json_quoted(s)), s);
  }
}

TEST(JsonWriter, ReplacesInvalidUtf8AsNlohmannDoes) {
  const std::string fffd = "\xEF\xBF\xBD";
  const std::vector<std::string> bad = {
      "\x80",              // a lone continuation byte
      "a\xE2\x82",         // cut short at the end
      "\xE2\x82z",         // cut short by an ASCII byte, which is kept
      "\xC0\x80",          // overlong
      "\xED\xA0\x80",      // a surrogate
      "\xF5\x80\x80\x80",  // past U+10FFFF
      "\xF4\x90\x80\x80",  // past U+10FFFF, by its second byte
      "L\xE9on",           // Latin-1
      "\xE0\x9F\xBF",      // overlong three-byte form
      "\xF0\x8F\xBF\xBF",  // overlong four-byte form
      "\xC3\xC3\xA9",      // a lead byte, then a whole sequence
  };
  for (const std::string& s : bad) {
    const std::string q = json_quoted(s);
    EXPECT_EQ(q, nlohmann_quoted(s)) << q;
    EXPECT_NE(q.find(fffd), std::string::npos) << q;
    EXPECT_TRUE(nlohmann::json::accept(q)) << q;  // always JSON
  }
  EXPECT_EQ(json_quoted("L\xE9on"), "\"L" + fffd + "on\"");
  EXPECT_EQ(json_quoted("\xE2\x82z"), "\"" + fffd + "z\"");
}

TEST(JsonWriter, ExactNumbers) {
  const Integer big("123456789012345678901234567890");
  EXPECT_EQ(detail::json_integer(Integer(42)), Json(42));
  EXPECT_EQ(detail::json_integer(Integer(-7)), Json(-7));
  EXPECT_EQ(detail::json_integer(big), Json("123456789012345678901234567890"));
  const Integer max64(std::numeric_limits<long>::max());
  EXPECT_EQ(detail::json_integer(max64), Json(std::numeric_limits<long>::max()));
  const Integer past64 = max64 + 1;
  EXPECT_EQ(detail::json_integer(past64), Json(past64.get_str()));
  EXPECT_EQ(detail::json_rational(Rational(1, 3)), Json("1/3"));
  Rational q(-14, 4), two(6, 3);
  q.canonicalize();
  two.canonicalize();
  EXPECT_EQ(detail::json_rational(q), Json("-7/2"));
  EXPECT_EQ(detail::json_rational(two), Json(2));

  // Written and read back by nlohmann: the same integers, and strings that parse exactly.
  const Json doc{{"v", detail::json_integers({Integer(0), Integer(-1), big})},
                 {"q", detail::json_rationals({Rational(1, 2), Rational(3), Rational(-5, 7)})},
                 {"m", detail::json_matrix({{Integer(1), Integer(2)}, {Integer(-3), Integer(4)}})}};
  const nlohmann::json back = nlohmann::json::parse(detail::json_string(doc));
  EXPECT_EQ(back["v"][0].get<long>(), 0);
  EXPECT_EQ(back["v"][1].get<long>(), -1);
  EXPECT_EQ(back["v"][2].get<std::string>(), big.get_str());
  EXPECT_EQ(back["q"][0].get<std::string>(), "1/2");
  EXPECT_EQ(back["q"][1].get<long>(), 3);
  EXPECT_EQ(back["q"][2].get<std::string>(), "-5/7");
  EXPECT_EQ(back["m"][1][0].get<long>(), -3);
  Rational r;
  ASSERT_TRUE(parse_rational(back["q"][2].get<std::string>(), r));
  EXPECT_EQ(r, Rational(-5, 7));
}

Json sample() {
  return Json{{"name", "a \"b\"\n"},
              {"empty_list", Json::array()},
              {"empty_object", Json::object()},
              {"numbers", {1, -2, 3}},
              {"doubles", {0.1, 1e-5, 1e300, 2.0, -0.0}},
              {"nested", {{{"k", true}}, {1, {2, 3}}, nullptr}},
              {"object", {{"x", false}, {"y", {{"z", "w"}}}}}};
}

TEST(JsonWriter, LayoutsAgreeWithNlohmannWhereTheyShouldAndParseBack) {
  const Json j = sample();
  // expanded is nlohmann's pretty layout, one_line its compact one
  EXPECT_EQ(detail::json_string(j, JsonLayout::expanded), j.dump(2));
  EXPECT_EQ(detail::json_string(j, JsonLayout::one_line), j.dump());
  // polycone's layout: arrays of scalars on one line, the rest indented
  const std::string text = detail::json_string(j);
  EXPECT_NE(text.find("\"numbers\": [1,-2,3]"), std::string::npos) << text;
  EXPECT_NE(text.find("\"empty_list\": []"), std::string::npos) << text;
  EXPECT_NE(text.find("\"empty_object\": {}"), std::string::npos) << text;
  EXPECT_NE(text.find("\"nested\": [\n    {\n      \"k\": true\n    },"), std::string::npos)
      << text;
  for (const JsonLayout layout : {JsonLayout::polycone, JsonLayout::expanded, JsonLayout::one_line})
    EXPECT_EQ(nlohmann::ordered_json::parse(detail::json_string(j, layout)), j);
  // polycone's layout is pretty_json's (the JsonValue writer): one layout for both trees
  EXPECT_EQ(io::pretty_json(j.dump()), text);
}

TEST(JsonWriter, MachineNumbersAreNlohmanns) {
  const Json j = {0.1, 1.0 / 3, 1e-7, 123456789.0, std::nan(""), INFINITY};
  EXPECT_EQ(detail::json_string(j, JsonLayout::one_line), j.dump());
  EXPECT_EQ(detail::json_string(j), "[0.1,0.3333333333333333,1e-07,123456789.0,null,null]");
}

}  // namespace
}  // namespace polycone
