// The mean-field integrator for one concrete game and protocol type (see solver.hpp for the
// method). Internal: solver.cpp instantiates it once per (game, protocol) alternative.
#pragma once

#include <vector>

#include "popsim/analysis/rate_control.hpp"
#include "popsim/meanfield/detail/chain_stepper.hpp"
#include "popsim/meanfield/detail/flux_field.hpp"
#include "popsim/meanfield/detail/history.hpp"
#include "popsim/meanfield/detail/initial_arrivals.hpp"
#include "popsim/meanfield/detail/step_planner.hpp"
#include "popsim/meanfield/detail/switching.hpp"
#include "popsim/meanfield/detail/transit_pairs.hpp"
#include "popsim/meanfield/solver.hpp"

namespace popsim::meanfield_detail {

// Time tolerances of one run, from the step and the size of the times involved.
struct Tolerances {
  double merge;  // shortest step; breakpoints closer than this are one
  double snap;   // history positions this close to a step boundary are that boundary
  double kink;   // a kink this close to a step end counts as landed on
};
Tolerances tolerances(const MeanfieldOptions& options, double max_delay);

// Sums of 1..count of the given delays (with repetition), sorted and deduplicated.
std::vector<double> delay_sums(const std::vector<double>& delays, int min_terms, int max_terms);

// Everything the integrator needs that does not depend on the game and protocol types.
struct KernelSetup {
  // `switches`: the protocols' switching functions on the flat state; `layout`: where each
  // population's strategies are (the pairs' rates and the switching functions' averages).
  KernelSetup(std::vector<SwitchingFunction> switches, const Delays& delays, Layout layout,
              const MeanfieldOptions& options);

  TransitPairs pairs;
  Layout layout;
  std::vector<int> pair_population;  // the population of each pair (of its strategies)
  Tolerances tol;
  std::vector<SwitchingFunction> switches;
  bool uses_average = false;                      // some switching function involves pbar
  std::vector<double> jump_offsets;               // breakpoints after a jump of the flux
  std::vector<std::vector<double>> kink_offsets;  // per switching function
};

// The Hermite basis at theta, for x0, h x0', x1, h x1'.
struct HermiteWeights {
  double a, b, c, d;
  explicit HermiteWeights(double t)
      : a(2 * t * t * t - 3 * t * t + 1),
        b(t * t * t - 2 * t * t + t),
        c(-2 * t * t * t + 3 * t * t),
        d(t * t * t - t * t) {}
};

// Size > 0 fixes the number of strategies at compile time (the loops over strategies unroll;
// the arithmetic and its order are those of Size = -1, any n).
template <class GameT, class ProtocolT, int Size = -1>
class Kernel {
 public:
  Kernel(const GameT& game, const ProtocolT& protocol, const KernelSetup& setup, const Vector& x0,
         RateControl& rates, const MeanfieldOptions& options, SampleSink sink,
         const TransitHistory* before = nullptr, const Vector& y0 = Vector(),
         const Vector& y_arrival = Vector());
  MeanfieldStats run();

 private:
  struct Crossing {
    Index function = -1;
    double theta = 1.0;
  };

  MeanfieldStats integrate();
  // integrate() with the step's field, history and balances inlined into one loop (as the exact
  // engine's advance), for the fixed sizes only (it adds about 35 kB of code per
  // instantiation); the arithmetic is the same, the error paths stay out of line.
  [[gnu::flatten]] MeanfieldStats run_flattened();
  Time step_from(Time t0, Time planned, Index& kink);
  void read_arrival_rates(Time t0, Time mid, Time t1);
  // The chains' arrival rates (k/d) z_k at chain state z, into r.
  void chain_arrivals(const Vector& z, Vector& r) const;
  // After the field's stage s (1-4) at evaluation e, alongside attempt's: the chains' arrival
  // rates at the next stage (s = 1, 2, 3), or their stages at the step's end (s = 4).
  void chain_stage(int s, double h, const FluxEvaluation& e);
  void attempt(Time t0, Time t1);
  void stage(const Vector& slope, double fraction, double h, FluxEvaluation& e, Time t);
  Crossing earliest_crossing(Time t0, Time t1);
  void remember_signs();
  double crossing_theta(Index m, double lo, double g_lo, double hi, double g_hi, double h);
  void dense_state(double theta, double h, Vector& out) const;
  double switching_band(const Vector& p) const;
  void switching(const FluxEvaluation& e, Vector& g) const;
  // The in-game average payoffs of every block (population) at e, for the switching functions.
  void block_averages(const Vector& x, const Vector& p, std::vector<double>& out) const;
  // Each pair's rate from its population's lambda.
  void set_pair_rates();
  double transit_of_population(int population) const;
  void accept(Time t0, Time t1);
  void store_history(Time t0, Time t1);
  void after_step(Time t1, Index kink);
  void check_state(Time t) const;  // RuntimeFailure when the solution left the state space
  // check_state's error, out of line (the flattened step does not inline the formatting).
  [[gnu::noinline]] void left_state_space(Time t) const;
  void note_kink(Index m, Time t);
  void register_offsets(Time t, const std::vector<double>& offsets);
  void emit(Time t);
  // Departures before t = 0 still in transit: the history's first steps, the cursors at each
  // delay before 0 and the transit balances.
  void start_in_transit(const TransitHistory& before);
  // After the step ending at t: moves the point masses of initial.y_arrival due by t into the
  // game, and restarts the flux there (it jumps: a breakpoint, and its echoes).
  void deliver_point_arrivals(Time t);

  Index n() const {
    if constexpr (Size > 0)
      return Size;
    else
      return x_.size();
  }

  FluxField<GameT, ProtocolT, Size> field_;
  const KernelSetup& setup_;
  const TransitPairs& pairs_;
  RateControl& rates_;
  MeanfieldOptions options_;
  SampleSink sink_;
  FluxHistory history_;
  FluxHistoryView view_;  // what a predicting policy sees of history_
  StepPlanner planner_;
  MeanfieldStats stats_;

  std::vector<double> lambda_;            // per population
  Vector pair_rate_;                      // per pair: its population's lambda
  std::vector<double> transit_;           // per population, for the rate control
  mutable std::vector<double> averages_;  // per population, of the switching functions
  Vector x_, x_new_, y_, y_carry_, y_to_;
  bool interior_;  // evaluate the dense output at theta = 1/3, 2/3 of every step
  FluxEvaluation cur_, s2_, s3_, s4_, end_, third_, two_thirds_, dense_;
  Vector k1_, k2_, k3_, k4_, k_end_;
  Vector r1_, r2_, r4_, mass_, arrived_;
  Vector g_cur_, g_end_, g_third_, g_two_thirds_;
  // Switching values within band_ of 0 are rounding, not sign: 1e-12 of the largest payoff
  // (ignoring a crossing inside the band costs a local error of order band * h).
  static constexpr double kSwitchingBand = 1e-12;
  double band_ = 0.0;
  std::vector<int> sign_;  // per function, the last sign outside the band
  std::vector<HistoryPoint> cursor_, target_;
  std::vector<HistoryPoint> reader_cursor_, reader_target_;  // per quadrature node
  Vector z_, z_new_;                                         // the chains' stages
  Vector r3_, r_end_;  // with chains: stage 3's and the step end's arrival rates
  std::vector<ChainStepper> chain_steppers_;  // one per distinct (rate, stages) of the chains
  std::vector<std::size_t> stepper_of_;       // per chain: its propagator in chain_steppers_
  std::vector<const ChainStep*> chain_step_;  // per stepper: the attempted step's
  Vector chain_work_;  // per chain: the attempt's departure flux at stages 1-3, E(h/2) z's last
  std::vector<Time> last_kink_;
  InitialArrivals initial_;     // those in transit at t = 0 (initial.y)
  std::size_t next_point_ = 0;  // the first of initial_.points() not yet delivered
};

}  // namespace popsim::meanfield_detail

#include "popsim/meanfield/detail/kernel_impl.hpp"
