#include "popsim/model/block_protocols.hpp"

namespace popsim {

BlockProtocols::BlockProtocols(Layout layout, std::vector<Protocol> protocols)
    : layout_(std::move(layout)), protocols_(std::move(protocols)) {}

void BlockProtocols::switch_probabilities(const Vector& x, const Vector& p, Matrix& out) const {
  const Index n = layout_.strategies();
  out.setZero(n, n);
  for (int q = 0; q < layout_.populations(); ++q) {
    const Block& b = layout_.block(q);
    x_ = x.segment(b.offset, b.size);
    p_ = p.segment(b.offset, b.size);
    protocol(q).switch_probabilities(x_, p_, block_);
    out.block(b.offset, b.offset, b.size, b.size) = block_;
  }
}

std::vector<SwitchingFunction> BlockProtocols::switching_functions() const {
  std::vector<SwitchingFunction> out;
  for (int q = 0; q < layout_.populations(); ++q) {
    const Block& b = layout_.block(q);
    for (SwitchingFunction f : std::visit(
             [&](const auto& m) { return m.switching_functions(b.size); }, protocol(q).model())) {
      out.push_back({f.up + b.offset, f.down >= 0 ? f.down + b.offset : -1, q});
    }
  }
  return out;
}

}  // namespace popsim
