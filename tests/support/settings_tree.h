// Checks that hold for every settings tree (core/settings_table.h): each struct's members are
// each reached by exactly one key, and every key round-trips through `--set`, the dump and YAML.
#ifndef INGRESS_TESTS_SUPPORT_SETTINGS_TREE_H_
#define INGRESS_TESTS_SUPPORT_SETTINGS_TREE_H_

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

#include "core/settings_table.h"

namespace ingress::testing {

// The number of members of an aggregate: the most initializers T{...} takes. Converts to any
// member type, so it counts members, not their fields (no brace elision happens).
struct AnyMember {
  template <typename T>
  operator T() const;  // NOLINT(google-explicit-constructor): only named in unevaluated contexts
};

template <typename T, typename... Members>
constexpr std::size_t MemberCount() {
  if constexpr (requires { T{Members{}..., AnyMember{}}; }) {
    return MemberCount<T, Members..., AnyMember>();
  } else {
    return sizeof...(Members);
  }
}

// The keys under `prefix` ("floor." or "walkaround.tsdf."), not those of a deeper group.
inline std::size_t KeysDirectlyUnder(const SettingsTableBase& table, const std::string& prefix) {
  std::size_t n = 0;
  for (const SettingKey& key : table.Keys()) {
    if (key.name.rfind(prefix, 0) == 0 && key.name.find('.', prefix.size()) == std::string::npos) {
      ++n;
    }
  }
  return n;
}

// The lines of a dump, in order.
inline std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The value `key` has in a dump: the text after "leaf: " on its line (within its groups' mappings,
// followed by indentation), before the comment.
inline std::string DumpedValue(const std::string& dump, const std::string& key) {
  std::vector<std::string> path;  // the mappings the current line sits in
  for (const std::string& line : Lines(dump)) {
    const auto start = line.find_first_not_of(' ');
    if (start == std::string::npos || line[start] == '#') continue;
    path.resize(std::min(path.size(), start / 2));
    const auto colon = line.find(':', start);
    const std::string name = line.substr(start, colon - start);
    if (colon + 1 == line.size()) {
      path.push_back(name);
      continue;
    }
    std::string full;
    for (const std::string& group : path) full += group + ".";
    if (full + name == key) {
      const std::string rest = line.substr(colon + 2);
      return rest.substr(0, rest.find("  #"));
    }
  }
  return "";
}

// YAML that sets one dotted key: "a:\n  b:\n    c: value\n".
inline std::string NestedYaml(const std::string& key, const std::string& value) {
  std::string yaml, indent;
  std::size_t begin = 0;
  for (std::size_t dot; (dot = key.find('.', begin)) != std::string::npos; begin = dot + 1) {
    yaml += indent + key.substr(begin, dot - begin) + ":\n";
    indent += "  ";
  }
  return yaml + indent + key.substr(begin) + ": " + value + "\n";
}

// For every key: a value other than the default (a flag flipped, a number nudged within its
// range, the way that keeps the tree valid) set by `--set` changes that key's dumped value and no
// other; the dump reads back to the same tree; and the same value set from YAML gives the same.
template <typename Tree>
void ExpectEveryKeyRoundTrips(const SettingsTable<Tree>& table, const Tree& defaults) {
  const std::string default_dump = table.Dump(defaults);
  const std::vector<std::string> default_lines = Lines(default_dump);
  for (const SettingKey& key : table.Keys()) {
    SCOPED_TRACE(key.name);
    const std::string old_text = DumpedValue(default_dump, key.name);
    ASSERT_FALSE(old_text.empty());
    std::vector<std::string> candidates;
    if (key.unit == "true/false") {
      candidates = {old_text == "true" ? "false" : "true"};
    } else if (old_text.front() == '[') {
      candidates = {"[" + std::to_string(key.min) + "]", "[]"};
    } else {
      const double old_value = std::stod(old_text);
      const bool whole = old_text.find_first_of(".e") == std::string::npos &&
                         (key.unit == "count" || key.unit == "seed");
      for (const double direction : {1.0, -1.0}) {
        const double room = direction > 0 ? key.max - old_value : old_value - key.min;
        if (room <= 0) continue;
        std::ostringstream value;
        if (whole) {
          value << static_cast<long long>(old_value) + static_cast<long long>(direction);
        } else {
          value.precision(12);
          value << old_value + direction * room * 1e-3;
        }
        candidates.push_back(value.str());
      }
    }
    bool round_tripped = false;
    for (const std::string& text : candidates) {
      Tree set = defaults;
      ASSERT_TRUE(table.Apply(key.name + "=" + text, set).ok());
      if (!table.Validate(set).ok()) continue;  // this way breaks an ordering; try the other
      const std::string dump = table.Dump(set);
      const std::vector<std::string> lines = Lines(dump);
      ASSERT_EQ(lines.size(), default_lines.size());
      int changed = 0;
      for (std::size_t i = 0; i < lines.size(); ++i) changed += lines[i] != default_lines[i];
      EXPECT_EQ(changed, 1) << "--set " << key.name << "=" << text << " changed " << changed
                            << " lines of the dump";
      EXPECT_NE(DumpedValue(dump, key.name), old_text);
      Result<Tree> read_back = table.ParseYaml(dump, "<dump>", Tree{});
      ASSERT_TRUE(read_back.ok()) << read_back.error().Message();
      EXPECT_EQ(table.Dump(read_back.value()), dump);
      Result<Tree> from_yaml = table.ParseYaml(NestedYaml(key.name, text), "<yaml>", defaults);
      ASSERT_TRUE(from_yaml.ok()) << from_yaml.error().Message();
      EXPECT_EQ(table.Dump(from_yaml.value()), dump);
      round_tripped = true;
      break;
    }
    EXPECT_TRUE(round_tripped) << "no other valid value was found for " << key.name;
  }
}

}  // namespace ingress::testing

#endif  // INGRESS_TESTS_SUPPORT_SETTINGS_TREE_H_
