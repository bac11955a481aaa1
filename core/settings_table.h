// SettingsTable<Tree>: a tree of plain settings structs read from YAML, set by name, validated
// and dumped, from one table of keys.
//
// Each key names one field of the tree ("floor.z_max", "xtion.sunlight", "walkaround.tsdf.
// voxel_size"), with its unit, its range and one line of help. The structs keep their defaults
// and the reasons for them; the table adds what a user needs to set a field from outside. The
// table is the only place a field becomes reachable; tests hold every tree to "each field is
// reached by exactly one key" (FieldsDistinct, and a count of each struct's members).
//
// Units inside the program are SI and radians (REP-103); keys of angles end in `_deg` and are
// written in degrees in YAML and on the command line, converted here and nowhere else.
#ifndef INGRESS_CORE_SETTINGS_TABLE_H_
#define INGRESS_CORE_SETTINGS_TABLE_H_

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/check.h"
#include "core/result.h"

namespace ingress {

enum class SettingUnit {
  kMetres,
  kSquareMetres,
  kDegrees,           // stored in radians
  kDegreesPerSecond,  // stored in radians per second
  kSeconds,
  kRatio,
  kCount,
  kSeed,
  kFlag,  // true or false
};

std::string_view SettingUnitName(SettingUnit unit);

// Where a key's value lives: a function from the tree to the field, and the field's type.
struct SettingField {
  enum class Type { kDouble, kFloat, kInt, kInt64, kUint64, kBool, kDoubleList };
  Type type;
  void* (*address)(void* tree);
  const void* tree_tag;  // which tree type `address` takes (checked when a table is made)
  std::size_t size;      // sizeof the field, for FieldsDistinct
};

namespace settings_internal {

template <typename Tree>
inline constexpr char kTreeTag = 0;

template <typename T>
struct MemberPointer;
template <typename Class, typename Member>
struct MemberPointer<Member Class::*> {
  using ClassType = Class;
  using MemberType = Member;
};

template <typename T>
constexpr SettingField::Type TypeOf() {
  if constexpr (std::is_same_v<T, double>) return SettingField::Type::kDouble;
  if constexpr (std::is_same_v<T, float>) return SettingField::Type::kFloat;
  if constexpr (std::is_same_v<T, int>) return SettingField::Type::kInt;
  if constexpr (std::is_same_v<T, std::int64_t>) return SettingField::Type::kInt64;
  if constexpr (std::is_same_v<T, std::uint64_t>) return SettingField::Type::kUint64;
  if constexpr (std::is_same_v<T, bool>) return SettingField::Type::kBool;
  if constexpr (std::is_same_v<T, std::vector<double>>) return SettingField::Type::kDoubleList;
}

template <typename T>
constexpr bool kSupported =
    std::is_same_v<T, double> || std::is_same_v<T, float> || std::is_same_v<T, int> ||
    std::is_same_v<T, std::int64_t> || std::is_same_v<T, std::uint64_t> ||
    std::is_same_v<T, bool> || std::is_same_v<T, std::vector<double>>;

}  // namespace settings_internal

// The field tree.*m0.*m1... (one to three member pointers, outermost first), e.g.
// FieldAt<&Config::floor, &FloorConfig::z_max>().
template <auto First, auto... Rest>
constexpr SettingField FieldAt() {
  using Tree = typename settings_internal::MemberPointer<decltype(First)>::ClassType;
  using Value = std::remove_reference_t<decltype(((std::declval<Tree&>().*First).*....*Rest))>;
  static_assert(settings_internal::kSupported<Value>, "a setting is a number, a flag or a list");
  return {settings_internal::TypeOf<Value>(),
          [](void* tree) -> void* { return &((static_cast<Tree*>(tree)->*First).*....*Rest); },
          &settings_internal::kTreeTag<Tree>, sizeof(Value)};
}

struct SettingSpec {
  std::string_view key;  // as the user writes it: "group.field", "group.sub.field" or "field"
  SettingUnit unit;
  SettingField field;
  double min;  // in the user's unit (degrees for angles), inclusive; a list's every element
  double max;
  std::string_view help;  // one line, with the source of the default
};

// A relation between two keys that validation checks: low < high (strict) or low <= high.
struct SettingOrdering {
  std::string_view low_key;
  std::string_view high_key;
  bool strict;
};

// One key as `config keys` lists it.
struct SettingKey {
  std::string name;
  std::string unit;
  std::string help;
  double min = 0;  // the range, in the user's unit
  double max = 0;
};

// The type-erased implementation; SettingsTable<Tree> is the interface.
class SettingsTableBase {
 public:
  SettingsTableBase(std::span<const SettingSpec> specs, std::span<const SettingOrdering> orderings,
                    const void* tree_tag, std::string_view header);

  bool HasKey(std::string_view key) const { return Find(key) != nullptr; }
  std::vector<SettingKey> Keys() const;

 protected:
  Status Validate(void* tree) const;
  Status ParseYaml(std::string_view yaml, std::string_view source, void* tree) const;
  Status LoadFile(const std::string& path, void* tree) const;
  Status Apply(std::string_view assignment, void* tree) const;
  std::string Dump(void* tree) const;
  // Whether no two keys reach overlapping bytes of the tree.
  bool FieldsDistinct(void* tree, std::string* problem) const;

 private:
  const SettingSpec* Find(std::string_view key) const;
  // Parses `text` for `spec`'s field and, when `store`, writes it.
  Status Set(const SettingSpec& spec, std::string_view text, const std::string& where, void* tree,
             bool store = true) const;
  std::string Text(const SettingSpec& spec, void* tree) const;

  std::span<const SettingSpec> specs_;
  std::span<const SettingOrdering> orderings_;
  std::string header_;
};

template <typename Tree>
class SettingsTable : public SettingsTableBase {
 public:
  // `header` opens the dump: comment lines ("# ...\n") that say what the tree is.
  SettingsTable(std::span<const SettingSpec> specs, std::span<const SettingOrdering> orderings,
                std::string_view header)
      : SettingsTableBase(specs, orderings, &settings_internal::kTreeTag<Tree>, header) {}

  // Checks every field against its range and the orderings.
  Status Validate(const Tree& tree) const {
    Tree copy = tree;  // the fields are reached through a mutable tree; nothing is written
    return SettingsTableBase::Validate(&copy);
  }
  // Applies YAML (nested mappings of the keys' components) on top of `base`; `source` names it in
  // errors with the line. Keys absent keep their value. The result is validated.
  Result<Tree> ParseYaml(std::string_view yaml, std::string_view source, Tree base) const {
    INGRESS_RETURN_IF_ERROR(SettingsTableBase::ParseYaml(yaml, source, &base));
    return base;
  }
  // Reads a file as ParseYaml; a file with no key in it is refused (most likely a write that did
  // not finish, not a wish for the defaults, which need no file).
  Result<Tree> LoadFile(const std::string& path, Tree base) const {
    INGRESS_RETURN_IF_ERROR(SettingsTableBase::LoadFile(path, &base));
    return base;
  }
  // One "key=value" as `--set` takes it; the orderings are not checked (Validate after all).
  Status Apply(std::string_view assignment, Tree& tree) const {
    return SettingsTableBase::Apply(assignment, &tree);
  }
  // YAML that ParseYaml reads back to the same values, each key's unit and help as a comment.
  std::string Dump(const Tree& tree) const {
    Tree copy = tree;
    return SettingsTableBase::Dump(&copy);
  }
  // For tests: no two keys reach the same field (with a count of the structs' members, that
  // every field is reached by exactly one key).
  bool FieldsDistinct(std::string* problem) const {
    Tree tree{};
    return SettingsTableBase::FieldsDistinct(&tree, problem);
  }
};

}  // namespace ingress

#endif  // INGRESS_CORE_SETTINGS_TABLE_H_
