#include "quadsim/fields/fields.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace quadsim {

namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

void check_table(const TableRef& t, const FieldPath& at) {
  const std::vector<std::vector<double>>& rows = t.value->rows;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (!std::isfinite(rows[i][0])) throw ConfigError(at[i], "has a time that is not finite");
    if (i > 0 && !(rows[i][0] > rows[i - 1][0])) throw ConfigError(at[i], "must come after the row before: times increase");
    for (std::size_t k = 1; k < rows[i].size(); ++k) check_number(rows[i][k], t.values, at[i][k]);
  }
}

void check_group(const GroupRef& g, const FieldPath& at);

void check_field(const Field& f, const FieldPath& at) {
  std::visit(Overloaded{[&](const NumberRef& n) {
                          if (n.value) check_number(*n.value, f.info.range, at);
                          if (n.optional && *n.optional) check_number(**n.optional, f.info.range, at);
                        },
                        [&](const IntegerRef& n) { check_number(static_cast<double>(*n.value), f.info.range, at); },
                        [&](const NumbersRef& n) {
                          if (n.derived && *n.derived) return;
                          for (std::size_t i = 0; i < n.count; ++i) check_number(n.data[i], f.info.range, at[i]);
                        },
                        [&](const VectorRef& n) {
                          for (std::size_t i = 0; i < n.value->size(); ++i) check_number((*n.value)[i], f.info.range, at[i]);
                        },
                        [&](const TableRef& t) { check_table(t, at); },
                        [&](const std::shared_ptr<GroupRef>& g) { check_group(*g, at); },
                        [&](const std::shared_ptr<ListRef>& l) {
                          for (std::size_t i = 0; i < l->size(); ++i) check_group(l->element(i), at[i]);
                        },
                        [](const auto&) {}},
             f.ref);
}

void check_group(const GroupRef& g, const FieldPath& at) {
  if (g.present && !g.present()) return;
  for (const Field& f : g.fields()) check_field(f, at / f.info.key);
}

[[noreturn]] void mismatch(const char* expected) { throw std::invalid_argument(std::string("must be ") + expected); }

double as_number(const FieldValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  mismatch("a number");
}

std::int64_t as_integer(const FieldValue& v) {
  if (const auto* i = std::get_if<std::int64_t>(&v)) return *i;
  const double d = as_number(v);
  if (d != std::floor(d) || std::abs(d) > 9007199254740992.0) mismatch("an integer");
  return static_cast<std::int64_t>(d);
}

void set_numbers(const NumbersRef& n, const FieldValue& v) {
  if (n.derived && std::holds_alternative<std::string>(v) && std::get<std::string>(v) == n.derived_word) {
    *n.derived = true;
    return;
  }
  std::vector<double> list;
  if (const auto* l = std::get_if<std::vector<double>>(&v)) {
    list = *l;
  } else if (std::holds_alternative<double>(v) || std::holds_alternative<std::int64_t>(v)) {
    if (!n.broadcast && n.count != 1) mismatch(("a list of " + std::to_string(n.count) + " numbers").c_str());
    list.assign(n.count, as_number(v));
  }
  if (list.size() != n.count) mismatch(("a list of " + std::to_string(n.count) + " numbers").c_str());
  std::copy(list.begin(), list.end(), n.data);
  if (n.derived) *n.derived = false;
}

void set_choice(const ChoiceRef& c, const FieldValue& v) {
  const auto* name = std::get_if<std::string>(&v);
  if (!name) mismatch("a name");
  for (std::size_t i = 0; i < c.names.size(); ++i) {
    if (!c.names[i].empty() && c.names[i] == *name) return c.set(i);
  }
  std::string names;
  for (std::string_view n : c.names) {
    if (!n.empty()) names.append(names.empty() ? "'" : ", '").append(n).append(1, '\'');
  }
  throw std::invalid_argument("must be one of " + names + ", got '" + *name + "'");
}

}  // namespace

std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

void check_number(double v, const Range& range, const FieldPath& at) {
  if (!range.contains(v)) throw ConfigError(at, "must be " + range.describe() + " (got " + number_text(v) + ")");
}

bool Range::contains(double v) const {
  if (std::isnan(v) || (finite && !std::isfinite(v))) return false;
  return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
}

std::string Range::describe() const {
  const std::string low = (lo_open ? "> " : ">= ") + number_text(lo);
  const std::string high = (hi_open ? "< " : "<= ") + number_text(hi);
  if (hi == kInf) return lo == -kInf ? (finite ? "finite" : "any number") : low;
  if (lo == -kInf) return high;
  return std::string("in ") + (lo_open ? "(" : "[") + number_text(lo) + ", " + number_text(hi) + (hi_open ? ")" : "]");
}

void check_fields(const GroupRef& group) { check_group(group, FieldPath()); }

FieldLookup find_field(const GroupRef& group, const FieldPath& path, bool make_present) {
  FieldLookup out;
  const std::vector<FieldPath::Part> parts = path.parts();
  std::optional<GroupRef> g = group;
  std::optional<Field> current;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const FieldPath::Part& part = parts[i];
    if (part.is_index()) {
      // An element of a list of mappings, or one number of a list of numbers.
      const auto* list = current ? std::get_if<std::shared_ptr<ListRef>>(&current->ref) : nullptr;
      const auto* numbers = current ? std::get_if<NumbersRef>(&current->ref) : nullptr;
      if (list && part.index < (*list)->size()) {
        g = (*list)->element(part.index);
        current = Field{current->info, std::make_shared<GroupRef>(*g)};
      } else if (numbers && part.index < numbers->count && i + 1 == parts.size() && !numbers->derived) {
        current = Field{current->info, NumbersRef{.data = numbers->data + part.index, .count = 1}};
      } else {
        out.missing = std::string(1, '[').append(std::to_string(part.index)).append(1, ']');
        return out;
      }
      out.reached = out.reached[part.index];
      continue;
    }
    if (g && g->present && !g->present() && make_present) g->set_present(true);
    if (!g || (g->present && !g->present())) {
      out.missing = part.key;
      return out;
    }
    const Fields fields = g->fields();
    const auto it = std::find_if(fields.begin(), fields.end(), [&](const Field& f) { return f.info.key == part.key; });
    if (it == fields.end()) {
      for (const Field& f : fields) out.keys.push_back(f.info.key);
      out.missing = part.key;
      return out;
    }
    current = *it;
    out.reached = out.reached / part.key;
    const auto* sub = std::get_if<std::shared_ptr<GroupRef>>(&current->ref);
    g = sub ? std::optional<GroupRef>(**sub) : std::nullopt;
  }
  out.field = current;
  return out;
}

std::vector<double> numbers_of(const Field& field) {
  return std::visit(Overloaded{[](const NumberRef& n) {
                                 if (n.value) return std::vector<double>{*n.value};
                                 return *n.optional ? std::vector<double>{**n.optional} : std::vector<double>{};
                               },
                               [](const IntegerRef& n) { return std::vector<double>{static_cast<double>(*n.value)}; },
                               [](const NumbersRef& n) {
                                 if (n.derived && *n.derived) return std::vector<double>{};
                                 return std::vector<double>(n.data, n.data + n.count);
                               },
                               [](const VectorRef& n) { return *n.value; },
                               [](const auto&) { return std::vector<double>{}; }},
                    field.ref);
}

void set_field(const Field& field, const FieldValue& v) {
  std::visit(Overloaded{[&](const NumberRef& n) {
                          const double x = as_number(v);
                          n.value ? void(*n.value = x) : void(*n.optional = x);
                        },
                        [&](const IntegerRef& n) { *n.value = as_integer(v); },
                        [&](const NaturalRef& n) {
                          const std::int64_t i = as_integer(v);
                          if (i < 0) mismatch("an integer >= 0");
                          *n.value = static_cast<std::uint64_t>(i);
                        },
                        [&](const BooleanRef& b) {
                          if (!std::holds_alternative<bool>(v)) mismatch("true or false");
                          *b.value = std::get<bool>(v);
                        },
                        [&](const TextRef& t) {
                          if (!std::holds_alternative<std::string>(v)) mismatch("a string");
                          *t.value = std::get<std::string>(v);
                        },
                        [&](const FileRef& f) {
                          if (!std::holds_alternative<std::string>(v)) mismatch("a file name");
                          *f.value = std::get<std::string>(v);
                        },
                        [&](const NamesRef& n) {
                          if (!std::holds_alternative<std::vector<std::string>>(v)) mismatch("a list of names");
                          *n.value = std::get<std::vector<std::string>>(v);
                        },
                        [&](const VectorRef& n) {
                          if (!std::holds_alternative<std::vector<double>>(v)) mismatch("a list of numbers");
                          *n.value = std::get<std::vector<double>>(v);
                        },
                        [&](const NumbersRef& n) { set_numbers(n, v); }, [&](const ChoiceRef& c) { set_choice(c, v); },
                        [](const TableRef&) { mismatch("a table: set it from a file or as YAML"); },
                        [](const std::shared_ptr<GroupRef>&) { mismatch("a value, not a mapping: set its keys"); },
                        [](const std::shared_ptr<ListRef>&) { mismatch("a value, not a list: set its elements"); }},
             field.ref);
}

std::optional<FieldValue> value_of(const Field& field) {
  using Out = std::optional<FieldValue>;
  return std::visit(Overloaded{[](const NumberRef& n) -> Out {
                                 if (n.value) return *n.value;
                                 return *n.optional ? Out(**n.optional) : std::nullopt;
                               },
                               [](const IntegerRef& n) -> Out { return *n.value; },
                               [](const NaturalRef& n) -> Out { return static_cast<std::int64_t>(*n.value); },
                               [](const BooleanRef& b) -> Out { return *b.value; },
                               [](const TextRef& t) -> Out { return *t.value; },
                               [](const FileRef& f) -> Out { return f.value->string(); },
                               [](const NamesRef& n) -> Out { return *n.value; },
                               [](const VectorRef& n) -> Out { return *n.value; },
                               [](const NumbersRef& n) -> Out {
                                 if (n.derived && *n.derived) return std::string(n.derived_word);
                                 return std::vector<double>(n.data, n.data + n.count);
                               },
                               [](const ChoiceRef& c) -> Out {
                                 const std::optional<std::size_t> i = c.get();
                                 return i ? Out(std::string(c.names[*i])) : std::nullopt;
                               },
                               [](const auto&) -> Out { return std::nullopt; }},
                    field.ref);
}

std::vector<double> values_at(const TimedTable& table, double t_s) {
  const auto& rows = table.rows;
  if (rows.empty()) return {};
  const auto after = std::upper_bound(rows.begin(), rows.end(), t_s,
                                      [](double t, const std::vector<double>& row) { return t < row.front(); });
  const auto values = [](const std::vector<double>& row) { return std::vector<double>(row.begin() + 1, row.end()); };
  if (after == rows.begin()) return values(rows.front());
  if (after == rows.end()) return values(rows.back());
  const std::vector<double>& a = *(after - 1);
  const double s = (t_s - a.front()) / (after->front() - a.front());
  std::vector<double> out(a.size() - 1);
  for (std::size_t i = 1; i < a.size(); ++i) out[i - 1] = a[i] + s * ((*after)[i] - a[i]);
  return out;
}

}  // namespace quadsim
