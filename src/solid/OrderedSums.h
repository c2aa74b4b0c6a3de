#pragma once
// Sums of many terms on the solid's threads that are the same to the bit at every run and for any
// number of threads: the terms are summed in fixed blocks, in order within each, and the blocks'
// sums in order. (An OpenMP reduction adds the threads' partial sums in the order the threads
// finish, and its partial sums depend on the number of threads.)
#include <array>
#include <cstddef>

namespace blast::solid::detail {

// The N sums over i in [0, n) of term(i) (a std::array<double, N>); serial, in order, on one
// thread or for n <= serialUpTo.
template <std::size_t N, class Term>
[[nodiscard]] std::array<double, N> orderedSums(long n, int threads, long serialUpTo, const Term &term) {
  std::array<double, N> total{};
  if (threads <= 1 || n <= serialUpTo) {
    for (long i = 0; i < n; ++i) {
      const std::array<double, N> t = term(i);
      for (std::size_t k = 0; k < N; ++k) {
        total[k] += t[k];
      }
    }
    return total;
  }
  constexpr long blocks = 64;
  std::array<std::array<double, N>, blocks> partial{};
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long b = 0; b < blocks; ++b) {
    std::array<double, N> sum{};
    for (long i = n * b / blocks; i < n * (b + 1) / blocks; ++i) {
      const std::array<double, N> t = term(i);
      for (std::size_t k = 0; k < N; ++k) {
        sum[k] += t[k];
      }
    }
    partial[static_cast<std::size_t>(b)] = sum;
  }
  for (const auto &sum : partial) {
    for (std::size_t k = 0; k < N; ++k) {
      total[k] += sum[k];
    }
  }
  return total;
}

} // namespace blast::solid::detail
