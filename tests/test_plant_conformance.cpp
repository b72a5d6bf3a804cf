// The contract every plant of the registry keeps, checked by looping over plant_registry(): a
// new plant is covered by adding it to the registry, without a new test. Default build,
// finite dynamics over its documented state and input ranges, and parameters that go through
// the one schema (round trip, ranges, unknown names, whole numbers).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/config_error.hpp"
#include "core/random/rng.hpp"
#include "plants/registry.hpp"

namespace {

using rlx::ConfigError;
using rlx::OptionInfo;
using rlx::OptionKind;
using rlx::OptionValues;
using rlx::Plant;
using rlx::PlantEntry;
using rlx::Quantity;

// A sampling box for a channel: its finite bounds, else a modest box around them.
std::pair<double, double> box(const Quantity& q) {
  const bool lo = std::isfinite(q.lo), hi = std::isfinite(q.hi);
  if (lo && hi) return {q.lo, q.hi};
  if (lo) return {q.lo, q.lo + 2.0};
  if (hi) return {q.hi - 2.0, q.hi};
  return {-1.0, 1.0};
}

std::vector<double> sample(rlx::Rng& rng, const std::vector<Quantity>& qs) {
  std::vector<double> out;
  for (const Quantity& q : qs) {
    const auto [lo, hi] = box(q);
    out.push_back(rng.uniform(lo, hi));
  }
  return out;
}

// dx/dt for continuous plants, the next state for discrete ones.
std::vector<double> evaluate(const Plant& p, const std::vector<double>& x,
                             const std::vector<double>& u) {
  std::vector<double> out(x.size());
  if (p.info().discrete) {
    p.discrete_step(x.data(), u.data(), p.info().default_dt, out.data());
  } else {
    p.rhs(0.0, x.data(), u.data(), out.data());
  }
  return out;
}

// The key of the ConfigError that building with `values` throws, or "" when it builds.
std::string rejected_key(const PlantEntry& e, const OptionValues& values) {
  try {
    e.make(values);
  } catch (const ConfigError& err) {
    return err.key();
  }
  return "";
}

std::string text_of(const OptionValues& values, const std::string& name) {
  for (const auto& [n, v] : values)
    if (n == name) return v;
  return "";
}

// A valid value other than the default: a small step towards the upper bound (or up).
std::string other_value(const OptionInfo& o) {
  if (o.kind == OptionKind::boolean) return o.default_value == "true" ? "false" : "true";
  const double d = std::stod(o.default_value);
  if (o.kind == OptionKind::integer)
    return std::to_string(static_cast<long>(d < o.hi ? d + 1 : d - 1));
  const double v = std::isfinite(o.hi) ? d + (o.hi - d) * 1e-3 : d * 1.001 + 1e-3;
  return rlx::format_number(v);
}

}  // namespace

TEST_CASE("plant conformance: the registry is sorted by name", "[unit][plants]") {
  std::vector<std::string> names;
  for (const PlantEntry& e : rlx::plant_registry()) names.push_back(e.info().name);
  REQUIRE(!names.empty());
  CHECK(std::adjacent_find(names.begin(), names.end(), std::greater_equal<>()) == names.end());
}

TEST_CASE("plant conformance: default build and finite dynamics", "[unit][plants]") {
  for (const PlantEntry& e : rlx::plant_registry()) {
    const rlx::PlantInfo& info = e.info();
    INFO("plant " << info.name);
    const std::unique_ptr<Plant> p = e.make({});
    REQUIRE(p);
    CHECK(p->info().name == info.name);
    REQUIRE(p->n_states() == static_cast<int>(info.states.size()));
    REQUIRE(p->n_inputs() == static_cast<int>(info.inputs.size()));
    rlx::Rng rng(20240611);
    for (int k = 0; k < 200; ++k) {
      std::vector<double> x = sample(rng, p->info().states);
      p->complete_state(x.data());
      const std::vector<double> u = sample(rng, p->info().inputs);
      const std::vector<double> f = evaluate(*p, x, u);
      for (std::size_t i = 0; i < f.size(); ++i) {
        INFO("sample " << k << " component " << i);
        CHECK(std::isfinite(f[i]));
      }
    }
  }
}

TEST_CASE("plant conformance: parameters round-trip through the schema", "[unit][plants]") {
  for (const PlantEntry& e : rlx::plant_registry()) {
    const rlx::PlantInfo& info = e.info();
    INFO("plant " << info.name);
    const auto p = e.make({});
    const OptionValues written = p->param_values();
    // Every parameter, in schema order, at its documented default.
    REQUIRE(written.size() == info.params.size());
    for (std::size_t i = 0; i < written.size(); ++i) {
      CHECK(written[i].first == info.params[i].name);
      CHECK(written[i].second == info.params[i].default_value);
    }
    // write -> read -> write is a fixed point and builds the same dynamics.
    const auto q = e.make(written);
    CHECK(q->param_values() == written);
    rlx::Rng rng(7);
    std::vector<double> x = sample(rng, p->info().states);
    p->complete_state(x.data());
    const std::vector<double> u = sample(rng, p->info().inputs);
    CHECK(evaluate(*p, x, u) == evaluate(*q, x, u));
    // Each parameter set to another valid value is carried and round-trips.
    for (const OptionInfo& o : info.params) {
      const std::string v = other_value(o);
      INFO("parameter " << o.name << " = " << v);
      const auto a = e.make({{o.name, v}});
      CHECK(text_of(a->param_values(), o.name) == v);
      CHECK(e.make(a->param_values())->param_values() == a->param_values());
    }
  }
}

TEST_CASE("plant conformance: bad parameter values are ConfigErrors naming the parameter",
          "[unit][plants]") {
  for (const PlantEntry& e : rlx::plant_registry()) {
    const rlx::PlantInfo& info = e.info();
    INFO("plant " << info.name);
    CHECK(rejected_key(e, {{"no_such_parameter", "1"}}) == "plant.params.no_such_parameter");
    for (const OptionInfo& o : info.params) {
      INFO("parameter " << o.name);
      const std::string key = "plant.params." + o.name;
      CHECK(!o.doc.empty());
      CHECK(!o.default_value.empty());
      // A near miss is answered with the parameter's name.
      try {
        e.make({{o.name + "_", o.default_value}});
        FAIL("accepted " << o.name << "_");
      } catch (const ConfigError& err) {
        CHECK(err.key() == key + "_");
        CHECK_THAT(err.what(), Catch::Contains("did you mean '" + o.name + "'"));
      }
      CHECK(rejected_key(e, {{o.name, "not_a_value"}}) == key);
      if (o.kind == OptionKind::boolean) {
        CHECK(rejected_key(e, {{o.name, "2"}}) == key);
        continue;
      }
      REQUIRE((o.kind == OptionKind::number || o.kind == OptionKind::integer));
      // A documented, finite admissible range with a unit; values outside it are refused.
      CHECK(!o.unit.empty());
      REQUIRE(std::isfinite(o.lo));
      REQUIRE(std::isfinite(o.hi));
      CHECK(rejected_key(e, {{o.name, rlx::format_number(o.lo - (std::abs(o.lo) + 1))}}) == key);
      CHECK(rejected_key(e, {{o.name, rlx::format_number(o.hi + (std::abs(o.hi) + 1))}}) == key);
      if (o.kind == OptionKind::integer) CHECK(rejected_key(e, {{o.name, "1.5"}}) == key);
    }
  }
}
