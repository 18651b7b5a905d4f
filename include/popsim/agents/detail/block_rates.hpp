// The rate kernels of several populations on one flat state, for the exact engine: population
// q's kernel (model/protocols/*.hpp) on its block of strategies, with its rate lambda_q and its
// kernel's scale folded into the weights. The engine then sees one kernel of scale 1 and runs
// at lambda = 1; a switching agent is drawn over all populations at once, in proportion to
// lambda_q c_i r_i, and its destination within its own block.
#pragma once

#include <variant>
#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/block_protocols.hpp"
#include "popsim/model/protocol.hpp"

namespace popsim {

template <class Variant>
struct KernelsOf;
template <class... Protocols>
struct KernelsOf<std::variant<Protocols...>> {
  using type = std::variant<typename Protocols::Kernel...>;
};

class BlockRates {
 public:
  static constexpr bool kUsesShares = true;
  using AnyKernel = KernelsOf<ProtocolModel>::type;

  BlockRates(const BlockProtocols& protocols, std::vector<double> lambda)
      : layout_(protocols.layout()), lambda_(std::move(lambda)), factor_(lambda_.size(), 0.0) {
    for (int q = 0; q < layout_.populations(); ++q) {
      const Index n = layout_.block(q).size;
      kernels_.push_back(std::visit(
          [n](const auto& m) -> AnyKernel {
            return typename std::decay_t<decltype(m)>::Kernel(m, n);
          },
          protocols.protocol(q).model()));
    }
  }

  double scale() const { return 1.0; }
  void set_lambda(int population, double lambda) {
    lambda_[static_cast<std::size_t>(population)] = lambda;
  }

  template <class X, class P>
  void compute(Index /*n*/, const X& x, const P& p, double* w) {
    for (int q = 0; q < layout_.populations(); ++q) {
      const Block& b = layout_.block(q);
      double* block_w = w + b.offset;
      const double scale = std::visit(
          [&](auto& kernel) {
            kernel.compute(b.size, x.segment(b.offset, b.size), p.segment(b.offset, b.size),
                           block_w);
            return kernel.scale();
          },
          kernels_[static_cast<std::size_t>(q)]);
      const double factor = lambda_[static_cast<std::size_t>(q)] * scale;
      factor_[static_cast<std::size_t>(q)] = factor;
      for (Index k = 0; k < b.size; ++k) block_w[k] *= factor;
    }
  }

  // u in [0, w_i) of the last compute(): the destination within i's population.
  template <class X, class P>
  Index destination(Index /*n*/, Index i, double u, const X& x, const P& p) const {
    const int q = layout_.population_of(i);
    const Block& b = layout_.block(q);
    const double raw = u / factor_[static_cast<std::size_t>(q)];
    return b.offset + std::visit(
                          [&](const auto& kernel) {
                            return kernel.destination(b.size, i - b.offset, raw,
                                                      x.segment(b.offset, b.size),
                                                      p.segment(b.offset, b.size));
                          },
                          kernels_[static_cast<std::size_t>(q)]);
  }

 private:
  Layout layout_;
  std::vector<AnyKernel> kernels_;
  std::vector<double> lambda_;
  std::vector<double> factor_;  // lambda_q times kernel q's scale, of the last compute()
};

}  // namespace popsim
