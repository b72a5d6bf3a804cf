// GCC 12 false positive in its own AVX-512 intrinsics (GCC bug 105593) under -march=native.
#if defined(__GNUC__) && !defined(__clang__)  // clang has no such warning
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
// The small MLP's forward, forward+backward and a full training step (forward, MSE, backward,
// Adam) for the networks the learners use: 7-128-128-1 (cart-pole SAC critic) and 3-64-64-1
// (Pendulum), batch 1 (acting) and 256 (a replay minibatch), float and double.
// items_per_second counts samples, so 1 / items_per_second is the time per sample.
// Run: build/bench_nn [--benchmark_filter=Float/7]
#include <benchmark/benchmark.h>

#include "core/nn/loss.hpp"
#include "core/nn/mlp.hpp"
#include "core/nn/optim.hpp"
#include "core/random/rng.hpp"

namespace {

using rlx::nn::Activation;

template <typename Scalar>
struct Fixture {
  using M = rlx::nn::Matrix<Scalar>;
  Fixture(int in, int hidden, int batch, Activation act)
      : net({in, hidden, hidden, 1}, act), x(in, batch), target(1, batch), dout(1, batch) {
    rlx::Rng rng(0);
    net.init(rlx::nn::Init::kDefault, rng);
    for (Eigen::Index k = 0; k < x.size(); ++k) x(k) = static_cast<Scalar>(rng.uniform(-1, 1));
    for (Eigen::Index k = 0; k < target.size(); ++k)
      target(k) = static_cast<Scalar>(rng.uniform(-1, 1));
    dout.setConstant(Scalar(1) / static_cast<Scalar>(batch));
  }
  rlx::nn::Mlp<Scalar> net;
  M x, target, dout, dloss;
  typename rlx::nn::Mlp<Scalar>::Workspace ws;
  typename rlx::nn::Mlp<Scalar>::Tape tape;
};

Activation act_of(std::int64_t code) { return code == 0 ? Activation::kRelu : Activation::kTanh; }

// Args: in, hidden width, batch, activation (0 relu, 1 tanh).
template <typename Scalar>
void Forward(benchmark::State& state) {
  Fixture<Scalar> f(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                    static_cast<int>(state.range(2)), act_of(state.range(3)));
  for (auto _ : state) {
    const auto& y = f.net.forward(f.x, f.ws);
    benchmark::DoNotOptimize(y.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(2));
}

template <typename Scalar>
void ForwardBackward(benchmark::State& state) {
  Fixture<Scalar> f(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                    static_cast<int>(state.range(2)), act_of(state.range(3)));
  for (auto _ : state) {
    f.net.forward_train(f.x, f.tape);
    const auto& dx = f.net.backward(f.tape, f.dout);
    benchmark::DoNotOptimize(dx.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(2));
}

// What one critic update costs: zero_grad, forward, MSE, backward, Adam step.
template <typename Scalar>
void TrainStep(benchmark::State& state) {
  Fixture<Scalar> f(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                    static_cast<int>(state.range(2)), act_of(state.range(3)));
  rlx::nn::Adam<Scalar> adam(f.net.num_params(), {.lr = 1e-6});
  for (auto _ : state) {
    f.net.zero_grad();
    const Scalar loss = rlx::nn::mse_loss(f.net.forward_train(f.x, f.tape), f.target, f.dloss);
    f.net.backward(f.tape, f.dloss);
    adam.step(f.net.params(), f.net.grad());
    benchmark::DoNotOptimize(loss);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(2));
}

void shapes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"in", "h", "batch", "tanh"});
  for (const std::int64_t batch : {1, 256}) {
    b->Args({7, 128, batch, 0});
    b->Args({3, 64, batch, 0});
  }
  // tanh: vectorised in float, scalar std::tanh in double (Eigen 3.4).
  b->Args({7, 128, 1, 1});
  b->Args({7, 128, 256, 1});
}

}  // namespace

BENCHMARK_TEMPLATE(Forward, float)->Apply(shapes);
BENCHMARK_TEMPLATE(Forward, double)->Apply(shapes);
BENCHMARK_TEMPLATE(ForwardBackward, float)->Apply(shapes);
BENCHMARK_TEMPLATE(ForwardBackward, double)->Apply(shapes);
BENCHMARK_TEMPLATE(TrainStep, float)->Apply(shapes);
BENCHMARK_TEMPLATE(TrainStep, double)->Apply(shapes);

BENCHMARK_MAIN();
