#include <bit>
#include <cmath>
#include <vector>

#include "hvi/analysis/global_median.hpp"

namespace hvi::analysis {

std::optional<double> global_median_of_positive(std::span<const double> values, MPI_Comm comm) {
  auto usable = [](double v) { return v > 0.0 && std::isfinite(v); };
  long long count = 0;
  for (const double v : values) count += usable(v);
  MPI_Allreduce(MPI_IN_PLACE, &count, 1, MPI_LONG_LONG, MPI_SUM, comm);
  if (count == 0) return std::nullopt;

  // Four rounds of a 16-bit digit each, most significant first: each round counts the values that
  // share the digits found so far and picks the digit holding the k-th smallest.
  constexpr int kDigit = 16;
  constexpr std::size_t kBuckets = std::size_t{1} << kDigit;
  long long k = (count - 1) / 2;
  std::uint64_t prefix = 0, known = 0;  // the selected bits so far and their mask
  std::vector<long long> histogram(kBuckets);
  for (int shift = 64 - kDigit; shift >= 0; shift -= kDigit) {
    std::fill(histogram.begin(), histogram.end(), 0);
    for (const double v : values) {
      const std::uint64_t bits = std::bit_cast<std::uint64_t>(v);
      if (usable(v) && (bits & known) == prefix) ++histogram[(bits >> shift) & (kBuckets - 1)];
    }
    MPI_Allreduce(MPI_IN_PLACE, histogram.data(), static_cast<int>(kBuckets), MPI_LONG_LONG, MPI_SUM, comm);
    std::uint64_t digit = 0;
    while (k >= histogram[digit]) k -= histogram[digit++];
    prefix |= digit << shift;
    known |= (kBuckets - 1) << shift;
  }
  return std::bit_cast<double>(prefix);
}

}  // namespace hvi::analysis
