// Seeded random numbers. Every stochastic routine in remps takes an `Rng&`
// explicitly, so that a run is a pure function of its seed: the same seed gives
// the same trajectory on any machine and with any number of threads or
// processes.
//
// Rng is xoshiro256++ (Blackman & Vigna): 32 bytes of state, so one generator
// per episode is cheap to seed, which is what makes per-episode seeding
// (DeriveSeed) affordable. Normal variates use Boost.Random's ziggurat sampler.
// An Rng is not thread-safe; give each thread its own.

#ifndef REMPS_COMMON_BASE_RANDOM_H_
#define REMPS_COMMON_BASE_RANDOM_H_

#include <array>
#include <boost/random/normal_distribution.hpp>
#include <cstdint>
#include <initializer_list>
#include <limits>

namespace remps {

// SplitMix64 finaliser: a bijective mix of 64 bits, used for seeding.
constexpr uint64_t MixBits(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A seed for a sub-stream identified by `path`, e.g. DeriveSeed(run_seed,
// {iteration, episode}). Different paths give statistically independent
// streams; the result depends only on the arguments.
constexpr uint64_t DeriveSeed(uint64_t base,
                              std::initializer_list<uint64_t> path) {
  uint64_t h = MixBits(base);
  for (uint64_t p : path) h = MixBits(h ^ MixBits(p + 0x632be59bd9b4e019ULL));
  return h;
}

class Rng {
 public:
  using result_type = uint64_t;

  explicit Rng(uint64_t seed) { Seed(seed); }

  void Seed(uint64_t seed) {
    for (auto& word : state_) {
      seed += 0x9e3779b97f4a7c15ULL;
      word = MixBits(seed);
    }
    normal_.reset();
  }

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() {
    return std::numeric_limits<result_type>::max();
  }

  result_type operator()() {
    const uint64_t result = Rotl(state_[0] + state_[3], 23) + state_[0];
    const uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = Rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, 1), 53 bits of precision.
  double Uniform() { return static_cast<double>((*this)() >> 11) * 0x1.0p-53; }

  // Standard normal N(0, 1).
  double Normal() { return normal_(*this); }

 private:
  static constexpr uint64_t Rotl(uint64_t x, int k) {
    return (x << k) | (x >> (64 - k));
  }

  std::array<uint64_t, 4> state_{};
  boost::random::normal_distribution<double> normal_;
};

}  // namespace remps

#endif  // REMPS_COMMON_BASE_RANDOM_H_
