// Randomness is data: replicate r of master seed s always draws from stream(s, r), whatever
// thread or rank runs it. The variate transforms are written here, not taken from a library
// distribution, so that results are the same bytes with every standard library.
#pragma once

#include <boost/random/mersenne_twister.hpp>
#include <boost/random/seed_seq.hpp>
#include <cmath>
#include <cstdint>

namespace popsim {

using Engine = boost::random::mt19937_64;

// An engine for replicate `replicate` of master seed `seed`: both words go through a seed
// sequence, so neighbouring replicates get unrelated states.
inline Engine stream(std::uint64_t seed, std::uint64_t replicate) {
  const std::uint32_t words[4] = {
      static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
      static_cast<std::uint32_t>(replicate), static_cast<std::uint32_t>(replicate >> 32)};
  boost::random::seed_seq sequence(words, words + 4);
  return Engine(sequence);
}

// Uniform on [0, 1) with 53 random bits.
inline double uniform01(Engine& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

// Exponential with rate 1: -log(1 - U), U uniform on [0, 1), so never infinite.
inline double exponential1(Engine& engine) {
  return -std::log1p(-uniform01(engine));
}

}  // namespace popsim
