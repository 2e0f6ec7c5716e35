// Error lines quote at most ~80 characters of an offending value (io/error_text.hpp), in every
// reader: the config (values, keys, --set items, the file name), system.initial, and the helper
// itself (one line, head and tail, never a split UTF-8 character).
#include "io/error_text.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/errors.hpp"
#include "io/config.hpp"

namespace grangas {
namespace {

const std::string kLong(10000, 'x');  // the offending value of every case

std::string error_of(const std::string& toml, const std::vector<std::string>& sets = {}) {
  try {
    parse_config(toml, sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no InputError>";
}

// One line that quotes the value cut (no run of more than kMaxQuoted of its characters), or
// (`quoted` false) does not quote it at all.
void expect_capped(const std::string& msg, bool quoted = true) {
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  EXPECT_EQ(msg.find(std::string(kMaxQuoted + 1, 'x')), std::string::npos) << msg.size();
  EXPECT_EQ(msg.find("xxx...xxx") != std::string::npos, quoted) << msg.substr(0, 300);
  EXPECT_LT(msg.size(), 600u) << msg.substr(0, 300);
}

TEST(ErrorText, ShortTextIsKeptAndLongTextKeepsHeadAndTail) {
  EXPECT_EQ(quote_value("system.restitution"), "system.restitution");
  EXPECT_EQ(quote_value(std::string(kMaxQuoted, 'a')), std::string(kMaxQuoted, 'a'));
  const std::string path = "/very/" + std::string(200, 'd') + "/initial_state.h5";
  const std::string q = quote_value(path);
  EXPECT_EQ(q.size(), kMaxQuoted);
  EXPECT_EQ(q.substr(0, 6), "/very/");
  EXPECT_NE(q.find("..."), std::string::npos);
  EXPECT_EQ(q.substr(q.size() - 17), "/initial_state.h5");  // the file name survives
}

TEST(ErrorText, ControlCharactersBecomeSpaces) {
  EXPECT_EQ(quote_value("a\nb\r\tc\x01"), "a b  c ");
}

TEST(ErrorText, NeverSplitsAUtf8Character) {
  std::string e;
  for (int i = 0; i < 100; ++i) e += "\xC3\xA9";  // é
  const std::string q = quote_value(e);
  EXPECT_LE(q.size(), kMaxQuoted);
  const size_t dots = q.find("...");
  ASSERT_NE(dots, std::string::npos);
  EXPECT_EQ(dots % 2, 0u);                   // whole characters before ...
  EXPECT_EQ((q.size() - dots - 3) % 2, 0u);  // and after
  EXPECT_EQ(q[dots + 3], '\xC3');
}

TEST(ErrorText, ConfigValuesKeysAndSetItemsAreCapped) {
  expect_capped(error_of("[forcing]\nkind = \"" + kLong + "\"\n"));          // one_of
  expect_capped(error_of("[system]\nrestitution = \"" + kLong + "\"\n"));    // type error
  expect_capped(error_of("[system]\nrestitution = [\"" + kLong + "\"]\n"));  // an array
  expect_capped(error_of("[system]\n" + kLong + " = 1\n"));                  // unknown key
  expect_capped(error_of("[" + kLong + "]\n"));                              // unknown table
  expect_capped(error_of("", {kLong}));                                      // --set, no '='
  expect_capped(error_of("", {"forcing.kind=" + kLong}));
  expect_capped(error_of("[system]\nrestitution = 0.5 " + kLong + "\n"), false);  // syntax
}

TEST(ErrorText, ConfigFileNamesAreCapped) {
  try {
    load_config_file("/nonexistent/" + kLong + ".toml", {});
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    expect_capped(e.what());
  }
}

TEST(ErrorText, InitialStateSpecsAreCapped) {
  expect_capped(error_of("[system]\ninitial = \"/nonexistent/" + kLong + ".h5\"\n"));
  expect_capped(error_of("[system]\ninitial = \"" + kLong + ".h5:3\"\n"));
  // A frame number beyond 64 bits is a one-line refusal, not an unexpected error.
  const std::string msg = error_of("[system]\ninitial = \"a.h5:99999999999999999999999\"\n");
  EXPECT_NE(msg.find("system.initial"), std::string::npos) << msg;
}

}  // namespace
}  // namespace grangas
