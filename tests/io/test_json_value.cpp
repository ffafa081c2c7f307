// The JSON reader of scene files (src/io/json_value.*, white-box) and pretty_json. Valid and
// invalid documents are checked against nlohmann's parser, an independent oracle, where the
// two must agree (RFC 8259 syntax); where they differ by design (exact numbers, duplicate
// keys, the depth bound) the expected answer is written out.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "io/json_value.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/json_text.hpp"

namespace polycone {
namespace {

using detail::JsonError;
using detail::JsonValue;
using Kind = JsonValue::Kind;

JsonValue parsed(const std::string& text) {
  JsonValue v;
  JsonError e;
  EXPECT_TRUE(detail::parse_json(text, v, e)) << text << "\n" << e.located();
  return v;
}

JsonError fault(const std::string& text) {
  JsonValue v;
  JsonError e;
  EXPECT_FALSE(detail::parse_json(text, v, e)) << "accepted: " << text;
  return e;
}

void expect_fault(const std::string& text, std::size_t line, std::size_t column,
                  const std::string& what) {
  const JsonError e = fault(text);
  EXPECT_EQ(e.line, line) << text << "\n" << e.located();
  EXPECT_EQ(e.column, column) << text << "\n" << e.located();
  EXPECT_NE(e.what.find(what), std::string::npos) << text << "\n" << e.located();
  EXPECT_TRUE(e.syntax) << text;
}

TEST(JsonValue, NumbersKeepTheirText) {
  const JsonValue v = parsed("[1e400, -0.0, 1E-400, 123456789012345678901234567890, 0, -7.25e+3]");
  ASSERT_EQ(v.kind, Kind::array);
  const std::vector<std::string> texts = {
      "1e400", "-0.0", "1E-400", "123456789012345678901234567890", "0", "-7.25e+3"};
  ASSERT_EQ(v.items.size(), texts.size());
  for (std::size_t i = 0; i < texts.size(); ++i) {
    EXPECT_EQ(v.items[i].kind, Kind::number);
    EXPECT_EQ(v.items[i].text, texts[i]);
  }
}

TEST(JsonValue, ScalarsObjectsAndOrder) {
  const JsonValue v = parsed(" \r\n\t{\"b\": true, \"a\": [null, false, {}], \"c\": []} \n");
  ASSERT_EQ(v.kind, Kind::object);
  ASSERT_EQ(v.members.size(), 3u);
  EXPECT_EQ(v.members[0].first, "b");  // the file's order, not sorted
  EXPECT_TRUE(v.members[0].second.boolean);
  EXPECT_EQ(v.members[1].second.items[0].kind, Kind::null);
  EXPECT_EQ(v.members[1].second.items[1].kind, Kind::boolean);
  EXPECT_FALSE(v.members[1].second.items[1].boolean);
  EXPECT_EQ(v.members[1].second.items[2].kind, Kind::object);
  EXPECT_EQ(v.members[2].second.kind, Kind::array);
  EXPECT_EQ(parsed("42").text, "42");                // any value at the top (RFC 8259)
  EXPECT_EQ(parsed("\xEF\xBB\xBF\"x\"").text, "x");  // a byte order mark is skipped
}

TEST(JsonValue, StringEscapes) {
  // e-acute, a grinning face (a surrogate pair), and every short escape
  const JsonValue v = parsed(R"(["\u00e9\ud83d\ude00", "\"\\\/\b\f\n\r\t", "\u0000x", "é😀"])");
  ASSERT_EQ(v.items.size(), 4u);
  EXPECT_EQ(v.items[0].text, "\xC3\xA9\xF0\x9F\x98\x80");
  EXPECT_EQ(v.items[1].text, "\"\\/\b\f\n\r\t");
  EXPECT_EQ(v.items[2].text, std::string("\0x", 2));
  EXPECT_EQ(v.items[3].text, "\xC3\xA9\xF0\x9F\x98\x80");  // raw UTF-8 is kept as it is
}

TEST(JsonValue, FaultsHaveLineAndColumn) {
  expect_fault("[1,]", 1, 4, "JSON allows no trailing comma");
  expect_fault("{\"a\": 1,}", 1, 9, "expected a key after ','");
  expect_fault("[01]", 1, 2, "no leading zero");
  expect_fault("[1.]", 1, 4, "expected a digit after the decimal point");
  expect_fault("[1e]", 1, 4, "expected a digit in the exponent");
  expect_fault("[-]", 1, 3, "expected a digit after '-'");
  expect_fault("[+1]", 1, 2, "no '+' sign");
  expect_fault("[.5]", 1, 2, "a digit before the '.'");
  expect_fault("[NaN]", 1, 2, "JSON numbers are finite");
  expect_fault("[Infinity]", 1, 2, "JSON numbers are finite");
  expect_fault("[tru]", 1, 2, "unexpected 'tru'");
  expect_fault("['a']", 1, 2, "double quotes");
  expect_fault("// note\n1", 1, 1, "no comments");
  expect_fault("", 1, 1, "unexpected end of the file");
  expect_fault("{\"a\" 1}", 1, 6, "expected ':' after the key \"a\"");
  expect_fault("{1: 2}", 1, 2, "expected a key");
  expect_fault("[1 2]", 1, 4, "expected ',' or ']' after an array element, found '2'");
  expect_fault("{\"a\": 1 \"b\": 2}", 1, 9, "expected ',' or '}' after an object member");
  expect_fault("[1] x", 1, 5, "after the JSON value");
  expect_fault("[1,\n 2,\n", 3, 1, "unexpected end of the file");
  expect_fault("{\"a\": [1,\n  2}", 2, 4, "expected ',' or ']'");
}

TEST(JsonValue, StringFaults) {
  expect_fault("[\"abc", 1, 2, "unterminated string: the file ends");
  expect_fault("[\"ab\ncd\"]", 1, 2, "unterminated string: the line ends");
  expect_fault("[\"a\x01\"]", 1, 4, "control character U+0001 must be escaped");
  expect_fault("[\"a\\qb\"]", 1, 4, "invalid escape '\\q'");
  expect_fault("[\"\\u12G4\"]", 1, 3, "4 hexadecimal digits");
  expect_fault("[\"\\ud800\"]", 1, 3, "\\uD800 is a high surrogate");
  expect_fault("[\"\\ud800\\u0041\"]", 1, 3, "not \\u0041");
  expect_fault("[\"\\udc00\"]", 1, 3, "\\uDC00 is a low surrogate");
  expect_fault("[\"\xff\"]", 1, 3, "the byte 0xFF in a string is not UTF-8");
  expect_fault("[\"\xc0\xaf\"]", 1, 3, "not UTF-8");      // overlong '/'
  expect_fault("[\"\xed\xa0\x80\"]", 1, 3, "not UTF-8");  // a surrogate in UTF-8
  expect_fault("[\"\xe2\x82\"]", 1, 3, "not UTF-8");      // truncated sequence
  expect_fault("\xff", 1, 1, "not UTF-8");
}

TEST(JsonValue, ColumnsCountCharacters) {
  // "é" is two bytes but one character: the 'x' is the 5th character of the line
  expect_fault("[\"\xC3\xA9\" x]", 1, 6, "found 'x'");
  expect_fault("\n\n  \"\xF0\x9F\x98\x80\" @", 3, 7, "unexpected '@'");
}

TEST(JsonValue, DuplicateKeysAreLocated) {
  const JsonError e = fault("{\"space\": \"planar\",\n  \"space\": \"spatial\"}");
  EXPECT_EQ(e.located(), "line 2, column 3: duplicate key \"space\" (first at line 1, column 2)");
  EXPECT_FALSE(e.syntax);
  // the same key in two objects is fine
  EXPECT_EQ(parsed("[{\"a\": 1}, {\"a\": 2, \"b\": {\"a\": 3}}]").items.size(), 2u);
}

std::string nested_arrays(std::size_t depth) {
  return std::string(depth, '[') + std::string(depth, ']');
}

std::string nested_objects(std::size_t depth) {
  std::string text;
  for (std::size_t i = 0; i < depth; ++i) text += "{\"a\":";
  text += "1";
  text += std::string(depth, '}');
  return text;
}

TEST(JsonValue, DepthIsBounded) {
  EXPECT_EQ(parsed(nested_arrays(detail::kMaxJsonDepth)).kind, Kind::array);
  EXPECT_EQ(parsed(nested_objects(detail::kMaxJsonDepth)).kind, Kind::object);
  const JsonError e = fault(nested_arrays(detail::kMaxJsonDepth + 1));
  EXPECT_EQ(e.located(),
            "line 1, column 1001: arrays and objects nested more than 1000 deep, beyond the "
            "limit of polycone's JSON reader");
  EXPECT_FALSE(e.syntax);
  // a million levels: refused at level 1001, no stack overflow on the way in or out
  EXPECT_EQ(fault(nested_arrays(1000000)).column, 1001u);
  EXPECT_EQ(fault(nested_objects(1000000)).column, 1u + 5 * 1000);
  EXPECT_EQ(fault(std::string(1000000, '[')).column, 1001u);
}

TEST(JsonValue, WriterQuotesAsNlohmannDoes) {
  const std::string s = std::string("a\"\\\n\x01\x1f\x7f", 7) + "\xC3\xA9";
  EXPECT_EQ(detail::json_quoted(s), nlohmann::json(s).dump());
  EXPECT_EQ(detail::json_quoted(s), "\"a\\\"\\\\\\n\\u0001\\u001f\x7f\xC3\xA9\"");
}

TEST(PrettyJson, LayoutAndExactNumbers) {
  EXPECT_EQ(io::pretty_json("{\"a\":[1,2.50],\"b\":{\"c\":[[1e400],[]],\"d\":{}},\"e\":\"x\\ty\"}"),
            "{\n"
            "  \"a\": [1,2.50],\n"
            "  \"b\": {\n"
            "    \"c\": [\n"
            "      [1e400],\n"
            "      []\n"
            "    ],\n"
            "    \"d\": {}\n"
            "  },\n"
            "  \"e\": \"x\\ty\"\n"
            "}");
  EXPECT_EQ(io::pretty_json("123456789012345678901234567890"), "123456789012345678901234567890");
}

TEST(PrettyJson, NotJsonIsAnInputErrorWithoutLibraryText) {
  try {
    io::pretty_json("[1,");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "pretty_json: not JSON: line 1, column 4: unexpected end of "
              "the file: expected a value");
  }
  EXPECT_THROW(io::pretty_json(nested_arrays(5000)), InputError);
}

// Whether nlohmann refuses text only because a number overflows a double (which this reader
// keeps exactly, by design).
bool nlohmann_overflows(const std::string& text) {
  try {
    const nlohmann::json ignored = nlohmann::json::parse(text);
  } catch (const nlohmann::json::out_of_range& e) {
    return e.id == 406;
  } catch (const nlohmann::json::exception&) {
  }
  return false;
}

// Random documents from a JSON vocabulary: accepted exactly when nlohmann accepts them
// (but for duplicate keys, which only this reader refuses, and numbers beyond a double, which
// only nlohmann refuses), and read to the same value.
TEST(JsonValueFuzz, AgreesWithNlohmann) {
  const std::vector<std::string> words = {"[",
                                          "]",
                                          "{",
                                          "}",
                                          ",",
                                          ":",
                                          "\"a\"",
                                          "\"b\"",
                                          "\"\\u00e9\"",
                                          "\"\\ud83d\\ude00\"",
                                          "\"\\ud800\"",
                                          "\"\\q\"",
                                          "\"\xC3\xA9\"",
                                          "\"\xff\"",
                                          "1",
                                          "-0",
                                          "2.5e3",
                                          "01",
                                          "1.",
                                          "-",
                                          "true",
                                          "false",
                                          "null",
                                          "nul",
                                          " ",
                                          "\n",
                                          "\t",
                                          "\"",
                                          "\\",
                                          "1e5",
                                          "0.25"};
  std::mt19937 rng(12345);
  int accepted = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::string text;
    const std::size_t count = 1 + rng() % 12;
    for (std::size_t i = 0; i < count; ++i) text += words[rng() % words.size()];
    JsonValue v;
    JsonError e;
    const bool ours = detail::parse_json(text, v, e);
    const bool theirs = nlohmann::json::accept(text);
    if (!ours && e.what.find("duplicate key") != std::string::npos) {
      EXPECT_TRUE(theirs) << text;
      continue;
    }
    if (ours && !theirs && nlohmann_overflows(text)) continue;
    ASSERT_EQ(ours, theirs) << text << "\n" << (ours ? "" : e.located());
    if (!ours) continue;
    ++accepted;
    std::string written;
    detail::write_pretty_json(written, v);
    EXPECT_EQ(nlohmann::json::parse(written), nlohmann::json::parse(text)) << text;
  }
  EXPECT_GT(accepted, 500);  // the vocabulary reaches valid documents often enough
}

}  // namespace
}  // namespace polycone
