#include "popsim/model/storage.hpp"

#include "popsim/model/protocol.hpp"

namespace popsim {

double smith_storage(const Vector& x, const Vector& p, double rho) {
  double total = 0.0;
  for (Index i = 0; i < p.size(); ++i) {
    double row = 0.0;
    for (Index j = 0; j < p.size(); ++j) {
      const double gain = positive_part(p[j] - p[i]);
      row += gain * gain;
    }
    total += x[i] * row;
  }
  return 0.5 * rho * total;
}

Vector smith_storage_gradient(const Vector& p, double rho) {
  Vector g(p.size());
  for (Index k = 0; k < p.size(); ++k) {
    double sum = 0.0;
    for (Index j = 0; j < p.size(); ++j) {
      const double gain = positive_part(p[j] - p[k]);
      sum += gain * gain;
    }
    g[k] = 0.5 * rho * sum;
  }
  return g;
}

Vector smith_vector_field(const Vector& x, const Vector& p, double rho) {
  Vector v(p.size());
  for (Index i = 0; i < p.size(); ++i) {
    double inflow = 0.0;
    double outflow = 0.0;
    for (Index j = 0; j < p.size(); ++j) {
      inflow += x[j] * positive_part(p[i] - p[j]);
      outflow += positive_part(p[j] - p[i]);
    }
    v[i] = rho * (inflow - x[i] * outflow);
  }
  return v;
}

double observed_storage(const Observation& obs, double rho) {
  if (obs.layout == nullptr) return smith_storage(obs.x, obs.p, rho);
  double total = 0.0;
  for (int q = 0; q < obs.layout->populations(); ++q) {
    const Block& b = obs.layout->block(q);
    total += smith_storage(obs.x.segment(b.offset, b.size), obs.p.segment(b.offset, b.size), rho);
  }
  return total;
}

Vector observed_storage_gradient(const Observation& obs, double rho) {
  if (obs.layout == nullptr) return smith_storage_gradient(obs.p, rho);
  Vector g(obs.p.size());
  for (int q = 0; q < obs.layout->populations(); ++q) {
    const Block& b = obs.layout->block(q);
    g.segment(b.offset, b.size) = smith_storage_gradient(obs.p.segment(b.offset, b.size), rho);
  }
  return g;
}

Vector observed_vector_field(const Observation& obs, double rho) {
  if (obs.layout == nullptr) return smith_vector_field(obs.x, obs.p, rho);
  Vector v(obs.p.size());
  for (int q = 0; q < obs.layout->populations(); ++q) {
    const Block& b = obs.layout->block(q);
    v.segment(b.offset, b.size) =
        smith_vector_field(obs.x.segment(b.offset, b.size), obs.p.segment(b.offset, b.size), rho);
  }
  return v;
}

}  // namespace popsim
