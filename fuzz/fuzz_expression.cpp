// Fuzz target: the formula parser (core/expr) as scenarios use it. Each line of the input
// is one formula over the cart-pole's names; each is compiled and evaluated alone, then all
// together as one ExpressionList (observations), and scanned by identifiers_in. Expected
// error: ExpressionError (muParser's syntax and unknown-name errors).
#include <vector>

#include "core/expr/expression.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  rlx::fuzz::silence();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> lines = rlx::fuzz::lines_of(rlx::fuzz::as_text(data, size));
  rlx::VarTable vars;
  const char* const names[] = {"x", "v", "theta", "omega", "xd", "od", "t", "u", "prev_x"};
  double value = -1.25;
  for (const char* n : names) vars.add(n, value += 0.75);
  volatile double sink = 0;  // keeps the evaluations
  for (const auto& line : lines) {
    rlx::identifiers_in(line);
    try {
      const rlx::Expression e(line, vars);
      sink = sink + e.eval();
    } catch (const rlx::ExpressionError&) {
    }
  }
  try {
    const rlx::ExpressionList list(lines, vars);
    std::vector<double> out(static_cast<std::size_t>(list.size()));
    list.eval(out.data());
    for (double o : out) sink = sink + o;
  } catch (const rlx::ExpressionError&) {
  }
  return 0;
}
