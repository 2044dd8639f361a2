// The tools' one number reader (tool_options): plain decimals only, the same in any
// locale (std::from_chars), so a command line means one thing.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "boomrt/tool_options/number_text.hpp"
#include "boomrt/tool_options/option_parser.hpp"

namespace boomrt::tool_options {
namespace {

TEST(NumberText, AcceptsPlainDecimals) {
  for (const auto& [text, want] : std::vector<std::pair<const char*, double>>{
           {"0", 0}, {"-0.5", -0.5}, {"+2.5", 2.5}, {"1e3", 1000}, {"1E-3", 0.001}, {".25", 0.25}, {"1e308", 1e308}}) {
    double v = -1;
    EXPECT_TRUE(parse_double(text, v)) << text;
    EXPECT_EQ(v, want) << text;
  }
}

TEST(NumberText, RefusesHexSpacesNonFiniteAndEmpty) {
  for (const char* text : {"", " 1", "1 ", "0x10", "0X1p3", "nan", "-inf", "inf", "1e400", "1,5", "+-1", "++1", "-",
                           "1e", "abc", "5kg"}) {
    double v = 7;
    EXPECT_FALSE(parse_double(text, v)) << "'" << text << "'";
    EXPECT_EQ(v, 7) << "left as it was: '" << text << "'";
  }
}

TEST(NumberText, IntegersInRangeOnly) {
  int v = 0;
  EXPECT_TRUE(parse_int("80", 1, 99, v));
  EXPECT_EQ(v, 80);
  for (const char* text : {"0", "100", "8.0", "0x10", " 8", "8 ", "", "99999999999999999999"}) {
    EXPECT_FALSE(parse_int(text, 1, 99, v)) << "'" << text << "'";
  }
}

TEST(NumberText, ListsNameTheOptionAndTheEntry) {
  std::vector<double> out;
  std::string error;
  EXPECT_TRUE(parse_number_list("q", "-0.5,0.2,3", 3, out, error)) << error;
  EXPECT_EQ(out, (std::vector<double>{-0.5, 0.2, 3}));
  EXPECT_FALSE(parse_number_list("q", "1,,3", 3, out, error));
  EXPECT_EQ(error, "--q: '' is not a finite number (entry 2)");
  EXPECT_FALSE(parse_number_list("qd", "1,2", 3, out, error));
  EXPECT_EQ(error, "--qd: expected 3 comma-separated numbers, got 2");
}

TEST(OptionParser, NegativeValuesInBothSpellingsAndOneLineErrors) {
  const std::vector<OptionSpec> specs = {{"q", true, ""}, {"json", false, ""}, {"help", false, ""}};
  {
    Args a;
    std::string error;
    const char* argv[] = {"tool", "--q", "-0.5,0.2", "--json"};
    ASSERT_TRUE(a.parse(4, argv, 1, specs, error)) << error;
    EXPECT_EQ(a.value("q"), "-0.5,0.2");
  }
  {
    Args a;
    std::string error;
    const char* argv[] = {"tool", "--q=-0.5,0.2", "-h"};
    ASSERT_TRUE(a.parse(3, argv, 1, specs, error)) << error;
    EXPECT_EQ(a.value("q"), "-0.5,0.2");
    EXPECT_TRUE(a.has("help"));
  }
  const std::vector<std::pair<std::vector<const char*>, std::string>> bad = {
      {{"tool", "--q"}, "option --q needs a value"},
      {{"tool", "--q", "--json"}, "option --q needs a value (got option --json)"},
      {{"tool", "--json=1"}, "option --json takes no value"},
      {{"tool", "--json", "--json"}, "option --json given twice"},
      {{"tool", "--frob"}, "unknown option --frob"},
      {{"tool", "stray"}, "unexpected argument 'stray' (options start with --)"},
  };
  for (const auto& [argv, message] : bad) {
    Args a;
    std::string error;
    EXPECT_FALSE(a.parse(static_cast<int>(argv.size()), argv.data(), 1, specs, error)) << message;
    EXPECT_EQ(error, message);
    EXPECT_EQ(error.find('\n'), std::string::npos);
  }
}

TEST(OptionParser, RangedNumbersNameTheOption) {
  const std::vector<OptionSpec> specs = {{"rate", true, ""}};
  Args a;
  std::string error;
  const char* argv[] = {"tool", "--rate", "0x10"};
  ASSERT_TRUE(a.parse(3, argv, 1, specs, error));
  double rate = 1000;
  EXPECT_FALSE(read_double(a, "rate", {1, 10000, false, "a rate in Hz in [1, 10000]"}, rate, error));
  EXPECT_EQ(error, "--rate: '0x10' is not a rate in Hz in [1, 10000]");
  EXPECT_EQ(rate, 1000);
  double absent = 5;
  EXPECT_TRUE(read_double(Args{}, "rate", {1, 10000, false, ""}, absent, error));
  EXPECT_EQ(absent, 5);
}

}  // namespace
}  // namespace boomrt::tool_options
