#pragma once
// One parameter schema for every configurable component (plants, reward terms, learners):
// a table of {name, member pointer, unit, doc, range / choices} bound to the fields of the
// component's own plain config struct. The struct's in-class initialisers are the defaults,
// so adding an option is the member and one line of its schema, in one file. The same table
// drives strict reading (unknown names with did-you-mean, types, ranges), the resolved
// config written to config.yaml and checkpoints, `rlx list`, and validation without
// building the component.
//
// Values travel as text ("3e-4", "pi/2", "true", "relu", "[64, 64]") from the scenario
// loader, which is the only code that reads YAML.
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/config/names.hpp"
#include "core/config_error.hpp"

namespace rlx {

enum class OptionKind {
  number,      // a constant expression: "0.1", "pi/2", "1e-3"
  integer,     // a whole number; "1.5" is an error, never truncated
  boolean,     // true / false (also 1 / 0)
  text,        // free text the component interprets (e.g. SAC's "auto_0.1")
  choice,      // one of `choices`
  int_list,    // "[64, 64]": whole numbers, each in [lo, hi]
  expression,  // a formula over the env's variables, compiled by the component
};

// What a schema says about one option: enough to list, validate and resolve it.
struct OptionInfo {
  using Kind = OptionKind;
  std::string name;
  OptionKind kind = OptionKind::number;
  std::string default_value;  // as text; "" with required = true: must be given
  std::string doc;
  double lo = -std::numeric_limits<double>::infinity();  // number / integer / list items
  double hi = std::numeric_limits<double>::infinity();
  std::string unit;
  std::vector<std::string> choices;  // kind choice
  bool required = false;
};

// name -> value text, in the order written (or, resolved, in schema order).
using OptionValues = std::vector<std::pair<std::string, std::string>>;

// Parsing of one value text per kind; each throws std::invalid_argument with a message that
// says what was expected (the caller prefixes the key).
double parse_number_text(const std::string& text, const OptionInfo& info);
long parse_integer_text(const std::string& text, const OptionInfo& info);
bool parse_boolean_text(const std::string& text);
std::string parse_choice_text(const std::string& text, const OptionInfo& info);
std::vector<int> parse_int_list_text(const std::string& text, const OptionInfo& info);
// The trimmed items of a flow list "[a, b, c]" ("[]": none); throws std::invalid_argument for
// text that is no list or has an empty item, naming `example` as what was expected.
std::vector<std::string> list_items_text(const std::string& text, const std::string& example);
// Shortest text that parses back to the same double ("0.005", "1e+06").
std::string format_number(double v);
std::string format_int_list(const std::vector<int>& v);

// Checks written values against a schema's options without a typed struct: unknown names
// (with the nearest valid one), types, ranges and choices. Throws
// ConfigError(prefix + "." + name, ...). `owner` names the component in messages
// ("learner sac", "plant cartpole").
void check_option_values(const std::vector<OptionInfo>& options, const OptionValues& values,
                         const std::string& prefix, const std::string& owner);

// `values` followed by every option not written, at its default, in schema order: what the
// resolved config lists. Throws ConfigError for a required option that is missing.
OptionValues resolve_option_values(const std::vector<OptionInfo>& options,
                                   const OptionValues& values, const std::string& prefix,
                                   const std::string& owner);

// An OptionInfo with the fields a schema line gives (every member named, so -Wextra has
// nothing to say about the ones left at their defaults).
inline OptionInfo option_info(std::string name, OptionKind kind, std::string doc,
                              double lo = -std::numeric_limits<double>::infinity(),
                              double hi = std::numeric_limits<double>::infinity(),
                              std::string unit = "") {
  OptionInfo i;
  i.name = std::move(name);
  i.kind = kind;
  i.doc = std::move(doc);
  i.lo = lo;
  i.hi = hi;
  i.unit = std::move(unit);
  return i;
}

// `values` with every number, integer, boolean and list in one spelling ("3e-4" and "0.0003"
// both become "0.0003", "pi" becomes "3.141592653589793"); other kinds are trimmed. Values that
// do not parse, and names not in `options`, are left as written.
OptionValues canonical_option_values(const std::vector<OptionInfo>& options,
                                     const OptionValues& values);

// The table of one component's options bound to the members of its config struct T.
template <class T>
class Schema {
 public:
  explicit Schema(std::string owner) : owner_(std::move(owner)) {}

  Schema& number(std::string name, double T::*m, std::string unit, std::string doc,
                 double lo = -std::numeric_limits<double>::infinity(),
                 double hi = std::numeric_limits<double>::infinity()) {
    OptionInfo i =
        option_info(std::move(name), OptionKind::number, std::move(doc), lo, hi, std::move(unit));
    return add(
        i, [m](T& t, const std::string& s, const OptionInfo& o) { t.*m = parse_number_text(s, o); },
        [m](const T& t) { return format_number(t.*m); });
  }
  template <class I>
  requires std::is_integral_v<I> &&
      (!std::is_same_v<I, bool>)Schema& integer(std::string name, I T::*m, std::string doc,
                                                double lo, double hi, std::string unit = "") {
    OptionInfo i =
        option_info(std::move(name), OptionKind::integer, std::move(doc), lo, hi, std::move(unit));
    return add(
        i,
        [m](T& t, const std::string& s, const OptionInfo& o) {
          t.*m = static_cast<I>(parse_integer_text(s, o));
        },
        [m](const T& t) { return std::to_string(t.*m); });
  }
  Schema& boolean(std::string name, bool T::*m, std::string doc) {
    OptionInfo i = option_info(std::move(name), OptionKind::boolean, std::move(doc));
    return add(
        i, [m](T& t, const std::string& s, const OptionInfo&) { t.*m = parse_boolean_text(s); },
        [m](const T& t) { return std::string(t.*m ? "true" : "false"); });
  }
  Schema& text(std::string name, std::string T::*m, std::string doc) {
    OptionInfo i = option_info(std::move(name), OptionKind::text, std::move(doc));
    return add(
        i, [m](T& t, const std::string& s, const OptionInfo&) { t.*m = trim(s); },
        [m](const T& t) { return t.*m; });
  }
  // A formula over the env's variables; `required` when it has no sensible default.
  Schema& expression(std::string name, std::string T::*m, std::string doc, bool required = false) {
    OptionInfo i = option_info(std::move(name), OptionKind::expression, std::move(doc));
    i.required = required;
    return add(
        i, [m](T& t, const std::string& s, const OptionInfo&) { t.*m = trim(s); },
        [m](const T& t) { return t.*m; });
  }
  // One word of `choices`, stored as the word.
  Schema& choice(std::string name, std::string T::*m, std::vector<std::string> choices,
                 std::string doc) {
    OptionInfo i = option_info(std::move(name), OptionKind::choice, std::move(doc));
    i.choices = std::move(choices);
    return add(
        i, [m](T& t, const std::string& s, const OptionInfo& o) { t.*m = parse_choice_text(s, o); },
        [m](const T& t) { return t.*m; });
  }
  // One word of `words`, stored as the enum value it maps to.
  template <class E>
  requires std::is_enum_v<E> Schema& choice(std::string name, E T::*m,
                                            std::vector<std::pair<std::string, E>> words,
                                            std::string doc) {
    OptionInfo i = option_info(std::move(name), OptionKind::choice, std::move(doc));
    for (const auto& w : words) i.choices.push_back(w.first);
    return add(
        i,
        [m, words](T& t, const std::string& s, const OptionInfo& o) {
          const std::string w = parse_choice_text(s, o);
          for (const auto& [k, v] : words)
            if (k == w) t.*m = v;
        },
        [m, words](const T& t) {
          for (const auto& [k, v] : words)
            if (v == t.*m) return k;
          return std::string("?");
        });
  }
  Schema& int_list(std::string name, std::vector<int> T::*m, std::string doc, double lo,
                   double hi) {
    OptionInfo i = option_info(std::move(name), OptionKind::int_list, std::move(doc), lo, hi);
    return add(
        i,
        [m](T& t, const std::string& s, const OptionInfo& o) { t.*m = parse_int_list_text(s, o); },
        [m](const T& t) { return format_int_list(t.*m); });
  }
  // A nested config struct's schema, its options under the same names (e.g. the off-policy
  // learners' shared CommonConfig inside each learner's config).
  template <class S>
  Schema& include(const Schema<S>& inner, S T::*m) {
    for (const auto& f : inner.fields_) {  // Schema<S>::Field<S>
      if (find(f.info.name))
        throw std::logic_error(owner_ + ": option '" + f.info.name + "' twice (included)");
      fields_.push_back(Field<T>{
          f.info,
          [m, read = f.read](T& t, const std::string& s, const OptionInfo& o) { read(t.*m, s, o); },
          [m, write = f.write](const T& t) { return write(t.*m); }});
    }
    return *this;
  }

  // Overrides the default of an option inherited with include() (SB3's per-algorithm
  // defaults); defaults(), read() and describe() all start from it.
  Schema& default_for(const std::string& name, const std::string& text) {
    if (!find(name)) throw std::logic_error(owner_ + ": default_for unknown option '" + name + "'");
    overrides_.emplace_back(name, text);
    return *this;
  }

  // T{} with the default_for() overrides applied.
  T defaults() const {
    T t{};
    for (const auto& [name, text] : overrides_) field(name).read(t, text, field(name).info);
    return t;
  }

  // Reads `values` into defaults(); throws ConfigError(prefix + "." + name, ...) for an
  // unknown name (with the nearest valid one), a wrong type, a value out of range or a
  // missing required option.
  T read(const OptionValues& values, const std::string& prefix) const {
    T t = defaults();
    for (const auto& [name, text] : values) {
      const Field<T>* f = find(name);
      if (!f)
        throw ConfigError(prefix + "." + name,
                          unknown_name_message(owner_ + " option", name, names()));
      try {
        f->read(t, text, f->info);
      } catch (const std::invalid_argument& e) {
        throw ConfigError(prefix + "." + name, "'" + text + "': " + e.what());
      }
    }
    for (const Field<T>& f : fields_)
      if (f.info.required && !written(values, f.info.name))
        throw ConfigError(prefix + "." + f.info.name,
                          "missing required parameter '" + f.info.name + "' of " + owner_);
    return t;
  }

  // Every option with its value in `t`, in schema order: the resolved config.
  OptionValues write(const T& t) const {
    OptionValues out;
    for (const Field<T>& f : fields_) out.emplace_back(f.info.name, f.write(t));
    return out;
  }

  // The options with their defaults as text, for `rlx list`, docs and validation.
  std::vector<OptionInfo> describe() const {
    const T d = defaults();
    std::vector<OptionInfo> out;
    for (const Field<T>& f : fields_) {
      OptionInfo i = f.info;
      i.default_value = f.info.required ? "" : default_text(f, d);
      out.push_back(std::move(i));
    }
    return out;
  }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const Field<T>& f : fields_) out.push_back(f.info.name);
    return out;
  }
  const std::string& owner() const { return owner_; }

 private:
  template <class U>
  friend class Schema;
  template <class U>
  struct Field {
    OptionInfo info;
    std::function<void(U&, const std::string&, const OptionInfo&)> read;
    std::function<std::string(const U&)> write;
  };

  template <class R, class W>
  Schema& add(const OptionInfo& info, R read, W write) {
    if (find(info.name)) throw std::logic_error(owner_ + ": option '" + info.name + "' twice");
    fields_.push_back(Field<T>{info, read, write});
    return *this;
  }
  const Field<T>* find(const std::string& name) const {
    for (const Field<T>& f : fields_)
      if (f.info.name == name) return &f;
    return nullptr;
  }
  const Field<T>& field(const std::string& name) const { return *find(name); }
  // A default_for() text is listed as written ("3e-4", not "0.0003"), so resolved configs and
  // the checkpoints that embed them keep the text earlier versions wrote.
  std::string default_text(const Field<T>& f, const T& d) const {
    for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it)
      if (it->first == f.info.name) return trim(it->second);
    return f.write(d);
  }
  static bool written(const OptionValues& values, const std::string& name) {
    for (const auto& v : values)
      if (v.first == name) return true;
    return false;
  }

  std::string owner_;
  std::vector<Field<T>> fields_;
  OptionValues overrides_;
};

}  // namespace rlx
