// Randomness is data: replicate r of master seed s always draws from stream(s, r), whatever
// thread or rank runs it. Engine and variates come from Boost.Random, whose algorithms are
// fixed in its source (unlike the std:: distributions, which differ between standard
// libraries), so a seed gives the same bytes on every platform with the same Boost release.
#pragma once

#include <boost/random/exponential_distribution.hpp>
#include <boost/random/mersenne_twister.hpp>
#include <boost/random/seed_seq.hpp>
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

// Exponential with rate 1, by Boost's ziggurat (Marsaglia and Tsang): one engine draw and a
// table look-up in about 99% of the calls, a logarithm only in the rest. It replaced
// -log1p(-U), whose libm call was 29% of the exact simulator's cycles (bench/RESULTS.md).
inline double exponential1(Engine& engine) {
  return boost::random::exponential_distribution<double>(1.0)(engine);
}

}  // namespace popsim
