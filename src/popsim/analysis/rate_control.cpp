#include "popsim/analysis/rate_control.hpp"

#include "popsim/analysis/rate_policy.hpp"

namespace popsim {

RateControl::RateControl(const Problem& problem)
    : layout_(problem.layout()), coupling_(problem.coupling) {
  for (const Population& population : problem.populations) {
    masses_.push_back(population.mass);
    kappa_.push_back(population.kappa);
  }
  if (problem.shared_rate) {
    shared_.emplace(make_shared_rate_policy(problem));
    return;
  }
  for (int q = 0; q < problem.population_count(); ++q) own_.push_back(make_rate_policy(problem, q));
}

RateControl::RateControl(const Problem& problem, std::vector<RatePolicy> own)
    : layout_(problem.layout()), coupling_(problem.coupling), own_(std::move(own)) {
  for (const Population& population : problem.populations) {
    masses_.push_back(population.mass);
    kappa_.push_back(population.kappa);
  }
}

double RateControl::lambda(int population) const {
  if (shared_) return kappa_[static_cast<std::size_t>(population)] * shared_->lambda();
  return own_[static_cast<std::size_t>(population)].lambda();
}

bool RateControl::observe(Time t, const Vector& x, const Vector& p, const double* transit,
                          const TransitView* view) {
  if (!shared_ && own_.size() == 1)
    return own_.front().observe(Observation{t, x, p, transit[0], nullptr, view});
  if (shared_) {
    double in_transit = 0.0;
    for (int q = 0; q < populations(); ++q) in_transit += transit[q];
    if (coupling_ == Coupling::kBlocks) return shared_->observe({t, x, p, in_transit, &layout_});
    const Index n = layout_.block(0).size;  // every population has the game's n strategies
    x_.setZero(n);
    for (int q = 0; q < populations(); ++q) x_ += x.segment(layout_.block(q).offset, n);
    p_ = p.segment(0, n);  // the same payoffs for every population: F of the aggregate
    return shared_->observe({t, x_, p_, in_transit});
  }
  bool changed = false;
  for (int q = 0; q < populations(); ++q) {
    const Block& b = layout_.block(q);
    const double mass = masses_[static_cast<std::size_t>(q)];
    x_ = x.segment(b.offset, b.size) / mass;
    p_ = p.segment(b.offset, b.size);
    changed |= own_[static_cast<std::size_t>(q)].observe({t, x_, p_, transit[q] / mass});
  }
  return changed;
}

RuleWork RateControl::work() const {
  RuleWork sum = shared_ ? shared_->work() : RuleWork{};
  for (const RatePolicy& policy : own_) {
    const RuleWork w = policy.work();
    sum.decisions += w.decisions;
    sum.predictions += w.predictions;
    sum.seconds += w.seconds;
  }
  return sum;
}

std::vector<RateUpdate> RateControl::updates(int population) const {
  if (!shared_) return own_[static_cast<std::size_t>(population)].updates();
  std::vector<RateUpdate> scaled = shared_->updates();
  for (RateUpdate& u : scaled) u.lambda *= kappa_[static_cast<std::size_t>(population)];
  return scaled;
}

}  // namespace popsim
