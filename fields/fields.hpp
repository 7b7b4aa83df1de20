#pragma once
// The field vocabulary (docs/architecture.md, "The typed spec"). Each parameter struct
// lists its fields once, in a describe() beside it:
//
//   void describe(Binder& b, MotorParams& m) {
//     b(m.w_max_rad_s, {"w_max_rad_s", "rad/s", kPositive, "rotor speed at full throttle"});
//     b(m.time_constant_s, {"time_constant_s", "s", kNonNegative, "first-order lag; 0: an ideal motor"});
//   }
//
// A Binder turns each line into a Field: the key, the unit, the range and the doc line,
// bound to the member. Everything that reads, writes, overrides, checks or documents a
// struct walks its Fields: the scenario layer's YAML reader and writer, --set, a sweep's
// values, Python's spec access, the key tables of docs/scenarios.md, and check_fields,
// the single-field ranges every validate() starts from. A new parameter is one line.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "quadsim/fields/config_error.hpp"
#include "quadsim/fields/field_path.hpp"

namespace quadsim {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// The allowed values of a number: lo < (or <=) v < (or <=) hi; finite unless `finite` is
// false (then an infinite value the bounds allow, a window's open end, passes).
struct Range {
  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;
  bool hi_open = false;
  bool finite = true;
  bool contains(double v) const;
  std::string describe() const;  // "> 0", ">= 0", "<= 5", "in [0, 1)"
};
inline constexpr Range kAny{};
inline constexpr Range kPositive{0.0, kInf, true};
inline constexpr Range kNonNegative{0.0, kInf};

enum class Presence { optional, required };

// What a field is: how files name it and what it means. The unit is "-" for a
// dimensionless number and "" for a mapping or a list; the doc line is docs/scenarios.md's.
struct FieldInfo {
  std::string_view key;
  std::string_view unit = "";
  Range range = kAny;
  std::string_view doc = "";
  Presence presence = Presence::optional;
};

// One table of names per enum: what the files, the command line, telemetry and
// summary.json call each enumerator (names[i] names the enumerator of value i). Each
// enum's table sits beside the enum; every reader and writer goes through it.
template <class Enum>
struct EnumNames;

template <class E>
concept NamedEnum = std::is_enum_v<E> && requires { EnumNames<E>::names; };

template <NamedEnum Enum>
constexpr std::string_view name_of(Enum e) {
  return EnumNames<Enum>::names[static_cast<std::size_t>(e)];
}

// The enumerator called `name`, if any.
template <NamedEnum Enum>
constexpr std::optional<Enum> parse_name(std::string_view name) {
  const auto& names = EnumNames<Enum>::names;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<Enum>(i);
  }
  return std::nullopt;
}

// The enumerator called `name`, which must be one of the names.
template <NamedEnum Enum>
constexpr Enum enum_named(std::string_view name) {
  return *parse_name<Enum>(name);
}

// The names of a variant's alternatives by index, and the key that holds the name (a
// reference's "type", an obstacle's "shape"). An empty name is an alternative no tag
// selects: a ScalarSignal's constant, which a plain number is.
template <class Variant>
struct VariantNames;

// A table of timed rows (a wind or rotor-speed series): time first, strictly increasing;
// written inline, or read from a CSV file, whose name it keeps.
struct TimedTable {
  std::filesystem::path file;              // the CSV it came from; empty: written inline
  std::vector<std::vector<double>> rows;   // [t_s, values...]
  friend bool operator==(const TimedTable&, const TimedTable&) = default;
};
// The values at t_s (the row without its time): linear between rows, the first row's
// before them and the last row's after; none for an empty table.
std::vector<double> values_at(const TimedTable& table, double t_s);

struct Field;
using Fields = std::vector<Field>;

// How a bound member is reached, by what it holds.
struct NumberRef {
  double* value = nullptr;
  std::optional<double>* optional = nullptr;  // instead of value: a number a file may leave out
};
struct IntegerRef {
  std::int64_t* value = nullptr;
};
struct NaturalRef {  // an integer in [0, 2^64), a seed
  std::uint64_t* value = nullptr;
};
struct BooleanRef {
  bool* value = nullptr;
};
struct TextRef {
  std::string* value = nullptr;
};
struct FileRef {  // a file that must exist; relative names resolve beside the scenario, then in the assets
  std::filesystem::path* value = nullptr;
};
struct NamesRef {
  std::vector<std::string>* value = nullptr;
};
struct VectorRef {  // a list of numbers of any length (its struct's validate() checks the length)
  std::vector<double>* value = nullptr;
};
// A fixed-length list of numbers. With `broadcast`, one number sets them all; with
// `derived`, the word `derived_word` ("hover") leaves them to be derived.
struct NumbersRef {
  double* data = nullptr;
  std::size_t count = 0;
  bool broadcast = false;
  bool* derived = nullptr;
  std::string_view derived_word = {};
};
// One of a set of names (an enum, a registry's types). A tag chooses which other fields
// its mapping has, so readers read it first.
struct ChoiceRef {
  std::span<const std::string_view> names = {};
  std::function<std::optional<std::size_t>()> get;  // nullopt: an optional choice left out
  std::function<void(std::optional<std::size_t>)> set;
  bool tag = false;
  bool optional = false;
};
struct TableRef {
  TimedTable* value = nullptr;
  std::size_t width = 0;        // numbers per row, time included
  std::string_view csv_header = {};  // the CSV form's header, e.g. "t,wx,wy,wz"
  Range values = kAny;          // of every number but the time
};
struct GroupRef;
struct ListRef;
struct DefaultGroup;
using FieldRef = std::variant<NumberRef, IntegerRef, NaturalRef, BooleanRef, TextRef, FileRef, NamesRef, VectorRef,
                              NumbersRef, ChoiceRef, TableRef, std::shared_ptr<GroupRef>, std::shared_ptr<ListRef>>;

// A mapping: its fields now (a tag's value may change which), and how a file may write it
// otherwise than as a mapping of its fields.
struct GroupRef {
  std::function<Fields()> fields;
  // A default instance of what the mapping holds (of its alternative, its type), as a
  // mapping: what a writer leaves out. Empty: write every field.
  std::function<DefaultGroup()> defaults;
  // Where `defaults` follows the mapping's tags (the default of its type, its preset), the
  // default of the mapping itself, whose tags are the ones a writer leaves out. Empty:
  // `defaults` is that default.
  std::function<DefaultGroup()> untagged_defaults;
  // Back to a default instance: an override replaces a whole mapping.
  std::function<void()> reset;
  // An optional mapping, absent unless a file writes it (world.wind.turbulence).
  std::function<bool()> present;
  std::function<void(bool)> set_present;
  // A scalar stands for one field (`collides_with: wall` for {name: wall}); and when it
  // is written so.
  std::function<Field()> scalar_form;
  std::function<bool()> written_as_scalar;
  // A scalar names a file that holds the mapping (a controller config), kept here; the
  // mapping is written as the file's name while nothing was changed since it was read.
  std::filesystem::path* file = nullptr;
  std::function<bool()> unchanged_since_read;
  std::function<void()> mark_read;
  // Called with the mapping's keys before fields() (a scenario that lists its vehicles).
  std::function<void(const std::vector<std::string>& keys)> prepare;
  // Why a key the mapping does not have belongs elsewhere, or "".
  std::function<std::string(std::string_view key)> misplaced;
  // Keyed alternatives: the mapping has exactly one key, which names the alternative
  // (an expectation, `max_tilt: 10`); fields() then holds that one key's mapping.
  std::span<const std::string_view> keyed = {};
  std::function<std::size_t()> alternative;
  std::function<void(std::size_t)> select;
};

// A default instance and its mapping (the instance kept alive by the pointer).
struct DefaultGroup {
  std::shared_ptr<const void> instance;
  GroupRef group;
};

// A list of mappings.
struct ListRef {
  std::function<std::size_t()> size;
  std::function<void(std::size_t)> resize;  // to n default elements
  std::function<GroupRef(std::size_t)> element;
};

struct Field {
  FieldInfo info;
  FieldRef ref;
};

namespace detail {
template <class V, std::size_t... I>
void emplace_alternative(V& v, std::size_t i, std::index_sequence<I...>) {
  ((i == I ? void(v.template emplace<I>()) : void()), ...);
}
}  // namespace detail

// Makes alternative i of the variant, default-constructed.
template <class... A>
void emplace_alternative(std::variant<A...>& v, std::size_t i) {
  detail::emplace_alternative(v, i, std::index_sequence_for<A...>{});
}

class Binder;
// A struct that lists its fields in describe(Binder&, T&), found by argument-dependent
// lookup beside the struct.
template <class T>
concept Described = requires(Binder& b, T& t) { describe(b, t); };
// A struct whose mapping needs more than its fields (a scalar form, a file form, keyed
// alternatives): make_group(T&) builds its GroupRef.
template <class T>
concept Grouped = requires(T& t) {
  { make_group(t) } -> std::same_as<GroupRef>;
};
template <class T>
struct IsVariant : std::false_type {};
template <class... A>
struct IsVariant<std::variant<A...>> : std::true_type {};
// What a Binder binds as a mapping.
template <class T>
concept Mapping = Grouped<T> || Described<T> || IsVariant<T>::value;

// Collects the Fields of describe(): one call per member. A struct's fields are listed
// when they are read, so describe() may depend on its tags' values.
class Binder {
 public:
  explicit Binder(Fields& out) : out_(out) {}

  void add(FieldInfo info, FieldRef ref) { out_.push_back({info, std::move(ref)}); }

  void operator()(double& v, FieldInfo info) { add(info, NumberRef{&v}); }
  void operator()(std::optional<double>& v, FieldInfo info) { add(info, NumberRef{nullptr, &v}); }
  void operator()(std::int64_t& v, FieldInfo info) { add(info, IntegerRef{&v}); }
  void operator()(std::uint64_t& v, FieldInfo info) { add(info, NaturalRef{&v}); }
  void operator()(bool& v, FieldInfo info) { add(info, BooleanRef{&v}); }
  void operator()(std::string& v, FieldInfo info) { add(info, TextRef{&v}); }
  void operator()(std::filesystem::path& v, FieldInfo info) { add(info, FileRef{&v}); }
  void operator()(std::vector<std::string>& v, FieldInfo info) { add(info, NamesRef{&v}); }
  void operator()(std::vector<double>& v, FieldInfo info) { add(info, VectorRef{&v}); }
  void operator()(TimedTable& t, FieldInfo info, std::size_t width, std::string_view csv_header, Range values = kAny) {
    add(info, TableRef{&t, width, csv_header, values});
  }
  template <int N>
  void operator()(Eigen::Matrix<double, N, 1>& v, FieldInfo info) {
    add(info, NumbersRef{.data = v.data(), .count = static_cast<std::size_t>(N)});
  }
  template <std::size_t N>
  void operator()(std::array<double, N>& v, FieldInfo info) {
    add(info, NumbersRef{.data = v.data(), .count = N});
  }

  template <NamedEnum E>
  void operator()(E& e, FieldInfo info) {
    add(info, ChoiceRef{EnumNames<E>::names, [&e] { return std::optional(static_cast<std::size_t>(e)); },
                        [&e](std::optional<std::size_t> i) { e = static_cast<E>(*i); }});
  }
  template <NamedEnum E>
  void operator()(std::optional<E>& e, FieldInfo info) {
    add(info, ChoiceRef{EnumNames<E>::names,
                        [&e] { return e ? std::optional(static_cast<std::size_t>(*e)) : std::nullopt; },
                        [&e](std::optional<std::size_t> i) { e = i ? std::optional(static_cast<E>(*i)) : std::nullopt; },
                        false, true});
  }
  // An enum whose value chooses the mapping's other fields.
  template <NamedEnum E>
  void tag(E& e, FieldInfo info) {
    (*this)(e, info);
    std::get<ChoiceRef>(out_.back().ref).tag = true;
  }

  template <Mapping T>
  void operator()(T& t, FieldInfo info) {
    add(info, std::make_shared<GroupRef>(group_of(t)));
  }
  template <Mapping T>
  void operator()(std::optional<T>& t, FieldInfo info) {
    GroupRef g;
    g.fields = [&t] { return t ? group_of(*t).fields() : Fields{}; };
    g.defaults = [&t] { return t ? group_of(*t).defaults() : DefaultGroup{}; };
    g.present = [&t] { return t.has_value(); };
    g.set_present = [&t](bool on) { on ? (t ? void() : void(t.emplace())) : t.reset(); };
    g.reset = [&t] { t.emplace(); };
    add(info, std::make_shared<GroupRef>(std::move(g)));
  }
  template <Mapping T>
  void operator()(std::vector<T>& list, FieldInfo info) {
    list_of(list, info, [](T& t) { return group_of(t); });
  }
  // A list whose elements are bound by `element` (a vehicle of a list, with its name).
  template <class T, class Element>
  void list_of(std::vector<T>& list, FieldInfo info, Element element) {
    add(info, std::make_shared<ListRef>(ListRef{[&list] { return list.size(); },
                                                [&list](std::size_t n) {
                                                  list.clear();
                                                  list.resize(n);
                                                },
                                                [&list, element](std::size_t i) { return element(list[i]); }}));
  }

  // The tag and the alternative's fields in the mapping being described (an obstacle's
  // shape beside its name and pose).
  template <class... A>
  void inline_variant(std::variant<A...>& v) {
    using Names = VariantNames<std::variant<A...>>;
    ChoiceRef tag{Names::names, [&v] { return std::optional(v.index()); },
                  [&v](std::optional<std::size_t> i) {
                    if (*i != v.index()) emplace_alternative(v, *i);
                  },
                  true};
    add({Names::tag, "-", kAny, Names::doc, Presence::required}, std::move(tag));
    std::visit(
        [this](auto& alternative) {
          if constexpr (Described<std::decay_t<decltype(alternative)>>) describe(*this, alternative);
        },
        v);
  }

  // The mapping of a struct or a variant, with what makes a default one (for writers).
  template <Mapping T>
  static GroupRef group_of(T& t) {
    if constexpr (Grouped<T>) {
      return make_group(t);
    } else if constexpr (IsVariant<T>::value) {
      return variant_group(t);
    } else {
      GroupRef g;
      g.fields = [&t] { return fields_of(t); };
      g.defaults = [] {
        auto d = std::make_shared<T>();
        return DefaultGroup{d, group_of(*d)};
      };
      g.reset = [&t] { t = T{}; };
      return g;
    }
  }
  template <Described T>
  static Fields fields_of(T& t) {
    Fields f;
    Binder b(f);
    describe(b, t);
    return f;
  }

 private:
  // A mapping whose tag (VariantNames) names the alternative: the tag, then the
  // alternative's own fields; a plain number, with VariantNames::scalar, the constant.
  template <class... A>
  static GroupRef variant_group(std::variant<A...>& v) {
    using V = std::variant<A...>;
    GroupRef g;
    g.fields = [&v] {
      Fields f;
      Binder(f).inline_variant(v);
      return f;
    };
    g.defaults = [&v] {
      auto d = std::make_shared<V>();
      emplace_alternative(*d, v.index());
      return DefaultGroup{d, variant_group(*d)};
    };
    g.reset = [&v] { v = V{}; };
    if constexpr (requires { VariantNames<V>::scalar; }) {
      g.scalar_form = [&v] {
        if (v.index() != 0) v.template emplace<0>();
        return Field{{""}, NumberRef{&std::get<0>(v)}};
      };
      g.written_as_scalar = [&v] { return v.index() == 0; };
    }
    return g;
  }
  Fields& out_;
};

// The fields of a struct, as one mapping.
template <Mapping T>
GroupRef group_of(T& t) {
  return Binder::group_of(t);
}

// A number as every message prints it: six significant digits (0.1, 2.98e-06).
std::string number_text(double v);

// Throws ConfigError(at, "must be <range> (got <v>)") unless the range contains v.
void check_number(double v, const Range& range, const FieldPath& at);

// Every single-field range below `group`, checked in field order: throws ConfigError
// naming the first field out of range (its path below the group), e.g. "mass_kg must be
// > 0 (got -1)" or "inertia_kg_m2[2] must be > 0 (got 0)".
void check_fields(const GroupRef& group);

template <Mapping T>
void check_fields(const T& t) {
  // The view is read-only: check_fields never writes through it.
  check_fields(group_of(const_cast<T&>(t)));
}

// Where a path leads below `group`: the field, or where the path left the tree (the
// deepest mapping reached and the key it does not have), for "did you mean". With
// `make_present`, optional mappings on the way are made present (an override below one a
// file leaves out); else the path ends at them.
struct FieldLookup {
  std::optional<Field> field;
  FieldPath reached;                   // the deepest mapping the path reached
  std::string missing;                 // the key or element it does not have there
  std::vector<std::string_view> keys;  // the keys that mapping has
};
FieldLookup find_field(const GroupRef& group, const FieldPath& path, bool make_present = false);

// The number or numbers a field holds (a number, an integer, a list of numbers); none for
// any other field.
std::vector<double> numbers_of(const Field& field);

// A value set from code (a sweep's draw, Python): a number, an integer, true/false, a
// name, a list of numbers or of names.
using FieldValue =
    std::variant<double, std::int64_t, bool, std::string, std::vector<double>, std::vector<std::string>>;

// Sets the field to `value`, converting what converts exactly (an integer to a number, a
// whole number to an integer, a number to a list that broadcasts it). Ranges are not
// checked here: check_fields does that for every value, whoever set it. Throws
// std::invalid_argument("must be a number", ...) when the kinds do not match.
void set_field(const Field& field, const FieldValue& value);

// What a field holds, as a FieldValue (a mapping or a list of mappings: none).
std::optional<FieldValue> value_of(const Field& field);

}  // namespace quadsim
