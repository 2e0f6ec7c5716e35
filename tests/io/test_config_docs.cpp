// Keeps docs/config.md honest: it lists exactly the keys declared in io/config_schema.hpp with
// their defaults, to_toml writes every one of them, and the docs' example parses.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "io/config.hpp"
#include "io/config_schema.hpp"

namespace grangas {
namespace {

std::string docs() {
  std::ifstream in(GRANGAS_CONFIG_DOC);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// "table.key" -> default column for every row "| `key` | default | ..." under "## [table]",
// with the backticks of the default removed.
std::map<std::string, std::string> documented_keys(const std::string& text) {
  std::map<std::string, std::string> keys;
  std::istringstream in(text);
  std::string line, table;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) table.clear();
    if (line.rfind("## [", 0) == 0) table = line.substr(4, line.find(']') - 4);
    if (line.rfind("## [[", 0) == 0) table = line.substr(5, line.find(']') - 5);  // arrays
    if (!table.empty() && line.rfind("| `", 0) == 0) {
      const std::string key = line.substr(3, line.find('`', 3) - 3);
      const size_t b = line.find('|', 1) + 1, e = line.find('|', b);
      std::string def = line.substr(b, e - b);
      std::erase(def, '`');
      keys[table + "." + key] = def.substr(1, def.size() - 2);  // the cell's padding spaces
    }
  }
  return keys;
}

// The same from the schema (io/config_schema.hpp): every declared key and its default.
std::map<std::string, std::string> declared_keys() {
  std::map<std::string, std::string> keys;
  for (const config_schema::KeyInfo& k : config_schema::key_infos()) {
    keys[k.table + "." + k.name] = k.default_text;
  }
  return keys;
}

// "table.key" for every assignment in a TOML text written by to_toml.
std::set<std::string> written_keys(const std::string& toml) {
  std::set<std::string> keys;
  std::istringstream in(toml);
  std::string line, table;
  while (std::getline(in, line)) {
    if (line.rfind('[', 0) == 0) table = line.substr(1, line.find(']') - 1);
    if (line.rfind("[[", 0) == 0) table = line.substr(2, line.find(']') - 2);  // arrays
    const size_t eq = line.find('=');
    if (line.rfind('#', 0) != 0 && eq != std::string::npos) {
      keys.insert(table + "." + line.substr(0, line.find_first_of(" =")));
    }
  }
  return keys;
}

TEST(ConfigDocs, ListEveryDeclaredKeyWithItsDefaultAndNoOther) {
  const std::string text = docs();
  ASSERT_FALSE(text.empty()) << GRANGAS_CONFIG_DOC;
  EXPECT_EQ(documented_keys(text), declared_keys());
}

TEST(ConfigDocs, TheWriterWritesEveryDeclaredKey) {
  std::set<std::string> declared;
  for (const auto& [key, def] : declared_keys()) declared.insert(key);
  // strength is only written when given; the arrays of tables only when they have elements,
  // and a species' fraction is resolved into its count.
  const std::string mixture =
      "[[species]]\nname = \"a\"\ncount = 10\n[[species]]\nname = \"b\"\ncount = 20\n"
      "[[restitution_pairs]]\nspecies = [\"a\", \"b\"]\nrestitution = 0.7\n";
  std::set<std::string> written = written_keys(to_toml(parse_config(mixture, {"forcing.strength=1"})));
  written.insert("species.fraction");
  EXPECT_EQ(written, declared);
}

TEST(ConfigDocs, ExamplesParse) {
  const std::string text = docs();
  size_t blocks = 0;
  for (size_t begin = text.find("```toml\n"); begin != std::string::npos;
       begin = text.find("```toml\n", begin + 8), ++blocks) {
    const size_t end = text.find("```", begin + 8);
    const std::string block = text.substr(begin + 8, end - begin - 8);
    EXPECT_NO_THROW(parse_config(block)) << block;
  }
  EXPECT_GE(blocks, 2u);  // the mixture's and the final example's
  const size_t example = text.find("```toml\n", text.find("## Example"));
  ASSERT_NE(example, std::string::npos);
  const size_t end = text.find("```", example + 8);
  const Config c = parse_config(text.substr(example + 8, end - example - 8));
  EXPECT_DOUBLE_EQ(c.system.restitution, 0.8);
}

}  // namespace
}  // namespace grangas
