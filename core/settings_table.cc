#include "core/settings_table.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <system_error>

namespace ingress {
namespace {

using Type = SettingField::Type;

bool IsAngle(SettingUnit unit) {
  return unit == SettingUnit::kDegrees || unit == SettingUnit::kDegreesPerSecond;
}

// Quotes a value for an error message, cut short so a binary blob does not flood the terminal.
std::string Quoted(std::string_view text) {
  constexpr std::size_t kMaxShown = 60;
  std::string shown(text.substr(0, kMaxShown));
  if (text.size() > kMaxShown) shown += "...";
  return "'" + shown + "'";
}

std::string FormatNumber(double value) {
  std::array<char, 64> buffer{};
  auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), end);
}

// Dumped values carry 12 significant digits: 20 deg dumps as "20", not as the 19.999999999999996
// of an exact round trip through radians. Reading the dump back and dumping again gives the same
// text.
std::string FormatDumped(double value) {
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}

// Parses the whole of `text` as a number; from_chars is strict (no "0x", no trailing junk, no
// locale), which yaml-cpp's as<double> is not.
template <typename T>
bool ParseWhole(std::string_view text, T& out) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;  // from_chars refuses a leading '+'
  auto [ptr, ec] = std::from_chars(begin, end, out);
  return ec == std::errc() && ptr == end;
}

std::string_view Trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

std::string RangeText(const SettingSpec& spec) {
  return "[" + FormatNumber(spec.min) + ", " + FormatNumber(spec.max) + "] " +
         std::string(SettingUnitName(spec.unit));
}

std::string LocationOf(std::string_view source, const YAML::Mark& mark) {
  std::string where(source);
  if (!mark.is_null()) where += ":" + std::to_string(mark.line + 1);
  return where;
}

std::string_view FirstComponent(std::string_view key) { return key.substr(0, key.find('.')); }

// The prefix of `key` up to its last dot ("walkaround.tsdf" for "walkaround.tsdf.voxel_size").
std::string_view Prefix(std::string_view key) {
  const auto dot = key.rfind('.');
  return dot == std::string_view::npos ? std::string_view() : key.substr(0, dot);
}

// Parses one real in the user's unit and checks its range; returns it in the program's unit.
Status ParseReal(const SettingSpec& spec, std::string_view text, const std::string& where,
                 double& out) {
  const std::string key(spec.key);
  double value = 0;
  if (!ParseWhole(text, value) || !std::isfinite(value)) {
    return Error{where, key + " must be a finite number, got " + Quoted(text)};
  }
  if (value < spec.min || value > spec.max) {
    return Error{where, key + " = " + Quoted(text) + " is outside its range " + RangeText(spec)};
  }
  out = IsAngle(spec.unit) ? value * std::numbers::pi / 180.0 : value;
  return OkStatus();
}

double UserValue(const SettingSpec& spec, double value) {
  return IsAngle(spec.unit) ? value * 180.0 / std::numbers::pi : value;
}

template <typename T>
Status ParseInteger(const SettingSpec& spec, std::string_view text, const std::string& where,
                    bool store, T& out) {
  const std::string key(spec.key);
  T value{};
  if (!ParseWhole(text, value)) {
    return Error{where, key + " must be a whole number, got " + Quoted(text)};
  }
  if (static_cast<double>(value) < spec.min || static_cast<double>(value) > spec.max) {
    return Error{where, key + " = " + Quoted(text) + " is outside its range " + RangeText(spec)};
  }
  if (store) out = value;
  return OkStatus();
}

}  // namespace

std::string_view SettingUnitName(SettingUnit unit) {
  switch (unit) {
    case SettingUnit::kMetres:
      return "m";
    case SettingUnit::kSquareMetres:
      return "m^2";
    case SettingUnit::kDegrees:
      return "deg";
    case SettingUnit::kDegreesPerSecond:
      return "deg/s";
    case SettingUnit::kSeconds:
      return "s";
    case SettingUnit::kRatio:
      return "ratio";
    case SettingUnit::kCount:
      return "count";
    case SettingUnit::kSeed:
      return "seed";
    case SettingUnit::kFlag:
      return "true/false";
  }
  return "";
}

SettingsTableBase::SettingsTableBase(std::span<const SettingSpec> specs,
                                     std::span<const SettingOrdering> orderings,
                                     const void* tree_tag, std::string_view header)
    : specs_(specs), orderings_(orderings), header_(header) {
  for (const SettingSpec& spec : specs_) {
    INGRESS_CHECK(spec.field.tree_tag == tree_tag, "every key of a table reaches the same tree");
    INGRESS_CHECK((spec.unit == SettingUnit::kFlag) == (spec.field.type == Type::kBool),
                  "flags, and only flags, are bool fields");
    INGRESS_CHECK(
        !IsAngle(spec.unit) || spec.key.ends_with("_deg") || spec.key.ends_with("_deg_per_s"),
        "an angle's key says its unit");
  }
  for (const SettingOrdering& ordering : orderings_) {
    INGRESS_CHECK(Find(ordering.low_key) != nullptr && Find(ordering.high_key) != nullptr,
                  "an ordering names two keys of the table");
  }
}

const SettingSpec* SettingsTableBase::Find(std::string_view key) const {
  for (const SettingSpec& spec : specs_) {
    if (spec.key == key) return &spec;
  }
  return nullptr;
}

std::vector<SettingKey> SettingsTableBase::Keys() const {
  std::vector<SettingKey> keys;
  keys.reserve(specs_.size());
  for (const SettingSpec& spec : specs_) {
    keys.push_back({std::string(spec.key), std::string(SettingUnitName(spec.unit)),
                    std::string(spec.help), spec.min, spec.max});
  }
  return keys;
}

Status SettingsTableBase::Set(const SettingSpec& spec, std::string_view text,
                              const std::string& where, void* tree, bool store) const {
  void* address = spec.field.address(tree);
  const std::string key(spec.key);
  switch (spec.field.type) {
    case Type::kDouble: {
      double value = 0;
      INGRESS_RETURN_IF_ERROR(ParseReal(spec, text, where, value));
      if (store) *static_cast<double*>(address) = value;
      return OkStatus();
    }
    case Type::kFloat: {
      double value = 0;
      INGRESS_RETURN_IF_ERROR(ParseReal(spec, text, where, value));
      if (store) *static_cast<float*>(address) = static_cast<float>(value);
      return OkStatus();
    }
    case Type::kInt:
      return ParseInteger(spec, text, where, store, *static_cast<int*>(address));
    case Type::kInt64:
      return ParseInteger(spec, text, where, store, *static_cast<std::int64_t*>(address));
    case Type::kUint64:
      return ParseInteger(spec, text, where, store, *static_cast<std::uint64_t*>(address));
    case Type::kBool: {
      // 1 and 0 are read too: configurations written before flags were booleans use them.
      bool value = false;
      if (text == "true" || text == "1") {
        value = true;
      } else if (text != "false" && text != "0") {
        return Error{where, key + " must be true or false, got " + Quoted(text)};
      }
      if (store) *static_cast<bool*>(address) = value;
      return OkStatus();
    }
    case Type::kDoubleList: {
      // Comma-separated on the command line; a YAML sequence arrives joined the same way.
      std::vector<double> values;
      std::string_view rest = Trimmed(text);
      if (rest.starts_with('[') && rest.ends_with(']')) rest = rest.substr(1, rest.size() - 2);
      while (!Trimmed(rest).empty()) {
        const auto comma = rest.find(',');
        const std::string_view item = Trimmed(rest.substr(0, comma));
        double value = 0;
        INGRESS_RETURN_IF_ERROR(ParseReal(spec, item, where, value));
        values.push_back(value);
        if (comma == std::string_view::npos) break;
        rest = rest.substr(comma + 1);
      }
      if (store) *static_cast<std::vector<double>*>(address) = std::move(values);
      return OkStatus();
    }
  }
  return Error{where, key + " has a type the table cannot set"};
}

std::string SettingsTableBase::Text(const SettingSpec& spec, void* tree) const {
  const void* address = spec.field.address(tree);
  switch (spec.field.type) {
    case Type::kDouble:
      return FormatDumped(UserValue(spec, *static_cast<const double*>(address)));
    case Type::kFloat:
      return FormatDumped(UserValue(spec, *static_cast<const float*>(address)));
    case Type::kInt:
      return std::to_string(*static_cast<const int*>(address));
    case Type::kInt64:
      return std::to_string(*static_cast<const std::int64_t*>(address));
    case Type::kUint64:
      return std::to_string(*static_cast<const std::uint64_t*>(address));
    case Type::kBool:
      return *static_cast<const bool*>(address) ? "true" : "false";
    case Type::kDoubleList: {
      std::string text = "[";
      for (double value : *static_cast<const std::vector<double>*>(address)) {
        if (text.size() > 1) text += ", ";
        text += FormatDumped(UserValue(spec, value));
      }
      return text + "]";
    }
  }
  return "";
}

Status SettingsTableBase::Validate(void* tree) const {
  for (const SettingSpec& spec : specs_) {
    // Re-checks each field's range through its text form (as dumped), so a tree built in code is
    // held to the same rules as one read from YAML; nothing is written.
    INGRESS_RETURN_IF_ERROR(Set(spec, Text(spec, tree), std::string(spec.key), tree, false));
  }
  for (const SettingOrdering& ordering : orderings_) {
    const SettingSpec& low = *Find(ordering.low_key);
    const SettingSpec& high = *Find(ordering.high_key);
    double low_value = 0, high_value = 0;
    // Both texts passed Set above, so they parse.
    ParseWhole(Text(low, tree), low_value);
    ParseWhole(Text(high, tree), high_value);
    const bool ok = ordering.strict ? low_value < high_value : low_value <= high_value;
    if (!ok) {
      return Error{std::string(low.key), std::string(low.key) + " = " + Text(low, tree) +
                                             " must be " +
                                             (ordering.strict ? "below " : "at most ") +
                                             std::string(high.key) + " = " + Text(high, tree)};
    }
  }
  return OkStatus();
}

Status SettingsTableBase::ParseYaml(std::string_view yaml, std::string_view source,
                                    void* tree) const {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    return Error{LocationOf(source, e.mark), "not valid YAML: " + e.msg};
  }
  if (root.IsNull()) return Validate(tree);  // an empty text changes nothing
  if (!root.IsMap()) {
    return Error{LocationOf(source, root.Mark()), "the settings must be a mapping of groups"};
  }
  // Walks nested mappings down to the keys, depth first in file order.
  auto apply = [&](auto& self, const YAML::Node& map, const std::string& prefix) -> Status {
    for (const auto& entry : map) {
      const std::string key = prefix + entry.first.Scalar();
      const YAML::Node& value = entry.second;
      const std::string where = LocationOf(source, value.Mark());
      if (const SettingSpec* spec = Find(key); spec != nullptr) {
        if (spec->field.type == Type::kDoubleList && value.IsSequence()) {
          std::string joined;
          for (const auto& item : value) {
            if (!item.IsScalar()) return Error{where, key + " must be a list of numbers"};
            joined += (joined.empty() ? "" : ",") + item.Scalar();
          }
          INGRESS_RETURN_IF_ERROR(Set(*spec, joined, where, tree));
          continue;
        }
        if (!value.IsScalar()) return Error{where, key + " must be a single value"};
        INGRESS_RETURN_IF_ERROR(Set(*spec, value.Scalar(), where, tree));
        continue;
      }
      const bool is_group = std::any_of(specs_.begin(), specs_.end(), [&](const SettingSpec& spec) {
        return spec.key.starts_with(key + ".");
      });
      if (is_group && value.IsMap()) {
        INGRESS_RETURN_IF_ERROR(self(self, value, key + "."));
        continue;
      }
      std::string groups;
      for (const SettingSpec& spec : specs_) {
        const std::string group(FirstComponent(spec.key));
        if (groups.find("'" + group + "'") == std::string::npos) {
          groups += (groups.empty() ? "" : ", ") + ("'" + group + "'");
        }
      }
      return Error{LocationOf(source, entry.first.Mark()),
                   is_group ? key + " must be a mapping of its keys"
                            : "unknown key '" + key + "'" +
                                  (prefix.empty() ? " (the groups are " + groups + ")" : "")};
    }
    return OkStatus();
  };
  INGRESS_RETURN_IF_ERROR(apply(apply, root, ""));
  if (Status status = Validate(tree); !status.ok()) {
    return Error{std::string(source), status.error().what};
  }
  return OkStatus();
}

Status SettingsTableBase::LoadFile(const std::string& path, void* tree) const {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, "cannot open the file"};
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Error{path, "cannot read the file"};
  std::istringstream lines(text.str());
  bool has_content = false;
  for (std::string line; !has_content && std::getline(lines, line);) {
    const auto first = line.find_first_not_of(" \t\r");
    has_content = first != std::string::npos && line[first] != '#';
  }
  if (!has_content) return Error{path, "the file is empty (no key in it)"};
  return ParseYaml(text.str(), path, tree);
}

Status SettingsTableBase::Apply(std::string_view assignment, void* tree) const {
  const auto equals = assignment.find('=');
  if (equals == std::string_view::npos) {
    return Error{"--set", "expected group.field=value, got " + Quoted(assignment)};
  }
  const std::string key(assignment.substr(0, equals));
  const SettingSpec* spec = Find(key);
  if (spec == nullptr) return Error{"--set", "unknown key '" + key + "'"};
  return Set(*spec, assignment.substr(equals + 1), "--set", tree);
}

std::string SettingsTableBase::Dump(void* tree) const {
  std::ostringstream out;
  out << header_;
  std::vector<std::string_view> open;  // the mappings the previous key sat in
  for (const SettingSpec& spec : specs_) {
    std::vector<std::string_view> path;
    for (std::string_view rest = Prefix(spec.key); !rest.empty();) {
      const auto dot = rest.find('.');
      path.push_back(rest.substr(0, dot));
      if (dot == std::string_view::npos) break;
      rest = rest.substr(dot + 1);
    }
    std::size_t shared = 0;
    while (shared < path.size() && shared < open.size() && path[shared] == open[shared]) ++shared;
    for (std::size_t depth = shared; depth < path.size(); ++depth) {
      out << std::string(2 * depth, ' ') << path[depth] << ":\n";
    }
    open = path;
    const std::string_view prefix = Prefix(spec.key);
    const std::string_view leaf = prefix.empty() ? spec.key : spec.key.substr(prefix.size() + 1);
    out << std::string(2 * path.size(), ' ') << leaf << ": " << Text(spec, tree) << "  # "
        << SettingUnitName(spec.unit) << "; " << spec.help << "\n";
  }
  return out.str();
}

bool SettingsTableBase::FieldsDistinct(void* tree, std::string* problem) const {
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const auto* a = static_cast<const char*>(specs_[i].field.address(tree));
    for (std::size_t j = i + 1; j < specs_.size(); ++j) {
      const auto* b = static_cast<const char*>(specs_[j].field.address(tree));
      if (a < b + specs_[j].field.size && b < a + specs_[i].field.size) {
        if (problem != nullptr) {
          *problem = std::string(specs_[i].key) + " and " + std::string(specs_[j].key) +
                     " reach the same field";
        }
        return false;
      }
    }
  }
  return true;
}

}  // namespace ingress
