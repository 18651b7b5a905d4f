#include "popsim/agents/detail/exact_engine_view.hpp"

#include "popsim/agents/detail/exact_engine.hpp"

namespace popsim {
namespace {

template <class Simulator>
class ViewOf final : public ExactEngineView {
 public:
  explicit ViewOf(Simulator& sim) : sim_(sim) {}
  AgentEvent advance(Time limit) override { return sim_.advance(limit); }
  void set_lambda(double lambda) override { sim_.set_lambda(lambda); }
  void set_rates(const RateControl& rates) override { sim_.set_rates(rates); }
  void resync() override { sim_.resync(); }
  Time time() const override { return sim_.time(); }
  Count population() const override { return sim_.population(); }
  Eigen::Ref<const CountVector> counts() const override { return sim_.counts(); }
  Count in_transit() const override { return sim_.in_transit(); }
  void in_transit_to(CountVector& out) const override { sim_.in_transit_to(out); }
  std::uint64_t switches() const override { return sim_.switches(); }
  std::uint64_t arrivals() const override { return sim_.arrivals(); }
  Index last_from() const override { return sim_.last_from(); }
  Index last_to() const override { return sim_.last_to(); }
  std::uint64_t transit_bytes() const override { return sim_.transit_bytes(); }
  bool conserved() const override { return sim_.conserved(); }

 private:
  Simulator& sim_;
};

}  // namespace

void visit_exact_engine(const Problem& problem, const CountVector& initial,
                        const std::vector<double>& lambda, Engine& rng,
                        const std::function<void(ExactEngineView&)>& f) {
  with_exact_engine(problem, initial, lambda, rng, [&](auto& sim) {
    ViewOf<std::decay_t<decltype(sim)>> view(sim);
    f(view);
    return 0;
  });
}

}  // namespace popsim
