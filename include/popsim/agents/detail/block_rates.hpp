// The rate kernels of several populations on one flat state, for the exact engine: population
// q's kernel (model/protocols/*.hpp) on its block of strategies, with its rate lambda_q and its
// kernel's scale folded into the weights. The engine then sees one kernel of scale 1 and runs
// at lambda = 1; a switching agent is drawn over all populations at once, in proportion to
// lambda_q c_i r_i, and its destination within its own block.
#pragma once

#include <variant>
#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/population.hpp"
#include "popsim/model/protocol.hpp"

namespace popsim {

template <class Variant>
struct KernelsOf;
template <class... Protocols>
struct KernelsOf<std::variant<Protocols...>> {
  using type = std::variant<typename Protocols::Kernel...>;
};

// Any protocol's kernel, chosen at run time: the kernel of BlockRates when the populations'
// protocols differ in kind.
class AnyKernel {
 public:
  static constexpr bool kUsesShares = true;  // whichever kernel it holds gets current shares
  using Variant = KernelsOf<ProtocolModel>::type;

  AnyKernel(const Protocol& protocol, Index n)
      : kernel_(std::visit(
            [n](const auto& m) -> Variant {
              return typename std::decay_t<decltype(m)>::Kernel(m, n);
            },
            protocol.model())) {}

  double scale() const {
    return std::visit([](const auto& k) { return k.scale(); }, kernel_);
  }
  template <class X, class P>
  void compute(Index n, const X& x, const P& p, double* w) {
    std::visit([&](auto& k) { k.compute(n, x, p, w); }, kernel_);
  }
  template <class X, class P>
  Index destination(Index n, Index i, double u, const X& x, const P& p) const {
    return std::visit([&](const auto& k) { return k.destination(n, i, u, x, p); }, kernel_);
  }

 private:
  Variant kernel_;
};

// Kernel: one protocol kind for every population (the common case: classes with one protocol
// and their own rates), known at compile time, so no dispatch per event; with BlockSize > 0
// every block has BlockSize strategies and the loops unroll. AnyKernel for mixed kinds
// (BlockRates).
template <class Kernel, int BlockSize = -1>
class UniformBlockRates {
 public:
  static constexpr bool kUsesShares = Kernel::kUsesShares;

  UniformBlockRates(const Layout& layout, std::vector<Kernel> kernels, std::vector<double> lambda)
      : layout_(layout),
        kernels_(std::move(kernels)),
        lambda_(std::move(lambda)),
        factor_(lambda_.size(), 0.0) {}

  double scale() const { return 1.0; }
  void set_lambda(int population, double lambda) {
    lambda_[static_cast<std::size_t>(population)] = lambda;
  }

  template <class X, class P>
  void compute(Index /*n*/, const X& x, const P& p, double* w) {
    for (int q = 0; q < layout_.populations(); ++q) {
      const auto k = static_cast<std::size_t>(q);
      const Index offset = layout_.block(q).offset, size = block_size(q);
      kernels_[k].compute(size, segment(x, offset, size), segment(p, offset, size), w + offset);
      factor_[k] = lambda_[k] * kernels_[k].scale();
      for (Index i = 0; i < size; ++i) w[offset + i] *= factor_[k];
    }
  }

  template <class X, class P>
  Index destination(Index /*n*/, Index i, double u, const X& x, const P& p) const {
    const int q = layout_.population_of(i);
    const auto k = static_cast<std::size_t>(q);
    const Index offset = layout_.block(q).offset, size = block_size(q);
    return offset + kernels_[k].destination(size, i - offset, u / factor_[k],
                                            segment(x, offset, size), segment(p, offset, size));
  }

 private:
  Index block_size(int q) const {
    if constexpr (BlockSize > 0)
      return BlockSize;
    else
      return layout_.block(q).size;
  }
  template <class V>
  static auto segment(const V& v, Index offset, Index size) {
    if constexpr (BlockSize > 0)
      return v.template segment<BlockSize>(offset);
    else
      return v.segment(offset, size);
  }

  Layout layout_;
  std::vector<Kernel> kernels_;
  std::vector<double> lambda_;
  std::vector<double> factor_;
};

using BlockRates = UniformBlockRates<AnyKernel>;

}  // namespace popsim
