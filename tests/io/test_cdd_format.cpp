// Tests of the cdd .ine / .ext reader and writer (polycone/io/cdd_format.hpp).
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "polycone/core/errors.hpp"
#include "polycone/io/cdd_file.hpp"

namespace polycone {
namespace {

using namespace std::string_literals;

io::CddMatrix read(const std::string& text) {
  std::istringstream in(text);
  return io::read_cdd(in, "t.ine");
}

std::vector<Rational> row_of(std::initializer_list<const char*> entries) {
  std::vector<Rational> row;
  for (const char* e : entries) row.emplace_back(e);
  return row;
}

// Reading `text` throws a ParseError at `line` whose fault contains `phrase`.
void expect_error(const std::string& text, std::size_t line, const std::string& phrase) {
  try {
    read(text);
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "t.ine");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.fault().find(phrase), std::string::npos)
        << "fault: " << e.fault() << "\nexpected phrase: " << phrase;
    const std::string prefix = line == 0 ? "t.ine: " : "t.ine:" + std::to_string(line) + ": ";
    EXPECT_EQ(std::string(e.what()), prefix + e.fault());
  }
}

// ---- reading good files ----

TEST(ReadCdd, MinimalHRepresentation) {
  const io::CddMatrix m = read("H-representation\nbegin\n 2 3 integer\n 0 1 0\n 0 0 -1\nend\n");
  EXPECT_EQ(m.representation, io::Representation::H);
  EXPECT_EQ(m.number_type, io::NumberType::integer);
  EXPECT_EQ(m.cols, 3u);
  ASSERT_EQ(m.rows.size(), 2u);
  EXPECT_EQ(m.rows[0], row_of({"0", "1", "0"}));
  EXPECT_EQ(m.rows[1], row_of({"0", "0", "-1"}));
  EXPECT_TRUE(m.linearity.empty());
}

TEST(ReadCdd, DefaultsToHRepresentationAsCddlib) {
  const io::CddMatrix m = read("begin\n1 2 rational\n0 1\nend\n");
  EXPECT_EQ(m.representation, io::Representation::H);
}

TEST(ReadCdd, NameCommentsAndLinearityBeforeBegin) {
  const io::CddMatrix m = read(
      "square cone\n"
      "* a comment with H-representation in it\n"
      "V-representation\n"
      "linearity 2 3 1\n"
      "begin\n"
      " 3 3 integer\n"
      " 0 1 0\n 0 0 1\n 0 1 1\n"
      "end\n");
  EXPECT_EQ(m.representation, io::Representation::V);
  EXPECT_EQ(m.linearity, (std::vector<std::size_t>{0, 2}));
}

TEST(ReadCdd, LinearityAfterEndMergesAndDropsDuplicates) {
  const io::CddMatrix m = read(
      "H-representation\nlinearity 1 2\nbegin\n3 2 integer\n0 1\n0 2\n0 3\nend\n"
      "linearity 3 3 2 3\nlexmin\nminindex\n");
  EXPECT_EQ(m.linearity, (std::vector<std::size_t>{1, 2}));
}

TEST(ReadCdd, ZeroLinearityAndZeroRows) {
  const io::CddMatrix m = read("linearity 0\nbegin\n 0 4 rational\nend\n");
  EXPECT_TRUE(m.rows.empty());
  EXPECT_TRUE(m.linearity.empty());
  EXPECT_EQ(m.cols, 4u);
}

TEST(ReadCdd, RationalAndRealNumbersAreExact) {
  const io::CddMatrix q = read("begin\n1 4 rational\n1/2 -3/4 0.125 7\nend\n");
  EXPECT_EQ(q.rows[0], row_of({"1/2", "-3/4", "1/8", "7"}));
  const io::CddMatrix r = read("begin\n1 3 real\n0.1 1.5e-3 -2\nend\n");
  EXPECT_EQ(r.number_type, io::NumberType::real);
  EXPECT_EQ(r.rows[0], row_of({"1/10", "3/2000", "-2"}));
}

TEST(ReadCdd, LeadingZerosAreDecimalNotOctal) {
  const io::CddMatrix m = read("begin\n1 5 rational\n08 007 0.08 010/03 -0.5e01\nend\n");
  EXPECT_EQ(m.rows[0], row_of({"8", "7", "2/25", "10/3", "-5"}));
}

TEST(ReadCdd, TokensMaySpanLinesAsInCddlib) {
  const io::CddMatrix m = read("begin 2\n 3 integer 0 1\n 2\n 0 1 2 end");
  ASSERT_EQ(m.rows.size(), 2u);
  EXPECT_EQ(m.rows[0], row_of({"0", "1", "2"}));
  EXPECT_EQ(m.rows[1], row_of({"0", "1", "2"}));
}

TEST(ReadCdd, CrLfLineEndingsByteOrderMarkAndUtf8Names) {
  const io::CddMatrix m = read(
      "\xEF\xBB\xBFW\xC3\xBCrfel\r\nV-representation\r\nbegin\r\n1 2 integer\r\n0 1\r\nend\r\n");
  EXPECT_EQ(m.representation, io::Representation::V);
  EXPECT_EQ(m.rows.size(), 1u);
}

TEST(ReadCdd, AcceptsOptionsThatChangeNoAnswerAndRefusesTheOthers) {
  // the whole table of options is tested in test_cdd_options.cpp
  const io::CddMatrix m = read("begin\n1 2 integer\n0 1\nend\nminindex\n* adjacency\n");
  EXPECT_EQ(m.rows.size(), 1u);
  expect_error("begin\n1 2 integer\n0 1\nend\nminindex\nadjacency\n", 6,
               "option `adjacency` is not supported");
  expect_error("begin\n1 2 integer\n0 1\nend\n3 x y\n", 5, "a number after 'end'");
}

TEST(ReadCdd, ReadsFileAndNamesItInErrors) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::string good = (dir / "polycone_test_cdd_good.ext").string();
  const std::string bad = (dir / "polycone_test_cdd_bad.ine").string();
  std::ofstream(good) << "V-representation\nbegin\n1 3 integer\n0 1 1\nend\n";
  std::ofstream(bad) << "begin\n1 3 integer\n0 1\nend\n";
  EXPECT_EQ(io::read_cdd_file(good).representation, io::Representation::V);
  try {
    io::read_cdd_file(bad);
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), bad + ":3: row 1 has 2 numbers, expected 3");
  }
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

TEST(ReadCdd, MissingFileAndDirectory) {
  try {
    io::read_cdd_file("/nonexistent/polycone/x.ine");
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 0u);
    EXPECT_EQ(e.file(), "/nonexistent/polycone/x.ine");
    EXPECT_NE(e.fault().find("cannot open"), std::string::npos) << e.what();
  }
  EXPECT_THROW(io::read_cdd_file(std::filesystem::temp_directory_path().string()), ParseError);
}

// ---- errors: line numbers and messages ----

TEST(ReadCddErrors, EmptyAndBlankFiles) {
  expect_error("", 0, "empty file: expected a cdd H- or V-representation");
  expect_error(" \n\t\r\n\n", 0, "empty file");
}

TEST(ReadCddErrors, BinaryContent) {
  expect_error("H-representation\nbegin\n\0\0"s, 3, "binary file: not a cdd text file");
  expect_error("H-representation\n\n\xFF\xFE", 3, "binary file");
  expect_error("ab\x01\n", 1, "binary file");
  expect_error("x\xC3(", 1, "binary file");         // a broken UTF-8 sequence
  expect_error("x\xED\xA0\x80", 1, "binary file");  // a UTF-16 surrogate
}

TEST(ReadCddErrors, MissingBegin) {
  expect_error("cube\n* comment\nH-representation\n", 3, "missing 'begin'");
  expect_error("H-representation\n 1 2 integer\n 0 1\nend\n* trailing comment\n", 4,
               "missing 'begin' before this 'end'");
}

TEST(ReadCddErrors, BadSizeLine) {
  expect_error("begin\n x 2 integer\n", 2, "expected 'm n number-type' after begin");
  expect_error("begin\n 2 -2 integer\n", 2, "expected 'm n number-type' after begin");
  expect_error("begin\n 2 2.5 integer\n", 2, "where the number of columns n belongs");
  expect_error("begin\n 2 3\n 0 1 0\n", 3, "where the number type belongs");
  expect_error("begin\n 2\n", 2, "found the end of the file");
  expect_error("begin\n", 1, "expected 'm n number-type' after begin");
  expect_error("begin\n 2 0 integer\n", 2, "n must be at least 1");
}

TEST(ReadCddErrors, UnknownNumberType) {
  expect_error("begin\n 1 2 float\n 0 1\nend\n", 2,
               "unknown number type 'float': expected integer, rational or real");
}

TEST(ReadCddErrors, HugeSizesAreRejectedBeforeAllocating) {
  expect_error("begin\n 1000000000000 5 integer\n0 0 0 0 1\nend\n", 2, "is too large");
  expect_error("begin\n 1 100001 integer\nend\n", 2, "at most 100000 columns");
  expect_error("begin\n 99999999999999999999999999 2 integer\nend\n", 2, "too large");
  // 10^8 entries is the limit itself: accepted up to the missing rows.
  expect_error("begin\n 1000 100000 integer\nend\n", 3, "expected 1000 rows, found 0");
}

TEST(ReadCddErrors, NotANumber) {
  expect_error("begin\n 3 2 integer\n 0 1\n 0 2\n 0 abc\nend\n", 5,
               "'abc' is not a number (row 3, column 2)");
  expect_error("begin\n 1 2 rational\n 0 1/0\nend\n", 3, "'1/0' has a zero denominator");
  expect_error("begin\n 1 2 rational\n 0 1e999999999\nend\n", 3, "exponent out of range");
}

TEST(ReadCddErrors, NonFiniteNumbers) {
  expect_error("begin\n 1 2 real\n 0 nan\nend\n", 3,
               "'nan' is not a finite number (row 1, column 2)");
  expect_error("begin\n 1 2 real\n inf 0\nend\n", 3, "'inf' is not a finite number");
  expect_error("begin\n 1 2 real\n 0 -Infinity\nend\n", 3, "'-Infinity' is not a finite number");
  expect_error("begin\n 1 2 real\n 0 +NaN\nend\n", 3, "is not a finite number");
}

TEST(ReadCddErrors, IntegerTypeHoldsIntegers) {
  expect_error("begin\n 2 2 integer\n 0 1\n 0 1/2\nend\n", 4,
               "'1/2' is not an integer (row 2, column 2)");
  expect_error("begin\n 1 2 integer\n 0 0.5\nend\n", 3, "is not an integer");
}

TEST(ReadCddErrors, ShortRowIsBlamedOnItsLine) {
  expect_error("begin\n 4 5 integer\n 0 1 2 3 4\n 0 1 2 3 4\n 0 1 2 3 4\n 0 1\nend\n", 6,
               "row 4 has 2 numbers, expected 5");
  expect_error("begin\n 3 4 integer\n 0 1 2 3\n 0 1 2\n 0 1 2 3\nend\n", 4,
               "row 2 has 3 numbers, expected 4");
  expect_error("begin\n 2 4 integer\n 0 1\n 0 1 2 3\nend\n", 3, "row 1 has 2 numbers, expected 4");
}

TEST(ReadCddErrors, LongRowIsBlamedOnItsLine) {
  expect_error("begin\n 3 4 integer\n 0 1 2 3\n 0 1 2 3 4\n 0 1 2 3\nend\n", 4,
               "row 2 has 5 numbers, expected 4");
}

TEST(ReadCddErrors, FewerRowsThanAnnounced) {
  expect_error("begin\n 3 2 integer\n 0 1\n 0 2\nend\n", 5,
               "expected 3 rows, found 2 before 'end'");
  expect_error("begin\n 3 2 integer\n 0 1\n 0 2\n", 4, "truncated file: expected 3 rows, found 2");
  expect_error("begin\n 3 3 integer\n 0 1 2\n 0 2 3\n 0 4", 5,
               "truncated file: row 3 has 2 numbers, expected 3");
}

TEST(ReadCddErrors, MoreRowsThanAnnounced) {
  expect_error("begin\n 3 2 integer\n 0 1\n 0 2\n 0 3\n 0 4\nend\n", 6,
               "more than 3 rows: expected 'end', found '0'");
}

TEST(ReadCddErrors, MissingEnd) {
  expect_error("begin\n 2 2 integer\n 0 1\n 0 2\n", 4, "missing 'end' after the 2 rows");
}

TEST(ReadCddErrors, BadLinearity) {
  expect_error("linearity 2 1\nbegin\n 2 2 integer\n 0 1\n 0 2\nend\n", 1,
               "linearity announces 2 row numbers but lists 1");
  expect_error("linearity 1 3\nbegin\n 2 2 integer\n 0 1\n 0 2\nend\n", 1,
               "linearity row 3 is out of range: rows are numbered 1..2");
  expect_error("begin\n 2 2 integer\n 0 1\n 0 2\nend\nlinearity 1 0\n", 6, "out of range");
  expect_error("linearity 1 x\nbegin\n 1 2 integer\n 0 1\nend\n", 1, "'x' is not a row number");
  expect_error("linearity\nbegin\n 1 2 integer\n 0 1\nend\n", 1, "expected 'linearity k i1 .. ik'");
  expect_error("linearity 1 1\nbegin\n 0 2 integer\nend\n", 1, "the matrix has no rows");
}

TEST(ReadCddErrors, ConflictingRepresentations) {
  expect_error("H-representation\nV-representation\nbegin\n", 2, "conflicting representations");
}

TEST(ReadCddErrors, LongTokensAreShortenedInMessages) {
  const std::string token(1000, 'x');
  try {
    read("begin\n 1 1 integer\n " + token + "\nend\n");
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_LT(e.fault().size(), 100u) << e.fault();
  }
}

// ---- writing ----

TEST(WriteCdd, CddLayoutWithOneBasedLinearity) {
  io::CddMatrix m;
  m.representation = io::Representation::H;
  m.cols = 4;
  m.rows = {row_of({"0", "1", "0", "-1"}), row_of({"0", "0", "1", "0"}),
            row_of({"0", "-1", "0", "0"})};
  m.linearity = {2, 0};
  EXPECT_EQ(io::to_cdd_string(m),
            "H-representation\n"
            "linearity 2 1 3\n"
            "begin\n"
            " 3 4 integer\n"
            " 0 1 0 -1\n"
            " 0 0 1 0\n"
            " 0 -1 0 0\n"
            "end\n");
}

TEST(WriteCdd, RationalAndRealTypes) {
  io::CddMatrix m;
  m.representation = io::Representation::V;
  m.cols = 3;
  m.rows = {row_of({"1", "1/3", "-5/2"})};
  EXPECT_EQ(io::to_cdd_string(m), "V-representation\nbegin\n 1 3 rational\n 1 1/3 -5/2\nend\n");
  m.number_type = io::NumberType::real;
  m.rows = {row_of({"1/10", "100000000000000000000", "-1/1024"})};
  EXPECT_EQ(io::to_cdd_string(m),
            "V-representation\nbegin\n 1 3 real\n 0.1 1e20 -0.0009765625\nend\n");
  // Beyond a double's range or below its smallest value: written exactly.
  Rational huge;
  mpz_ui_pow_ui(huge.get_num_mpz_t(), 10, 400);
  m.rows = {{huge, Rational(1) / huge, Rational(0)}};
  EXPECT_EQ(io::to_cdd_string(m), "V-representation\nbegin\n 1 3 real\n 1" + std::string(400, '0') +
                                      " 1/1" + std::string(400, '0') + " 0\nend\n");
  // Within a double's range but with more digits than a double holds (found by the fuzzer,
  // fuzz/regressions/cdd_reader): written exactly, never rounded, so it reads back the same.
  m.rows = {
      row_of({"1/3", "12345678901234567891", "1000000000000000000001/10000000000000000000000"})};
  EXPECT_EQ(io::to_cdd_string(m),
            "V-representation\nbegin\n 1 3 real\n 1/3 12345678901234567891 "
            "1000000000000000000001/10000000000000000000000\nend\n");
  EXPECT_EQ(read(io::to_cdd_string(m)).rows, m.rows);
}

TEST(WriteCdd, EmptyMatrix) {
  io::CddMatrix m;
  m.representation = io::Representation::V;
  m.cols = 3;
  EXPECT_EQ(io::to_cdd_string(m), "V-representation\nbegin\n 0 3 integer\nend\n");
  EXPECT_EQ(read(io::to_cdd_string(m)).cols, 3u);
}

TEST(WriteCdd, RejectsInconsistentMatrices) {
  io::CddMatrix m;
  m.cols = 2;
  m.rows = {row_of({"0", "1", "2"})};
  EXPECT_THROW(io::to_cdd_string(m), InputError);
  m.rows = {row_of({"0", "1"})};
  m.linearity = {1};
  EXPECT_THROW(io::to_cdd_string(m), InputError);
  m.cols = 0;
  m.rows.clear();
  m.linearity.clear();
  EXPECT_THROW(io::to_cdd_string(m), InputError);
}

// Seeded random matrices survive write -> read unchanged.
TEST(WriteCdd, RoundTrip) {
  std::mt19937 rng(20240611);
  for (int trial = 0; trial < 300; ++trial) {
    io::CddMatrix m;
    m.representation = trial % 2 == 0 ? io::Representation::H : io::Representation::V;
    m.number_type = static_cast<io::NumberType>(trial % 3);
    m.cols = 1 + rng() % 6;
    const std::size_t rows = rng() % 7;
    for (std::size_t i = 0; i < rows; ++i) {
      std::vector<Rational> row;
      for (std::size_t j = 0; j < m.cols; ++j) {
        const long num = static_cast<long>(rng() % 2001) - 1000;
        const long den = m.number_type == io::NumberType::integer ? 1 : 1 + rng() % 16;
        Rational x(num, den);
        x.canonicalize();
        if (m.number_type == io::NumberType::real) x = Rational(x.get_d());  // a double's value
        row.push_back(x);
      }
      m.rows.push_back(row);
      if (rng() % 3 == 0) m.linearity.push_back(i);
    }
    const std::string text = io::to_cdd_string(m);
    const io::CddMatrix back = read(text);
    EXPECT_EQ(back.representation, m.representation) << text;
    EXPECT_EQ(back.cols, m.cols) << text;
    ASSERT_EQ(back.rows.size(), m.rows.size()) << text;
    for (std::size_t i = 0; i < m.rows.size(); ++i) {
      if (m.number_type != io::NumberType::real) {
        EXPECT_EQ(back.rows[i], m.rows[i]) << text;
        continue;
      }
      // A real is written as the shortest decimal of its double, which reads back as
      // that decimal's exact value: the same double, not the same rational.
      for (std::size_t j = 0; j < m.cols; ++j) {
        EXPECT_DOUBLE_EQ(back.rows[i][j].get_d(), m.rows[i][j].get_d()) << text;
      }
    }
    EXPECT_EQ(back.linearity, m.linearity) << text;
    EXPECT_EQ(io::to_cdd_string(back), text);  // deterministic bytes
  }
}

// ---- fuzzing: any input gives a matrix or a ParseError, never anything else ----

void expect_only_parse_error(const std::string& text) {
  try {
    read(text);
  } catch (const ParseError&) {
  } catch (const std::exception& e) {
    ADD_FAILURE() << "unexpected exception " << e.what() << " for input:\n" << text;
  }
}

TEST(ReadCddFuzz, RandomBytes) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text(rng() % 200, '\0');
    for (char& c : text) c = static_cast<char>(rng() % 256);
    expect_only_parse_error(text);
  }
}

// Random bytes are nearly always "binary"; token soup from cdd's vocabulary reaches deeper.
TEST(ReadCddFuzz, RandomTokens) {
  std::vector<std::string> words;
  std::istringstream vocabulary(
      "H-representation V-representation begin end linearity integer rational real * x - / . e "
      "0 1 2 3 -1 1/2 1/0 0.5 1e3 nan inf 99999999999999999999 1e99999999 08 0.08 -09/01 1e-07 "
      "0x1F 1e e5 /2 2/ .e1 + 1..2 -0 00 1/-2");
  for (std::string w; vocabulary >> w;) words.push_back(w);
  const std::vector<std::string> separators = {" ", "\n", "\t", "\r\n", "  "};
  const std::vector<std::string> types = {"integer", "rational", "real"};
  std::mt19937 rng(11);
  for (int trial = 0; trial < 3000; ++trial) {
    // Half of the inputs get a valid size line, so that the rows are parsed too.
    std::string text;
    if (rng() % 2 == 0) {
      text = "begin\n" + std::to_string(1 + rng() % 3) + " " + std::to_string(1 + rng() % 3) + " " +
             types[rng() % types.size()] + "\n";
    }
    const std::size_t count = rng() % 40;
    for (std::size_t i = 0; i < count; ++i) {
      text += words[rng() % words.size()];
      text += separators[rng() % separators.size()];
    }
    expect_only_parse_error(text);
  }
}

// Truncating a good file at every byte gives a ParseError with a line inside the file.
TEST(ReadCddFuzz, EveryTruncationOfAGoodFile) {
  const std::string good =
      "cube\nH-representation\nlinearity 1 2\nbegin\n 3 3 rational\n 0 1 0\n 0 1/2 1\n"
      " 1 -1 0\nend\n";
  ASSERT_NO_THROW(read(good));
  for (std::size_t n = 0; n + 1 < good.size(); ++n) {
    const std::string cut = good.substr(0, n);
    try {
      read(cut);
      ADD_FAILURE() << "accepted a truncated file:\n" << cut;
    } catch (const ParseError& e) {
      EXPECT_LE(e.line(), 9u) << e.what();
    }
  }
}

}  // namespace
}  // namespace polycone
